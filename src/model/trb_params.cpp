#include "pedi/model/trb_params.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "pedi/generated/param_layout.hpp"

namespace pedi {
namespace {

Eigen::Matrix3d inertiaFromTable(double ixx, double ixy, double ixz, double iyy, double iyz,
                                 double izz) {
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return I;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

void requireFinitePositive(double v, const char* what) {
  if (!std::isfinite(v) || v <= 0.0)
    throw std::invalid_argument(std::string("TrbParams: ") + what +
                                " must be finite and > 0, got " + std::to_string(v));
}

void requirePhysicalInertia(const Eigen::Matrix3d& I, const std::string& what) {
  if (!I.allFinite()) throw std::invalid_argument("TrbParams: " + what + " is not finite");
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + I.cwiseAbs().maxCoeff()))
    throw std::invalid_argument("TrbParams: " + what + " is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d l = es.eigenvalues();
  if (l.minCoeff() <= 0.0)
    throw std::invalid_argument("TrbParams: " + what + " is not positive definite");
  const double tol = 1e-12 * l.maxCoeff();
  if (l(0) + l(1) < l(2) - tol || l(0) + l(2) < l(1) - tol || l(1) + l(2) < l(0) - tol)
    throw std::invalid_argument("TrbParams: " + what + " violates the triangle inequality");
}

}  // namespace

TrbLumpingInput TrbParams::tron1LumpingInput() {
  // Link table of WF_TRON1A (docs/tron1.md sec. 1.1 and 2). All joint origins have
  // rpy = 0, so at q = 0 every link frame is parallel to base_Link and a link's origin is the
  // sum of the joint offsets along its chain.
  TrbLumpingInput in;
  const auto body = [](const char* name, double m, Eigen::Vector3d origin, Eigen::Vector3d com,
                       Eigen::Matrix3d I) {
    return BodyInertial{name, m, origin + com, I};
  };
  in.torso_bodies.push_back(body("base_Link", 9.585, Eigen::Vector3d::Zero(),
                                 {0.04576, 0.00014, -0.16398},
                                 inertiaFromTable(0.140110479, 0.000534939, 0.028184116,
                                                  0.110641449, -0.000027278, 0.098944542)));
  in.torso_bodies.push_back(body("limx_imu", 0.010, Eigen::Vector3d::Zero(),
                                 Eigen::Vector3d::Zero(),
                                 inertiaFromTable(1e-6, 0, 0, 1e-6, 0, 1e-6)));
  for (int side = 0; side < 2; ++side) {
    const double m = side == 0 ? 1.0 : -1.0;  // mirror rule: y offsets and xy/yz products flip
    const Eigen::Vector3d abad(0.05556, m * 0.105, -0.2602);
    const Eigen::Vector3d hip = abad + Eigen::Vector3d(-0.077, m * 0.0205, 0.0);
    const Eigen::Vector3d knee = hip + Eigen::Vector3d(-0.150, -m * 0.0205, -0.25981);
    const Eigen::Vector3d wheel = knee + Eigen::Vector3d(0.150, m * 0.0435, -0.25981);
    const char* s = side == 0 ? "L" : "R";
    in.torso_bodies.push_back(body((std::string("abad_") + s + "_Link").c_str(), 1.469, abad,
                                   {-0.06977, m * 0.04479, 0.00057},
                                   inertiaFromTable(0.001555384, m * 0.00039778, -0.0000131,
                                                    0.00235925, m * -0.00000098, 0.00208092)));
    in.torso_bodies.push_back(body((std::string("hip_") + s + "_Link").c_str(), 2.300, hip,
                                   {-0.02869, -m * 0.0477, -0.03992},
                                   inertiaFromTable(0.01693728, m * 0.00164703, -0.00923253,
                                                    0.02285328, m * 0.0022024, 0.00933419)));
    in.wheel_bodies[side].push_back(body((std::string("knee_") + s + "_Link").c_str(), 1.490, knee,
                                         {0.11913, m * 0.01106, -0.20363},
                                         inertiaFromTable(0.0132328, -m * 0.00043546, 0.00693569,
                                                          0.01766137, m * 0.00079087, 0.00501698)));
    in.wheel_bodies[side].push_back(
        body((std::string("wheel_") + s + "_Link").c_str(), 1.080, wheel,
             {0.00003, m * 0.00807, -0.00002},
             inertiaFromTable(0.00515512, m * 0.00000001, -0.00000097, 0.00974272, -m * 0.00000001,
                              0.00515400)));
    in.wheel_centre_base[side] = wheel;
    in.abad_point_base[side] = abad;
    in.wheel_lateral_offset_m[side] = wheel.y() - abad.y();  // +0.0435 left, -0.0435 right
  }
  // Spin inertia about the axle line (through the joint origin along y): Iyy + m (x^2 + z^2).
  in.wheel_spin_inertia_kgm2 = 0.00974272 + 1.080 * (0.00003 * 0.00003 + 0.00002 * 0.00002);
  in.wheel_radius_m = 0.127;
  return in;
}

TrbParams TrbParams::fromLumping(const TrbLumpingInput& in) {
  if (in.torso_bodies.empty())
    throw std::invalid_argument("TrbParams::fromLumping: no torso bodies");
  TrbParams p;
  double m = 0.0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  for (const auto& b : in.torso_bodies) {
    m += b.mass_kg;
    mc += b.mass_kg * b.com_base;
  }
  requireFinitePositive(m, "torso mass");
  const Eigen::Vector3d com = mc / m;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& b : in.torso_bodies) {
    const Eigen::Matrix3d S = skew(b.com_base - com);
    I += b.inertia_com_base - b.mass_kg * S * S;  // parallel-axis theorem
  }
  p.torso_mass_kg = m;
  p.torso_inertia_B = 0.5 * (I + I.transpose());
  p.torso_com_in_base = com;
  double mw[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    for (const auto& b : in.wheel_bodies[i]) mw[i] += b.mass_kg;
    p.abad_point_B[i] = in.abad_point_base[i] - com;
    p.wheel_centre_stance_B[i] = in.wheel_centre_base[i] - com;
    p.wheel_lateral_offset_m[i] = in.wheel_lateral_offset_m[i];
  }
  if (std::abs(mw[0] - mw[1]) > 1e-9 * (mw[0] + mw[1]))
    throw std::invalid_argument("TrbParams::fromLumping: the two wheel bodies differ in mass (" +
                                std::to_string(mw[0]) + " vs " + std::to_string(mw[1]) +
                                "); the TRB model assumes equal wheels");
  p.wheel_mass_kg = mw[0];
  p.wheel_spin_inertia_kgm2 = in.wheel_spin_inertia_kgm2;
  p.wheel_radius_m = in.wheel_radius_m;
  p.validate();
  return p;
}

