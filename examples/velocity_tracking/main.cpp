// velocity_tracking: the paper's combined velocity-tracking run (Sec. VI-A, Fig. 2) on the
// simulated Tron1, NMPC + WBC closed in MuJoCo: an in-place spin, a weave around two cones and a
// fast forward acceleration, as one scripted command profile.
//
//   velocity_tracking [--out DIR] [--nmpc-rate HZ] [--rti] [--planner-thread] [--measured-delay]
//                     [--estimator]
//
// --estimator: the controllers run on the state estimator (docs/estimation.md) fed by the
// simulated sensors with SensorNoise::tron1(), instead of on the true state.
//
// Prints the RMSE of forward speed and yaw rate per segment and writes DIR/velocity_tracking.csv,
// DIR/velocity_tracking.png (desired vs measured, segments shaded, as Fig. 2), DIR/path.png and
// DIR/filmstrip.png (key frames, rendered off-screen when EGL is available).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "pedi/sim/offscreen_renderer.hpp"

namespace {

double ramp(double t, double t0, double t1) { return std::clamp((t - t0) / (t1 - t0), 0.0, 1.0); }

/// The scripted command: forward speed [m/s] and yaw rate [rad/s] at time t.
struct Profile {
  struct Segment {
    const char* name;
    double t0, t1;
  };
  // stand | spin two full turns (peak 3.0 rad/s) | weave at 0.8 m/s | accelerate to 1.6 m/s | stop
  std::vector<Segment> segments{{"stand", 0.0, 2.0},
                                {"spin", 2.0, 7.0},
                                {"weave", 7.0, 16.6},
                                {"accelerate", 16.6, 21.6},
                                {"stop", 21.6, 23.6}};
  static constexpr double kSpinRate = 4.0 * M_PI / 4.2;  // 2 turns over the 5 s segment's ramps
  static constexpr double kWeaveSpeed = 0.8, kWeaveHeading = 0.6, kWeavePeriod = 4.0;
  static constexpr double kTopSpeed = 1.6;

