// push_recovery: impulses on the torso of the standing, simulated Tron1 (NMPC + WBC in MuJoCo),
// forward and lateral, of increasing size, each from a fresh standing start. Prints the largest
// impulse survived in each direction.
//
//   push_recovery [--out DIR] [--duration S]
//
// A trial: stand 1 s, push for `duration` (default 0.1 s) at the torso's COM, then 3 s more;
// survived when the base stays above 0.6 m, tilts less than 0.5 rad and both wheels are back on
// the ground at the end. Writes DIR/push_recovery.csv (one row per trial) and, per direction, the
// time series of the largest survived push (DIR/push_{forward,lateral}.csv and .png).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace {

struct Trial {
  bool survived = false;
  double max_tilt_rad = 0.0, min_base_z_m = 1e9, max_travel_m = 0.0;
};

Trial runTrial(const pedi::rbd::RobotModel& robot, const pedi::TrbParams& params,
               const Eigen::Vector3d& impulse, double duration, const std::string& series_csv) {
  const pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot);
  sim.reset(
      pedi::sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m));
  pedi::LocomotionController ctrl(robot, params, cfg);
  pedi::sim::ClosedLoopRunner loop(sim, ctrl);
  std::unique_ptr<pedi::sim::CsvLog> log;
  if (!series_csv.empty())
    log = std::make_unique<pedi::sim::CsvLog>(
        series_csv,
        std::vector<std::string>{"t", "x", "y", "z", "roll", "pitch", "v_fwd", "v_lat"});
  Trial r;
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  bool pushed = false;
  long n = 0;
  loop.run(4.0, [&] {
    const double t = loop.time();
    if (!pushed && t >= 1.0) {
      sim.applyTorsoImpulse(impulse, duration);
      pushed = true;
    }
    if (++n % 20) return;
    sim.trueState(q, v);
    const pedi::sim::TorsoMotion m = pedi::sim::torsoMotion(q, v);
    const double tilt =
        std::acos(std::clamp(pedi::rotationFromEulerZyx(m.rpy).col(2).z(), -1.0, 1.0));
    r.max_tilt_rad = std::max(r.max_tilt_rad, tilt);
    r.min_base_z_m = std::min(r.min_base_z_m, q[2]);
    r.max_travel_m = std::max(r.max_travel_m, q.head<2>().norm());
    if (log) log->row({t, q[0], q[1], q[2], m.rpy.x(), m.rpy.y(), m.forward_speed_mps, v[1]});
  });
  const double weight = params.totalMass() * 9.81;
  const bool two_wheels = sim.normalContactForce("wheel_L_collision") > 0.2 * weight &&
                          sim.normalContactForce("wheel_R_collision") > 0.2 * weight;
  r.survived = r.min_base_z_m > 0.6 && r.max_tilt_rad < 0.5 && two_wheels;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/push_recovery";
  double duration = 0.1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--duration" && i + 1 < argc)
      duration = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--duration S]\n", argv[0]);
      return 2;
    }
  }
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::TrbParams params = pedi::rbd::trbParamsFromUrdf(robot);
  pedi::sim::CsvLog table(
      out_dir + "/push_recovery.csv",
      {"direction", "impulse_Ns", "survived", "max_tilt_rad", "min_base_z_m", "max_travel_m"});
  struct Direction {
    const char* name;
    Eigen::Vector3d axis;
    double step, max;
  };
  const Direction dirs[] = {{"forward", Eigen::Vector3d::UnitX(), 5.0, 80.0},
                            {"lateral", Eigen::Vector3d::UnitY(), 2.0, 40.0}};
  std::printf("push_recovery: impulses on the torso COM over %.2f s (robot mass %.2f kg)\n",
              duration, params.totalMass());
  double largest[2] = {0.0, 0.0};
  for (int d = 0; d < 2; ++d) {
    for (double J = dirs[d].step; J <= dirs[d].max + 1e-9; J += dirs[d].step) {
      const Trial r = runTrial(robot, params, J * dirs[d].axis, duration, "");
      table.row(
          {double(d), J, r.survived ? 1.0 : 0.0, r.max_tilt_rad, r.min_base_z_m, r.max_travel_m});
      std::printf("  %-8s %5.1f N s (dv %.2f m/s): %s  (max tilt %.3f rad, travel %.2f m)\n",
                  dirs[d].name, J, J / params.totalMass(), r.survived ? "survived" : "FELL",
                  r.max_tilt_rad, r.max_travel_m);
      std::fflush(stdout);
      if (!r.survived) break;
      largest[d] = J;
    }
    if (largest[d] > 0.0) {
      const std::string csv = out_dir + "/push_" + dirs[d].name + ".csv";
      runTrial(robot, params, largest[d] * dirs[d].axis, duration, csv);
      pedi::examples::plotCsv(csv, out_dir + "/push_" + dirs[d].name + ".png",
                              "x,y,z,roll,pitch,v_fwd,v_lat");
    }
  }
  std::printf("\nlargest impulse survived: forward %.1f N s, lateral %.1f N s\n", largest[0],
              largest[1]);
  return 0;
}
