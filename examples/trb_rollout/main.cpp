// Rolls the generated TRB model forward and prints what a user checks first: does it stand still
// when it should, and are momentum and energy balanced when the wheels leave the ground?
//
//   trb_rollout [--out DIR] [--dt SECONDS]
//
// Phase A (0-1 s): stance, leg forces and ground forces balancing gravity: every acceleration
// must be zero. Phase B (1-2 s): the robot is in the air (lambda = 0) while the legs push and
// twist and the wheel motors spin up: linear momentum must change by gravity's impulse only
// (exact for the semi-implicit step), angular momentum by gravity's moment plus the wheels'
// gyroscopic term, and energy by the work of the internal wrenches (both up to O(dt) of the
// integrator). Writes DIR/trb_rollout.csv and, if matplotlib is available, DIR/trb_rollout.png.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/plot_csv.hpp"
#include "pedi/model/trb_model.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using namespace pedi;

Mat3 rotation(const Vec3& th) {
  return (Eigen::AngleAxisd(th.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(th.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(th.x(), Vec3::UnitX()))
      .toRotationMatrix();
}
Vec3 worldAngularVelocity(const Vec3& th, const Vec3& thd) {
  const Mat3 Rz = Eigen::AngleAxisd(th.z(), Vec3::UnitZ()).toRotationMatrix();
  const Mat3 Ry = Eigen::AngleAxisd(th.y(), Vec3::UnitY()).toRotationMatrix();
  return thd.x() * (Rz * Ry * Vec3::UnitX()) + thd.y() * (Rz * Vec3::UnitY()) +
         thd.z() * Vec3::UnitZ();
}

struct Balance {
  Vec3 P, L;      ///< linear and angular momentum (about the world origin)
  double energy;  ///< kinetic + potential [J]
};

Balance balance(const TrbModel& m, const TrbModel::State& x) {
  using namespace trb;
  const TrbParams& p = m.params();
  const Vec3 th = x.segment<3>(kTorsoEuler), thd = x.segment<3>(kVel + kTorsoEuler);
  const Mat3 R = rotation(th);
  const Vec3 w = worldAngularVelocity(th, thd);
  const Mat3 I_W = R * p.torso_inertia_B * R.transpose();
  const Vec3 pt = x.segment<3>(kTorsoPos), vt = x.segment<3>(kVel + kTorsoPos);
  Balance b;
  b.P = p.torso_mass_kg * vt;
  b.L = I_W * w + p.torso_mass_kg * pt.cross(vt);
  b.energy = 0.5 * p.torso_mass_kg * vt.squaredNorm() + 0.5 * w.dot(I_W * w) +
             p.torso_mass_kg * p.gravity_mps2 * pt.z();
  for (int i = 0; i < 2; ++i) {
    const Vec3 pw = x.segment<3>(wheelPos(i)), vw = x.segment<3>(kVel + wheelPos(i));
    const double phid = x(kVel + wheelAngle(i));
    const Vec3 a = m.contact(x, i).axis;
    b.P += p.wheel_mass_kg * vw;
    b.L += p.wheel_mass_kg * pw.cross(vw) + p.wheel_spin_inertia_kgm2 * phid * a;
    b.energy += 0.5 * p.wheel_mass_kg * vw.squaredNorm() +
                0.5 * p.wheel_spin_inertia_kgm2 * phid * phid +
                p.wheel_mass_kg * p.gravity_mps2 * pw.z();
  }
  return b;
}

}  // namespace

int run(int argc, char** argv) {
  std::string out_dir = "out/trb_rollout";
  double dt = 0.001;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--dt" && i + 1 < argc)
      dt = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: trb_rollout [--out DIR] [--dt SECONDS]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(out_dir);
  const TrbParams p = TrbParams::tron1();
  TrbModel model(p);
  using namespace trb;
  std::printf("TRB model of Tron1: torso %.3f kg, wheels 2 x %.3f kg (total %.3f kg), r_w %.3f m\n",
              p.torso_mass_kg, p.wheel_mass_kg, p.totalMass(), p.wheel_radius_m);
  TrbModel::State x = trbStandingState(p);
  const double g = p.gravity_mps2;
  std::printf("standing state: torso COM height %.4f m, wheel centres at z = %.4f m\n", x(2), x(8));

  std::ofstream csv(out_dir + "/trb_rollout.csv");
  csv << "t,torso_x,torso_y,torso_z,roll,pitch,yaw,wheel0_z,wheel1_z,wheel0_rate,wheel1_rate,"
         "linear_momentum_error,angular_momentum_error,energy_error\n";
  const int steps_per_phase = static_cast<int>(std::lround(1.0 / dt));
  double max_stance_acc = 0.0, max_dP = 0.0, max_dL = 0.0, max_dE = 0.0;
  Balance b0 = balance(model, x);
  Vec3 impulse = Vec3::Zero(), moment_impulse = Vec3::Zero();
  double work = 0.0;
  const int total = 2 * steps_per_phase;
  // Vertical force split that leaves no roll moment (Tron1's torso COM is 0.1 mm off centre).
  const double ry0 = x(wheelPos(0) + 1) - x(1), ry1 = x(wheelPos(1) + 1) - x(1);
  const double share[2] = {-ry1 / (ry0 - ry1), ry0 / (ry0 - ry1)};
  for (int k = 0; k < total; ++k) {
    const double t = k * dt;
    TrbModel::Input u = TrbModel::Input::Zero();
    const bool airborne = k >= steps_per_phase;
    for (int i = 0; i < 2; ++i) {
      u.segment<3>(legForce(i)) = Vec3(0, 0, share[i] * p.torso_mass_kg * g);
      if (!airborne) {
        u.segment<3>(grf(i)) = Vec3(0, 0, (share[i] * p.torso_mass_kg + p.wheel_mass_kg) * g);
      } else {
        // In free fall the bodies stay together without internal force; the legs then shake
        // them against each other by a few centimetres.
        const double s = t - 1.0, sign = i == 0 ? 1.0 : -1.0;
        u.segment<3>(legForce(i)) =
            Vec3(0.3 * std::sin(6 * s), sign * 0.5 * std::sin(4 * s), 1.0 * std::sin(9 * s));
        u(wheelTorque(i)) = 0.02 * (1.0 + sign * std::cos(3 * s));
      }
    }
    if (k == steps_per_phase) {  // reset the balance bookkeeping at lift-off
      b0 = balance(model, x);
      impulse.setZero();
      moment_impulse.setZero();
      work = 0.0;
    }
    const TrbModel::Accel a = model.qdd(x, u);
    if (!airborne) max_stance_acc = std::max(max_stance_acc, a.cwiseAbs().maxCoeff());
    // Bookkeeping of the external and internal effects over this step (left-point rule).
    const Vec3 th = x.segment<3>(kTorsoEuler), thd = x.segment<3>(kVel + kTorsoEuler);
    const Vec3 w = worldAngularVelocity(th, thd);
    const Vec3 pt = x.segment<3>(kTorsoPos), vt = x.segment<3>(kVel + kTorsoPos);
    const Vec3 gvec(0, 0, -g);
    impulse += dt * p.totalMass() * gvec;
    moment_impulse += dt * pt.cross(p.torso_mass_kg * gvec);
    for (int i = 0; i < 2; ++i) {
      const WheelContactFrame c = model.contact(x, i);
      const Vec3 pw = x.segment<3>(wheelPos(i)), vw = x.segment<3>(kVel + wheelPos(i));
      const double phid = x(kVel + wheelAngle(i));
      const Vec3 f = u.segment<3>(legForce(i));
      const double tau = u(wheelTorque(i));
      moment_impulse += dt * pw.cross(p.wheel_mass_kg * gvec);
      // Gyroscopic term I_w phi_dot a_dot, a_dot by a forward difference of the axis.
      TrbModel::State xp = x;
      xp.head<14>() += 1e-7 * x.tail<14>();
      moment_impulse +=
          p.wheel_spin_inertia_kgm2 * phid * (model.contact(xp, i).axis - c.axis) / 1e-7 * dt;
      // Power of the internal wrench: on the torso f and r x f - tau a, on the wheel -f, tau a.
      work += dt * (f.dot(vt - vw) + ((pw - pt).cross(f) - tau * c.axis).dot(w) + tau * phid);
    }
    x = model.step(x, u, dt);
    const Balance b = balance(model, x);
    const double dP = airborne ? (b.P - b0.P - impulse).norm() : 0.0;
    const double dL = airborne ? (b.L - b0.L - moment_impulse).norm() : 0.0;
    const double dE = airborne ? (b.energy - b0.energy - work) : 0.0;
    max_dP = std::max(max_dP, dP);
    max_dL = std::max(max_dL, dL);
    max_dE = std::max(max_dE, std::abs(dE));
    csv << (k + 1) * dt;
    for (int j = 0; j < 6; ++j) csv << ',' << x(j);
    csv << ',' << x(wheelPos(0) + 2) << ',' << x(wheelPos(1) + 2) << ',' << x(kVel + wheelAngle(0))
        << ',' << x(kVel + wheelAngle(1)) << ',' << dP << ',' << dL << ',' << dE << '\n';
    if ((k + 1) % (steps_per_phase / 4) == 0)
      std::printf(
          "[%5.1f%%] t = %.2f s  torso z %.4f m  pitch %+.4f rad  wheel rates %+.2f %+.2f rad/s\n",
          100.0 * (k + 1) / total, (k + 1) * dt, x(2), x(kTorsoEuler + 1), x(kVel + wheelAngle(0)),
          x(kVel + wheelAngle(1)));
  }
  csv.close();
  std::printf("\nstance (phase A): max |qdd| = %.3e (should be 0: equilibrium inputs)\n",
              max_stance_acc);
  std::printf("flight (phase B, dt = %.4f s):\n", dt);
  std::printf("  linear momentum - gravity impulse: max error %.3e kg m/s (exact for the step)\n",
              max_dP);
  std::printf(
      "  angular momentum - (gravity moment + gyroscopic term): max error %.3e kg m^2/s "
      "(O(dt) integrator error)\n",
      max_dL);
  std::printf("  energy - work of internal wrenches: max error %.3e J (O(dt) integrator error)\n",
              max_dE);
  std::printf("CSV log: %s/trb_rollout.csv\n", out_dir.c_str());
  examples::plotCsv(out_dir + "/trb_rollout.csv", out_dir + "/trb_rollout.png",
                    "torso_z,pitch,wheel0_rate,wheel1_rate,linear_momentum_error,"
                    "angular_momentum_error,energy_error");
  return max_stance_acc < 1e-9 && max_dP < 1e-8 ? 0 : 1;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "trb_rollout: %s\n", e.what());
    return 1;
  }
}
