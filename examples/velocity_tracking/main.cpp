// velocity_tracking: the paper's combined velocity-tracking run (Sec. VI-A, Fig. 2) on the
// simulated Tron1, NMPC + WBC closed in MuJoCo: an in-place spin, a weave around two cones and a
// fast forward acceleration, as one scripted command profile.
//
//   velocity_tracking [--out DIR] [--nmpc-rate HZ] [--rti] [--threaded] [--noise] [--only SEGMENT]
//
// Prints the RMSE of forward speed and yaw rate per segment and writes DIR/velocity_tracking.csv
// and DIR/velocity_tracking.png (desired vs measured, segments shaded) and DIR/path.png.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace {

struct Segment {
  const char* name;
  double t0, t1;  ///< [s]
};

/// The scripted command at time t: forward speed [m/s] and yaw rate [rad/s].
struct Profile {
  std::vector<Segment> segments;
  double v(double t) const;
  double w(double t) const;
  double end() const { return segments.back().t1; }
};

double ramp(double t, double t0, double t1) { return std::clamp((t - t0) / (t1 - t0), 0.0, 1.0); }

// Segments: stand, spin (2.5 rad/s), weave (0.8 m/s around two cones 1.6 m apart), accelerate
// (to 1.6 m/s), stop.
double Profile::v(double t) const {
  const Segment& weave = segments[2];
  const Segment& acc = segments[3];
  if (t >= weave.t0 && t < weave.t1)
    return 0.8 * ramp(t, weave.t0, weave.t0 + 0.8) * (1.0 - ramp(t, weave.t1 - 0.8, weave.t1));
  if (t >= acc.t0 && t < acc.t1)
    return 1.6 * ramp(t, acc.t0, acc.t0 + 1.2) * (1.0 - ramp(t, acc.t1 - 1.0, acc.t1));
  return 0.0;
}

