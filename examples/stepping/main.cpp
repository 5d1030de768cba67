// stepping: lateral steps on the simulated Tron1 (paper Sec. VI-A, Fig. 3a), NMPC + WBC in
// MuJoCo. Part 1 on flat ground: the left wheel lifts, steps 10 cm outward, lands, and steps
// back to the two-wheel stance. Part 2 in the desk scene: the right wheel steps onto the 2 cm
// object and back down.
//
//   stepping [--out DIR] [--offset M] [--swing S] [--rti]
//
// Prints per step the swing wheel's clearance, the landing error of the track width and the
// torso's height drop; writes DIR/stepping_{flat,object}.csv and .png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace {

struct StepResult {
  double clearance_m = 0.0;      ///< highest lowest-point of the swing wheel above its start
  double landing_error_m = 0.0;  ///< track width after landing minus the commanded one
  double height_drop_m = 0.0;    ///< largest drop of the base below its height before the step
  bool landed = false;           ///< the wheel carries load again after touchdown
};

struct Part {
  const char* name;
  const char* scene;
  int wheel;
  double offset_m;
  pedi::ContactMode landing;
  double object_top_m;
};

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/stepping";
  double offset = 0.10;
  bool rti = false;
  double swing = 0.3;  // [s]; single support is unstable for a point contact: keep it short
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--offset" && i + 1 < argc)
      offset = std::atof(argv[++i]);
    else if (a == "--rti")
      rti = true;
    else if (a == "--swing" && i + 1 < argc)
      swing = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--offset M] [--swing S] [--rti]\n", argv[0]);
      return 2;
    }
  }
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::TrbParams params = pedi::rbd::trbParamsFromUrdf(robot);
  const Part parts[] = {
      {"flat", "scene_flat.xml", 0, offset, pedi::ContactMode::Ground, 0.0},
      {"object", "scene_desk.xml", 1, -0.15, pedi::ContactMode::Object, 0.02},
  };
  bool all_ok = true;
  for (const Part& part : parts) {
    pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
    cfg.nmpc.limits.object_top_height = part.object_top_m;
    cfg.use_rti = rti;
    pedi::sim::MujocoSim sim(pedi::sim::sceneFile(part.scene), robot);
    if (part.landing == pedi::ContactMode::Object)
      sim.setBodyPosition("object", Eigen::Vector3d(0.0, -0.30, 0.01));  // beside the right wheel
    sim.reset(
        pedi::sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m));
    pedi::LocomotionController ctrl(robot, params, cfg);
    pedi::sim::ClosedLoopRunner loop(sim, ctrl);
    const char* site[2] = {"wheel_L_centre", "wheel_R_centre"};
    const int w = part.wheel;
    // Out at 3.0-3.6 s, back at 7.0-7.6 s, then stand until 10 s (the COM moves over the stance
    // wheel for 1.5 s before each lift-off, and back over 1.5 s after touchdown).
    struct Phase {
      double lift, touchdown, offset;
      pedi::ContactMode landing;
    };
    const Phase phases[2] = {{3.0, 3.0 + swing, part.offset_m, part.landing},
                             {7.0, 7.0 + swing, 0.0, pedi::ContactMode::Ground}};
    pedi::sim::CsvLog log(out_dir + "/stepping_" + part.name + ".csv",
                          {"t", "swing_z", "stance_z", "track", "base_z", "roll", "swing_load",
                           "stance_load", "swing_flag"});
    Eigen::VectorXd q(robot.nq()), v(robot.nv());
    const double track0 = (sim.sitePosition(site[0]) - sim.sitePosition(site[1])).y();
    StepResult res[2];
    double base_before[2] = {0, 0}, z_start[2] = {0, 0};
    bool fell = false;
    long n = 0;
    std::printf("stepping (%s): wheel %s, offset %+.2f m%s\n", part.name, w == 0 ? "left" : "right",
                part.offset_m,
                part.landing == pedi::ContactMode::Object ? ", onto the 2 cm object" : "");
    loop.run(10.0, [&] {
      const double t = loop.time();
      pedi::LocomotionCommand cmd;
      const int ph = t < 5.2 ? 0 : 1;
      cmd.step.wheel = w;
      cmd.step.lift_time_s = phases[ph].lift;
      cmd.step.touchdown_time_s = phases[ph].touchdown;
      cmd.step.lateral_offset_m = phases[ph].offset;
      cmd.step.landing_mode = phases[ph].landing;
      ctrl.setCommand(cmd);
      if (++n % 20) return;  // 200 Hz
      sim.trueState(q, v);
      const Eigen::Vector3d pw = sim.sitePosition(site[w]), ps = sim.sitePosition(site[1 - w]);
      const double track = (sim.sitePosition(site[0]) - sim.sitePosition(site[1])).y();
      const double load_sw =
          sim.normalContactForce(w == 0 ? "wheel_L_collision" : "wheel_R_collision");
      const double load_st =
          sim.normalContactForce(w == 0 ? "wheel_R_collision" : "wheel_L_collision");
      const Phase& P = phases[ph];
      const bool swing = t >= P.lift && t < P.touchdown;
      log.row({t, pw.z(), ps.z(), track, q[2], pedi::sim::torsoMotion(q, v).rpy.x(), load_sw,
               load_st, swing ? 1.0 : 0.0});
      StepResult& r = res[ph];
      if (t < P.lift - 0.5) {
        base_before[ph] = q[2];
        z_start[ph] = pw.z();
      }
      if (t >= P.lift - 0.5) r.height_drop_m = std::max(r.height_drop_m, base_before[ph] - q[2]);
      if (swing) r.clearance_m = std::max(r.clearance_m, pw.z() - z_start[ph]);
      if (t >= P.touchdown + 0.5 && t < P.touchdown + 0.505)
        r.landing_error_m = std::abs(track - (track0 + (w == 0 ? P.offset : -P.offset)));
      // Back on two wheels: each carries a quarter of the weight at the end of the phase.
      const double t_end = ph == 0 ? 5.2 : 10.0;
      if (t >= t_end - 0.05)
        r.landed = std::min(load_sw, load_st) > 0.25 * params.totalMass() * 9.81;
      if (q[2] < 0.5 && !fell) {
        fell = true;
        std::printf("  FELL at t = %.2f s\n", t);
      }
    });
    const auto& st = ctrl.stats();
    std::printf("  NMPC %ld solves (%ld failed), WBC %ld ticks (%ld failed)\n", st.nmpc_solves,
                st.nmpc_failures, st.wbc_ticks, st.wbc_failures);
    std::printf("  %-8s %14s %18s %16s %11s\n", "step", "clearance [m]", "landing error [m]",
                "height drop [m]", "two wheels");
    for (int ph = 0; ph < 2; ++ph)
      std::printf("  %-8s %14.3f %18.3f %16.3f %11s\n", ph == 0 ? "out" : "back",
                  res[ph].clearance_m, res[ph].landing_error_m, res[ph].height_drop_m,
                  res[ph].landed ? "yes" : "NO");
    all_ok = all_ok && !fell && res[0].landed && res[1].landed;
    log.flush();
    pedi::examples::plotCsv(log.path(), out_dir + "/stepping_" + part.name + ".png",
                            "swing_z,stance_z,track,base_z,roll,swing_load");
  }
  std::printf("result: %s\n", all_ok ? "all steps landed, stayed up" : "FAILED");
  return all_ok ? 0 : 1;
}
