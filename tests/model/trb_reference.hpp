#pragma once
// An independent, hand-written Eigen implementation of the TRB model for tests. It shares no code
// with codegen/: world-frame angular dynamics (I_W = R I_B R^T) instead of the generator's body
// frame, the Euler-rate map written with cross products, the wheel axis through an explicit
// hip-roll angle, and the contact-frame rate from hand-derived chain rules.

#include <Eigen/Dense>
#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_params.hpp"

namespace pedi::test {

struct TrbReference {
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
  using State = Eigen::Matrix<double, 28, 1>;
  using Input = Eigen::Matrix<double, 14, 1>;
  using Accel = Eigen::Matrix<double, 14, 1>;

  TrbParams p;

  static Mat3 rotation(const Vec3& th) {
    return (Eigen::AngleAxisd(th.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(th.y(), Vec3::UnitY()) *
            Eigen::AngleAxisd(th.x(), Vec3::UnitX()))
        .toRotationMatrix();
  }
  /// omega_W = E(Theta) Theta_dot, columns: roll axis, pitch axis, yaw axis in W.
  static Mat3 eulerRateMap(const Vec3& th) {
    const Mat3 Rz = Eigen::AngleAxisd(th.z(), Vec3::UnitZ()).toRotationMatrix();
    const Mat3 Ry = Eigen::AngleAxisd(th.y(), Vec3::UnitY()).toRotationMatrix();
    Mat3 E;
    E.col(0) = Rz * Ry * Vec3::UnitX();
    E.col(1) = Rz * Vec3::UnitY();
    E.col(2) = Vec3::UnitZ();
    return E;
  }
  /// Edot(Theta, Theta_dot) Theta_dot: the axes' own rotation.
  static Vec3 eulerRateBias(const Vec3& th, const Vec3& thd) {
    const Mat3 Rz = Eigen::AngleAxisd(th.z(), Vec3::UnitZ()).toRotationMatrix();
    const Mat3 Ry = Eigen::AngleAxisd(th.y(), Vec3::UnitY()).toRotationMatrix();
    const Vec3 ez = Vec3::UnitZ();
    const Vec3 w_z = thd.z() * ez;                           // angular velocity of frame Rz
    const Vec3 w_zy = w_z + thd.y() * (Rz * Vec3::UnitY());  // of frame Rz Ry
    return thd.y() * w_z.cross(Rz * Vec3::UnitY()) + thd.x() * w_zy.cross(Rz * Ry * Vec3::UnitX());
  }

  struct Wheel {
    Vec3 a, x, y, z, p_c, v_c, a_dot, x_dot;
    double gamma;  ///< hip roll
  };

  Wheel wheel(const State& s, int i) const {
    using namespace trb;
    const Vec3 th = s.segment<3>(kTorsoEuler), thd = s.segment<3>(kVel + kTorsoEuler);
    const Mat3 R = rotation(th);
    const Vec3 w = eulerRateMap(th) * thd;  // world angular velocity
    const Vec3 wB = R.transpose() * w;
    const Vec3 rel = s.segment<3>(wheelPos(i)) - s.segment<3>(kTorsoPos);
    const Vec3 rel_dot = s.segment<3>(kVel + wheelPos(i)) - s.segment<3>(kVel + kTorsoPos);
    const Vec3 dB = R.transpose() * rel - p.abad_point_B[i];
    const Vec3 dB_dot = R.transpose() * rel_dot - wB.cross(R.transpose() * rel);
    const double delta = p.wheel_lateral_offset_m[i];
    const double dy = dB.y(), dz = dB.z(), d2 = dy * dy + dz * dz;
    const double ell = std::sqrt(d2 - delta * delta);
    // The leg plane rotated by gamma about x_B maps (delta, -ell) onto (dy, dz).
    Wheel out;
    out.gamma = std::atan2(dz, dy) - std::atan2(-ell, delta);
    const double ell_dot = (dy * dB_dot.y() + dz * dB_dot.z()) / ell;
    const double gamma_dot = (dy * dB_dot.z() - dz * dB_dot.y()) / d2 + delta * ell_dot / d2;
    const Vec3 aB(0.0, std::cos(out.gamma), std::sin(out.gamma));
    const Vec3 aB_dot = gamma_dot * Vec3(0.0, -std::sin(out.gamma), std::cos(out.gamma));
    out.a = R * aB;
    out.a_dot = w.cross(out.a) + R * aB_dot;
    const Vec3 n = p.terrain_normal_W;
    const Vec3 c = out.a.cross(n), c_dot = out.a_dot.cross(n);
    out.x = c.normalized();
    out.x_dot = (c_dot - out.x * out.x.dot(c_dot)) / c.norm();
    out.y = out.a;
    out.z = out.x.cross(out.y);
    out.p_c = s.segment<3>(wheelPos(i)) - p.wheel_radius_m * out.z;
    out.v_c = s.segment<3>(kVel + wheelPos(i)) - p.wheel_radius_m * s(kVel + wheelAngle(i)) * out.x;
    return out;
  }

  Accel qdd(const State& s, const Input& u) const {
    using namespace trb;
    Accel out;
    const Vec3 th = s.segment<3>(kTorsoEuler), thd = s.segment<3>(kVel + kTorsoEuler);
    const Mat3 R = rotation(th), E = eulerRateMap(th);
    const Vec3 w = E * thd;
    const Mat3 I_W = R * p.torso_inertia_B * R.transpose();
    const Vec3 g(0, 0, -p.gravity_mps2);
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (int i = 0; i < 2; ++i) {
      const Wheel wh = wheel(s, i);
      const Vec3 f = u.segment<3>(legForce(i)), lam = u.segment<3>(grf(i));
      const double tau = u(wheelTorque(i));
      const Vec3 r = s.segment<3>(wheelPos(i)) - s.segment<3>(kTorsoPos);
      F += f;
      M += r.cross(f) - tau * wh.a;  // reaction of the wheel motor on the torso
      out.segment<3>(wheelPos(i)) = (lam - f) / p.wheel_mass_kg + g;
      out(wheelAngle(i)) = (tau - p.wheel_radius_m * wh.x.dot(lam)) / p.wheel_spin_inertia_kgm2;
    }
    out.segment<3>(kTorsoPos) = F / p.torso_mass_kg + g;
    const Vec3 w_dot = I_W.ldlt().solve(M - w.cross(I_W * w));
    out.segment<3>(kTorsoEuler) = E.lu().solve(w_dot - eulerRateBias(th, thd));
    return out;
  }

  /// Contact acceleration vdot_c of wheel i for the accelerations qdd.
  Vec3 contactAcc(const State& s, const Accel& a, int i) const {
    using namespace trb;
    const Wheel wh = wheel(s, i);
    return a.segment<3>(wheelPos(i)) - p.wheel_radius_m * a(wheelAngle(i)) * wh.x -
           p.wheel_radius_m * s(kVel + wheelAngle(i)) * wh.x_dot;
  }
};

}  // namespace pedi::test