  double v(double t) const {
    const Segment& weave = segments[2];
    const Segment& acc = segments[3];
    if (t >= weave.t0 && t < weave.t1)
      return kWeaveSpeed * ramp(t, weave.t0, weave.t0 + 0.8) *
             (1.0 - ramp(t, weave.t1 - 0.8, weave.t1));
    if (t >= acc.t0 && t < acc.t1)
      return kTopSpeed * ramp(t, acc.t0, acc.t0 + 1.2) * (1.0 - ramp(t, acc.t1 - 1.0, acc.t1));
    return 0.0;
  }
  double w(double t) const {
    const Segment& spin = segments[1];
    const Segment& weave = segments[2];
    if (t >= spin.t0 && t < spin.t1)
      return kSpinRate * ramp(t, spin.t0, spin.t0 + 0.8) * (1.0 - ramp(t, spin.t1 - 0.8, spin.t1));
    // Slalom: heading psi(s) = 0.6 sin(2 pi s / 4) r(s) over two periods, r ramping in over the
    // first and out over the last second so that the yaw rate starts and ends at zero.
    const double s = t - (weave.t0 + 0.8), S = 2.0 * kWeavePeriod;
    if (s >= 0.0 && s < S) {
      const double om = 2.0 * M_PI / kWeavePeriod;
      const double u0 = std::clamp(s, 0.0, 1.0), u1 = std::clamp(S - s, 0.0, 1.0);
      const double r = (3 * u0 * u0 - 2 * u0 * u0 * u0) * (3 * u1 * u1 - 2 * u1 * u1 * u1);
      const double dr =
          (s < 1.0 ? 6 * u0 - 6 * u0 * u0 : 0.0) - (S - s < 1.0 ? 6 * u1 - 6 * u1 * u1 : 0.0);
      return kWeaveHeading * (om * std::cos(om * s) * r + std::sin(om * s) * dr);
    }
    return 0.0;
  }
  double end() const { return segments.back().t1; }
  int segmentAt(double t) const {
    for (std::size_t i = 0; i < segments.size(); ++i)
      if (t >= segments[i].t0 && t < segments[i].t1) return static_cast<int>(i);
    return -1;
  }
};

/// The commanded weave path from the weave's start (origin, heading 0), and the two cones: the
/// first where the path is furthest left, the second where it is back on its start line, both
/// on the line halfway between.
void weaveCones(const Profile& p, Eigen::Vector3d& c1, Eigen::Vector3d& c2) {
  const double dt = 1e-3, t0 = p.segments[2].t0, s1 = 0.8 + 0.5 * Profile::kWeavePeriod,
               s2 = 0.8 + Profile::kWeavePeriod;
  double x = 0, y = 0, yaw = 0, ymax = 0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  for (double t = t0; t < t0 + s2 + 1e-9; t += dt) {
    if (std::abs(t - (t0 + s1)) < 0.5 * dt) a = {x, y};
    x += dt * p.v(t) * std::cos(yaw);
    y += dt * p.v(t) * std::sin(yaw);
    yaw += dt * p.w(t);
    ymax = std::max(ymax, y);
  }
  b = {x, y};
  c1 = Eigen::Vector3d(a.x(), 0.5 * ymax, 0.2);
  c2 = Eigen::Vector3d(b.x(), 0.5 * ymax, 0.2);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/velocity_tracking";
  pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
  pedi::sim::ClosedLoopConfig loop_cfg;
  pedi::sim::MujocoSimConfig sim_cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--nmpc-rate" && i + 1 < argc)
      cfg.nmpc_rate_hz = std::atof(argv[++i]);
    else if (a == "--rti")
      cfg.use_rti = true;
    else if (a == "--planner-thread")
      loop_cfg.planner_thread = true;
    else if (a == "--measured-delay")
      loop_cfg.delay_from_solve_time = true;
    else if (a == "--estimator")
      loop_cfg.use_estimator = true, sim_cfg.noise = pedi::sim::SensorNoise::tron1();
    else {
      std::fprintf(
          stderr,
          "usage: %s [--out DIR] [--nmpc-rate HZ] [--rti] [--planner-thread] [--measured-delay] "
          "[--estimator]\n",
          argv[0]);
      return 2;
    }
  }
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::TrbParams params = pedi::rbd::trbParamsFromUrdf(robot);
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_cones.xml"), robot, sim_cfg);
  sim.reset(
      pedi::sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m));
  const Profile prof;
  Eigen::Vector3d cone1, cone2;  // on the commanded path from the weave's start
  weaveCones(prof, cone1, cone2);
  bool cones_placed = false;
  // Key frames of the filmstrip: standing, spinning, three points of the weave, at speed, stopped.
  const std::vector<double> key_times{1.0, 4.0, 9.0, 11.0, 13.0, 19.5, 23.5};
  std::size_t next_key = 0;
  pedi::sim::RenderOptions render_opt;
  render_opt.msaa_samples = 0;
  pedi::sim::OffscreenRenderer renderer(sim.model(), 320, 240, render_opt);
  std::vector<pedi::sim::RgbImage> frames;
  pedi::LocomotionController ctrl(robot, params, cfg);
  pedi::sim::ClosedLoopRunner loop(sim, ctrl, loop_cfg);

  std::printf(
      "velocity_tracking: spin %.1f rad/s, weave %.1f m/s around two cones %.2f m apart, "
      "accelerate to %.1f m/s\n",
      Profile::kSpinRate, Profile::kWeaveSpeed, (cone2 - cone1).norm(), Profile::kTopSpeed);
  std::printf("NMPC %.0f Hz (%s%s), WBC 800 Hz, state 1 kHz (%s), physics %.2f ms\n",
              cfg.nmpc_rate_hz, cfg.use_rti ? "real-time iterations" : "warm-started solves",
              loop_cfg.planner_thread ? ", own thread" : "",
              loop_cfg.use_estimator ? "estimator, tron1 sensor noise" : "true state",
              1e3 * sim.physicsDt());
  pedi::sim::CsvLog log(out_dir + "/velocity_tracking.csv",
                        {"t", "segment", "v_des", "v", "w_des", "w", "x", "y", "z", "pitch", "yaw",
                         "nmpc_iterations", "nmpc_ms", "nmpc_ok", "wbc_ok"});
  const double T = prof.end();
  const int log_every = static_cast<int>(std::lround(0.01 / sim.physicsDt()));
  const std::size_t nseg = prof.segments.size();
  std::vector<double> se_v(nseg, 0.0), se_w(nseg, 0.0), peak_v(nseg, 0.0), peak_w(nseg, 0.0);
  std::vector<long> cnt(nseg, 0);
  double t_fell = -1.0, next_progress = 0.0;
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  long n = 0;
  loop.run(T, [&] {
    const double t = loop.time();
    pedi::LocomotionCommand cmd;
    cmd.forward_speed_mps = prof.v(t);
    cmd.yaw_rate_radps = prof.w(t);
    ctrl.setCommand(cmd);
    if (!cones_placed && t >= prof.segments[2].t0) {
      // Where the robot starts the weave: the cones go on its commanded path from there.
      sim.trueState(q, v);
      const pedi::sim::TorsoMotion m0 = pedi::sim::torsoMotion(q, v);
      const Eigen::AngleAxisd Rz(m0.rpy.z(), Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d p0(q[0], q[1], 0.0);
      cone1 = p0 + Rz * cone1;
      cone2 = p0 + Rz * cone2;
      sim.setGeomPosition("cone_1", cone1);
      sim.setGeomPosition("cone_2", cone2);
      cones_placed = true;
    }
    if (++n % log_every) return;
    sim.trueState(q, v);
    const pedi::sim::TorsoMotion m = pedi::sim::torsoMotion(q, v);
    if (next_key < key_times.size() && t >= key_times[next_key]) {
      if (renderer.available()) {
        pedi::sim::RenderCamera cam;
        cam.lookat = {q[0], q[1], 0.45};
        cam.distance = 2.6;
        char label[32];
        std::snprintf(label, sizeof(label), "t = %.1f s", t);
        frames.push_back(renderer.render(sim.model(), sim.data(), cam, label));
      }
      ++next_key;
    }
    const auto& st = ctrl.stats();
    const int seg = prof.segmentAt(t);
    log.row({t, double(seg), prof.v(t), m.forward_speed_mps, prof.w(t), m.omega_W.z(), q[0], q[1],
             q[2], m.rpy.y(), m.rpy.z(), double(st.last_nmpc_iterations),
             1e3 * st.last_nmpc_solve_time_s,
             st.last_nmpc_status == pedi::NmpcStatus::Solved ? 1.0 : 0.0,
             loop.lastWbcCommand().status == pedi::WbcStatus::Solved ? 1.0 : 0.0});
    if (seg >= 0) {
      se_v[seg] += std::pow(m.forward_speed_mps - prof.v(t), 2);
      se_w[seg] += std::pow(m.omega_W.z() - prof.w(t), 2);
      peak_v[seg] = std::max(peak_v[seg], std::abs(m.forward_speed_mps));
      peak_w[seg] = std::max(peak_w[seg], std::abs(m.omega_W.z()));
      ++cnt[seg];
    }
    if (q[2] < 0.5 && t_fell < 0.0) {
      t_fell = t;
      std::printf("  FELL at t = %.2f s\n", t);
    }
    if (t >= next_progress) {
      std::printf(
          "  t %5.1f / %.1f s  [%-10s] v %5.2f (cmd %5.2f) m/s  yaw rate %5.2f (cmd %5.2f) rad/s\n",
          t, T, seg >= 0 ? prof.segments[seg].name : "", m.forward_speed_mps, prof.v(t),
          m.omega_W.z(), prof.w(t));
      std::fflush(stdout);
      next_progress += 2.0;
    }
  });
  log.flush();
  const auto& st = ctrl.stats();
  std::printf("\nNMPC %ld solves (%ld not used), WBC %ld ticks (%ld on the fallback)\n",
              st.nmpc_solves, st.nmpc_failures, st.wbc_ticks, st.wbc_failures);
  std::printf("%-11s %14s %16s %14s %16s\n", "segment", "RMSE v [m/s]", "RMSE yaw [rad/s]",
              "peak |v| [m/s]", "peak |yaw| [r/s]");
  for (std::size_t s = 0; s < nseg; ++s) {
    if (!cnt[s]) continue;
    std::printf("%-11s %14.3f %16.3f %14.2f %16.2f\n", prof.segments[s].name,
                std::sqrt(se_v[s] / cnt[s]), std::sqrt(se_w[s] / cnt[s]), peak_v[s], peak_w[s]);
  }
  std::printf("asked for: spin >= 2 rad/s (reached %.2f), forward >= 1.5 m/s (reached %.2f)\n",
              peak_w[1], peak_v[3]);
  const pedi::sim::ClosedLoopTiming& tm = loop.timing();
  if (loop_cfg.planner_thread)
    std::printf("wall time: paced to the wall clock, the NMPC on its own thread\n");
  else
    std::printf("wall time: physics %.2f s, WBC %.2f s, NMPC %.2f s; real-time factor %.1f\n",
                tm.physics_s, tm.wbc_s, tm.nmpc_s, T / tm.total());
  char args[512];
  std::snprintf(args, sizeof(args), "%s %s %.4f %.4f %.4f %.4f", log.path().c_str(),
                out_dir.c_str(), cone1.x(), cone1.y(), cone2.x(), cone2.y());
  if (pedi::examples::runPlotScript(
          std::string(PEDI_SOURCE_DIR) + "/examples/velocity_tracking/plot_velocity_tracking.py",
          args))
    std::printf("plots: %s/velocity_tracking.png, %s/path.png\n", out_dir.c_str(), out_dir.c_str());
  if (!renderer.available())
    std::printf("filmstrip skipped: %s\n", renderer.why());
  else if (pedi::sim::writeFilmstrip(out_dir + "/filmstrip.png", frames, 0))
    std::printf("filmstrip: %s/filmstrip.png (%zu key frames)\n", out_dir.c_str(), frames.size());
  std::printf("CSV log: %s\n", log.path().c_str());
  std::printf("result: %s\n", t_fell < 0.0 ? "stayed up through every segment" : "FELL");
  return t_fell < 0.0 ? 0 : 1;
}