TrbParams TrbParams::tron1() {
  static const TrbParams p = fromLumping(tron1LumpingInput());
  return p;
}

void TrbParams::validate() const {
  requireFinitePositive(torso_mass_kg, "torso_mass_kg");
  requireFinitePositive(wheel_mass_kg, "wheel_mass_kg");
  requireFinitePositive(wheel_spin_inertia_kgm2, "wheel_spin_inertia_kgm2");
  requireFinitePositive(wheel_radius_m, "wheel_radius_m");
  requireFinitePositive(gravity_mps2, "gravity_mps2");
  requireFinitePositive(object_mass_kg, "object_mass_kg");
  requirePhysicalInertia(torso_inertia_B, "torso_inertia_B");
  for (int i = 0; i < 2; ++i) {
    if (!abad_point_B[i].allFinite() || !std::isfinite(wheel_lateral_offset_m[i]))
      throw std::invalid_argument("TrbParams: hip geometry of leg " + std::to_string(i) +
                                  " is not finite");
    if (!wheel_centre_stance_B[i].allFinite())
      throw std::invalid_argument("TrbParams: wheel_centre_stance_B[" + std::to_string(i) +
                                  "] is not finite");
  }
  if (!torso_com_in_base.allFinite())
    throw std::invalid_argument("TrbParams: torso_com_in_base is not finite");
  if (!terrain_normal_W.allFinite() || std::abs(terrain_normal_W.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("TrbParams: terrain_normal_W must be a unit vector");
  if (!object_axis_W.allFinite() || std::abs(object_axis_W.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("TrbParams: object_axis_W must be a unit vector");
}

void TrbParams::toArray(double* p) const {
  using namespace generated;
  p[kPTorsoMass] = torso_mass_kg;
  p[kPWheelMass] = wheel_mass_kg;
  p[kPWheelSpinInertia] = wheel_spin_inertia_kgm2;
  p[kPWheelRadius] = wheel_radius_m;
  p[kPGravity] = gravity_mps2;
  const Eigen::Matrix3d& I = torso_inertia_B;
  const Eigen::Matrix3d Ii = I.inverse();
  const double packed[6] = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
  const double packed_inv[6] = {Ii(0, 0), Ii(1, 1), Ii(2, 2), Ii(0, 1), Ii(0, 2), Ii(1, 2)};
  for (int k = 0; k < 6; ++k) {
    p[kPTorsoInertia + k] = packed[k];
    p[kPTorsoInertiaInv + k] = packed_inv[k];
  }
  for (int k = 0; k < 3; ++k) {
    p[kPAbadPoint0 + k] = abad_point_B[0](k);
    p[kPAbadPoint1 + k] = abad_point_B[1](k);
    p[kPTerrainNormal + k] = terrain_normal_W(k);
    p[kPObjectAxis + k] = object_axis_W(k);
  }
  p[kPWheelOffset0] = wheel_lateral_offset_m[0];
  p[kPWheelOffset1] = wheel_lateral_offset_m[1];
  p[kPObjectMass] = object_mass_kg;
  p[kPOnObject0] = wheel_on_object[0] ? 1.0 : 0.0;
  p[kPOnObject1] = wheel_on_object[1] ? 1.0 : 0.0;
}

}  // namespace pedi