double Profile::w(double t) const {
  const Segment& spin = segments[1];
  const Segment& weave = segments[2];
  if (t >= spin.t0 && t < spin.t1)
    return 2.5 * ramp(t, spin.t0, spin.t0 + 0.8) * (1.0 - ramp(t, spin.t1 - 0.8, spin.t1));
  if (t >= weave.t0 + 0.8 && t < weave.t1 - 0.8) {
    // Slalom: heading swings +-0.6 rad with period 4 s (1.6 m per half period at 0.8 m/s).
    const double s = t - (weave.t0 + 0.8);
    return 0.6 * (2.0 * M_PI / 4.0) * std::cos(2.0 * M_PI * s / 4.0 + M_PI / 2.0);
  }
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/velocity_tracking", only;
  pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
  pedi::sim::MujocoSimConfig sim_cfg;
  pedi::sim::ClosedLoopConfig loop_cfg;
  bool threaded = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--nmpc-rate" && i + 1 < argc) cfg.nmpc_rate_hz = std::atof(argv[++i]);
    else if (a == "--rti") cfg.use_rti = true;
    else if (a == "--threaded") threaded = true;
    else if (a == "--noise") sim_cfg.noise = pedi::sim::SensorNoise::tron1();
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--nmpc-rate HZ] [--rti] [--threaded] [--noise] [--only SEGMENT]\n", argv[0]);
      return 2;
    }
  }
  (void)threaded;
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::TrbParams params = pedi::rbd::trbParams(robot);
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot, sim_cfg);
  Eigen::VectorXd q0 = robot.neutralConfiguration();
  q0[2] = 0.77982 + cfg.wbc.wheel_radius_m + 0.001;
  sim.reset(q0);
  pedi::LocomotionController ctrl(robot, params, cfg);
  pedi::sim::ClosedLoopRunner loop(sim, ctrl, loop_cfg);

  Profile prof;
  prof.segments = {{"stand", 0.0, 2.0}, {"spin", 2.0, 7.0}, {"weave", 7.0, 17.0},
                   {"accelerate", 17.0, 22.0}, {"stop", 22.0, 24.0}};
  if (!only.empty()) {
    for (auto& s : prof.segments) if (only != s.name && std::strcmp(s.name, "stand")) s.t0 = s.t1 = -1;
  }
  pedi::sim::CsvLog log(out_dir + "/velocity_tracking.csv",
                        {"t", "v_des", "v", "w_des", "w", "x", "y", "z", "roll", "pitch", "yaw",
                         "nmpc_iterations", "nmpc_ms", "nmpc_status", "wbc_status", "tau_max"});
  const double T = prof.end();
  int log_every = static_cast<int>(std::round(0.01 / sim.physicsDt()));
  long n = 0;
  double next_progress = 0.0;
  std::vector<double> se_v(prof.segments.size(), 0.0), se_w(prof.segments.size(), 0.0);
  std::vector<long> cnt(prof.segments.size(), 0);
  bool fell = false;
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  loop.run(T, [&] {
    const double t = loop.time();
    pedi::LocomotionCommand cmd;
    cmd.forward_speed_mps = prof.v(t);
    cmd.yaw_rate_radps = prof.w(t);
    ctrl.setCommand(cmd);
    if (++n % log_every) return;
    sim.trueState(q, v);
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    const Eigen::Matrix3d R = quat.toRotationMatrix();
    const Eigen::Vector3d rpy = pedi::eulerZyxFromRotation(R);
    const Eigen::Vector3d heading(std::cos(rpy.z()), std::sin(rpy.z()), 0.0);
    const double fwd = v.head<3>().dot(heading);
    const Eigen::Vector3d omega_W = R * v.segment<3>(3);
    const auto& st = ctrl.stats();
    log.row({t, prof.v(t), fwd, prof.w(t), omega_W.z(), q[0], q[1], q[2], rpy.x(), rpy.y(), rpy.z(),
             double(st.last_nmpc_iterations), 1e3 * st.last_nmpc_solve_time_s,
             double(static_cast<int>(st.last_nmpc_status)),
             double(static_cast<int>(loop.lastWbcCommand().status)),
             loop.lastWbcCommand().tau.cwiseAbs().maxCoeff()});
    for (std::size_t s = 0; s < prof.segments.size(); ++s) {
      if (t >= prof.segments[s].t0 && t < prof.segments[s].t1) {
        se_v[s] += std::pow(fwd - prof.v(t), 2);
        se_w[s] += std::pow(omega_W.z() - prof.w(t), 2);
        ++cnt[s];
      }
    }
    if (q[2] < 0.5 && !fell) {
      fell = true;
      std::printf("  FELL at t = %.2f s (base height %.3f m)\n", t, q[2]);
    }
    if (t >= next_progress) {
      std::printf("  t = %5.1f / %.0f s  v %.2f (%.2f) m/s  w %.2f (%.2f) rad/s  z %.3f  nmpc %d it %.2f ms  %s\n", t, T,
                  fwd, prof.v(t), omega_W.z(), prof.w(t), q[2], st.last_nmpc_iterations,
                  1e3 * st.last_nmpc_solve_time_s, pedi::toString(st.last_nmpc_status));
      std::fflush(stdout);
      next_progress += 1.0;
    }
  });
  const auto& st = ctrl.stats();
  std::printf("\nvelocity_tracking: %.0f s simulated, NMPC %.0f Hz, %ld solves (%ld failed), WBC %ld ticks (%ld failed)\n",
              T, cfg.nmpc_rate_hz, st.nmpc_solves, st.nmpc_failures, st.wbc_ticks, st.wbc_failures);
  std::printf("%-12s %16s %18s\n", "segment", "RMSE v [m/s]", "RMSE yaw [rad/s]");
  for (std::size_t s = 0; s < prof.segments.size(); ++s) {
    if (!cnt[s]) continue;
    std::printf("%-12s %16.3f %18.3f\n", prof.segments[s].name, std::sqrt(se_v[s] / cnt[s]),
                std::sqrt(se_w[s] / cnt[s]));
  }
  const auto& tm = loop.timing();
  std::printf("wall: physics %.2f s, state %.2f s, WBC %.2f s, NMPC %.2f s -> real-time factor %.1f\n",
              tm.physics_s, tm.state_s, tm.wbc_s, tm.nmpc_s, T / tm.total());
  std::printf("%s\n", fell ? "result: FELL" : "result: stayed up");
  return fell ? 1 : 0;
}
