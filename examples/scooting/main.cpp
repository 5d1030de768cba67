// scooting: the paper's scooting experiment (Sec. VI-B, Fig. 1b) in closed loop on the simulated
// Tron1: both wheels on a free 4 kg board (wheel/board mu 1.0, board/ground 0.3, wheel/ground
// 0.8), the planner's accelerate-brake cycles lifted to TRBO-1D NMPC references, NMPC + WBC in
// MuJoCo, the board's pose streamed at 250 Hz as by motion capture.
//
//   scooting [--out DIR] [--cycles N] [--mass KG] [--noise-mm S] [--replan]
//            [--timing T_ACC,T_BRAKE,T_SETTLE] [--torso-speed MPS] [--board-speed MPS]
//
// Prints the board's displacement per cycle and in total next to the paper's 0.228 m over 8
// cycles, and the mechanism (the forward force on the board while braking, the normal force's
// drop); writes DIR/scooting.csv and DIR/scooting.png (lambda_x, lambda_z measured and
// planned, x_o, sliding intervals shaded, as Fig. 1b). Default DIR: out/scooting.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/plot_csv.hpp"
#include "pedi/sim/scooting_run.hpp"

int main(int argc, char** argv) {
  std::string out_dir = "out/scooting";
  pedi::sim::ScootingRunConfig cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--out" && has) {
      out_dir = argv[++i];
    } else if (a == "--cycles" && has) {
      cfg.cycles = std::atoi(argv[++i]);
    } else if (a == "--mass" && has) {
      cfg.board_mass_kg = std::atof(argv[++i]);
    } else if (a == "--noise-mm" && has) {
      cfg.object_position_noise_std_m = 1e-3 * std::atof(argv[++i]);
    } else if (a == "--replan") {
      cfg.replan_each_cycle = true;
    } else if (a == "--timing" && has) {
      double d[3];
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &d[0], &d[1], &d[2]) != 3) {
        std::fprintf(stderr, "--timing needs three durations, e.g. 0.5,0.2,0.5\n");
        return 2;
      }
      cfg.cycle.phases = pedi::ScootingProblem::scootingCycle(d[0], d[1], d[2]).phases;
    } else if (a == "--torso-speed" && has) {
      cfg.cycle.limits.torso_speed_max = std::atof(argv[++i]);
    } else if (a == "--board-speed" && has) {
      cfg.cycle.limits.object_speed_max = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: scooting [--out DIR] [--cycles N] [--mass KG] [--noise-mm S] "
                   "[--replan] [--timing T_ACC,T_BRAKE,T_SETTLE] [--torso-speed MPS] "
                   "[--board-speed MPS]\n");
      return 2;
    }
  }
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  std::printf("settling on the %.1f kg board and planning %d cycles ...\n", cfg.board_mass_kg,
              cfg.cycles);
  std::fflush(stdout);
  pedi::sim::ScootingRun run(robot, cfg);
  const pedi::ScootingPlan& plan = run.plan();
  std::printf(
      "plan: %s%s%s, %d cycles of %.2f s, planned displacement %.4f m (%.4f m/cycle), "
      "%.2f s of solves\n",
      pedi::toString(plan.status), plan.message.empty() ? "" : ": ", plan.message.c_str(),
      cfg.cycles, run.cycleDuration(), plan.displacement_m, plan.displacement_m / cfg.cycles,
      plan.solve_time_s);
  std::fflush(stdout);

  pedi::sim::CsvLog log(out_dir + "/scooting.csv",
                        {"t", "cycle", "slip_planned", "lambda_x", "lambda_z", "lambda_x_plan",
                         "lambda_z_plan", "lambda_x_nmpc", "lambda_z_nmpc", "x_o", "x_o_plan",
                         "v_o", "torso_z", "pitch", "torso_speed"});
  const pedi::sim::ScootingResult& r = run.run(
      [&](const pedi::sim::ScootingSample& s) {
        log.row({s.t_s, static_cast<double>(s.cycle), s.planned_slip ? 1.0 : 0.0,
                 s.lambda_measured_N.x(), s.lambda_measured_N.z(), s.lambda_planned_N.x(),
                 s.lambda_planned_N.z(), s.lambda_nmpc_N.x(), s.lambda_nmpc_N.z(), s.x_o_measured_m,
                 s.x_o_planned_m, s.v_o_measured_mps, s.torso_height_m, s.torso_pitch_rad,
                 s.torso_speed_mps});
      },
      [](int c, const pedi::sim::ScootingResult& res) {
        std::printf("  cycle %d: board moved %.4f m (planned %.4f m), total %.4f m\n", c,
                    res.displacement_m.back(),
                    c <= static_cast<int>(res.planned_displacement_m.size())
                        ? res.planned_displacement_m[c - 1]
                        : 0.0,
                    res.total_displacement_m);
        std::fflush(stdout);
      });
  log.flush();
  if (!plan.ok()) {
    std::printf("no plan: the robot stood on the board instead (fell: %s)\n",
                r.fell ? "yes" : "no");
    return 1;
  }
  std::printf(
      "\nboard displacement over %d cycles: %.4f m measured (%.4f m/cycle), %.4f m "
      "planned\n",
      r.cycles, r.total_displacement_m, r.total_displacement_m / r.cycles, r.planned_total_m);
  std::printf("paper (hardware): 0.228 m over 8 cycles (0.0285 m/cycle)\n");
  std::printf("mechanism (measured on the wheels, both together):\n");
  std::printf(
      "  braking: forward force on the board peak %.1f N, mean %.1f N (the board's "
      "static friction at rest: %.1f N)\n",
      r.brake_forward_force_peak_N, r.brake_forward_force_mean_N,
      cfg.cycle.limits.mu_object_ground * (r.lambda_z_static_N + cfg.board_mass_kg * 9.81));
  std::printf(
      "  normal force: %.1f N standing, %.1f N accelerating (stick), %.1f N braking "
      "(slip): %.1f N (%.0f %%) lower while braking\n",
      r.lambda_z_static_N, r.lambda_z_accel_mean_N, r.lambda_z_brake_mean_N,
      r.lambda_z_static_N - r.lambda_z_brake_mean_N,
      100.0 * (1.0 - r.lambda_z_brake_mean_N / r.lambda_z_static_N));
  std::printf(
      "  board sliding (|v_o| > 2 cm/s): %.0f %% of the planned slip time, %.0f %% of "
      "the stick time\n",
      100.0 * r.board_sliding_fraction_in_slip, 100.0 * r.board_sliding_fraction_in_stick);
  std::printf("wheels on the board: closest approach to its edge %.3f m\n",
              r.wheel_edge_margin_min_m);
  if (cfg.replan_each_cycle)
    std::printf("re-plans: %d (%d failed), slowest %.3f s\n", r.replans, r.replan_failures,
                r.replan_time_max_s);
  std::printf(
      "robot fell: %s; NMPC solves %ld (%ld not used), WBC failures %ld; %.1f s "
      "simulated in %.1f s\n",
      r.fell ? "YES" : "no", r.controller.nmpc_solves, r.controller.nmpc_failures,
      r.controller.wbc_failures, r.sim_time_s, r.wall_time_s);
  std::printf("log: %s\n", log.path().c_str());
  if (pedi::examples::runPlotScript(
          std::string(PEDI_SOURCE_DIR) + "/examples/scooting/plot_scooting.py",
          "\"" + log.path() + "\" \"" + out_dir + "/scooting.png\""))
    std::printf("plot: %s/scooting.png\n", out_dir.c_str());
  return r.fell ? 1 : 0;
}
