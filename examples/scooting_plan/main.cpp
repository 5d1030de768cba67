// scooting_plan: the robot-object motion planner on the paper's scooting task (Sec. V-A, VI-B):
// one accelerate / brake (slip) / settle cycle of Tron1 on a 4 kg board (mu_o 0.3, wheel/board
// mu 1.0), its phase timing optimised with NLopt, then 8 cycles chained (each planned from the
// previous cycle's end state) next to the hardware result (0.228 m over 8 cycles).
//
//   scooting_plan [--out DIR] [--cycles N] [--no-timing] [--quasi-newton] [--mass KG]
//
// Writes DIR/scooting_plan.csv and DIR/scooting_plan.png (lambda_x, lambda_z, x_o; sliding
// intervals shaded; python3-matplotlib). Default DIR: out/scooting_plan.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/plot_csv.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/cycle_timing.hpp"
#include "pedi/planner/scooting_planner.hpp"

namespace sg = pedi::sagittal;

int main(int argc, char** argv) {
  std::string out_dir = "out/scooting_plan";
  int cycles = 8;
  bool timing = true, quasi_newton = false;
  double mass = 4.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (a == "--cycles" && i + 1 < argc) {
      cycles = std::atoi(argv[++i]);
    } else if (a == "--mass" && i + 1 < argc) {
      mass = std::atof(argv[++i]);
    } else if (a == "--no-timing") {
      timing = false;
    } else if (a == "--quasi-newton") {
      quasi_newton = true;
    } else {
      std::fprintf(stderr,
                   "usage: scooting_plan [--out DIR] [--cycles N] [--no-timing] "
                   "[--quasi-newton] [--mass KG]\n");
      return 2;
    }
  }
  pedi::ScootingProblem cycle = pedi::ScootingProblem::scootingCycle();
  cycle.params.object_mass_kg = mass;
  pedi::ScootingPlannerOptions popt;
  popt.exact_hessian = !quasi_newton;
  const pedi::ScootingPlanner planner(popt);

  const pedi::ScootingPlan hand = planner.plan(cycle);
  std::printf(
      "hand-set timing (accelerate %.2f s, brake/slip %.2f s, settle %.2f s, %d intervals):\n",
      cycle.phases[0].duration_s, cycle.phases[1].duration_s, cycle.phases[2].duration_s,
      cycle.numIntervals());
  std::printf("  %s (%s), displacement %.4f m, %d iterations, %.3f s, Hessian: %s\n",
              pedi::toString(hand.status), hand.message.c_str(), hand.displacement_m,
              hand.iterations, hand.solve_time_s, quasi_newton ? "L-BFGS" : "exact");
  if (!hand.ok()) return 1;

  if (timing) {
    pedi::CycleTimingOptions topt;
    topt.planner = popt;
    const pedi::CycleTimingResult r = pedi::optimiseCycleTiming(cycle, topt);
    std::printf("NLopt COBYLA cycle timing (cycle <= %.2f s): %d solves (%d failed), %.2f s\n",
                cycle.duration(), r.evaluations, r.failed_evaluations, r.total_time_s);
    std::printf("  durations %.3f / %.3f / %.3f s -> %.3f / %.3f / %.3f s\n",
                r.initial_durations_s[0], r.initial_durations_s[1], r.initial_durations_s[2],
                r.best_durations_s[0], r.best_durations_s[1], r.best_durations_s[2]);
    std::printf("  displacement per cycle %.4f m -> %.4f m (%+.1f %%)\n", r.initial_displacement_m,
                r.best_displacement_m,
                100.0 * (r.best_displacement_m / r.initial_displacement_m - 1.0));
    if (r.best_plan.ok())
      for (size_t i = 0; i < cycle.phases.size(); ++i)
        cycle.phases[i].duration_s = r.best_durations_s[i];
  }

  std::filesystem::create_directories(out_dir);
  const std::string csv = out_dir + "/scooting_plan.csv";
  FILE* f = std::fopen(csv.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", csv.c_str());
    return 1;
  }
  std::fprintf(f, "t,cycle,slip,x_t,z_t,pitch,x_w,x_o,v_o,f_x,f_z,tau,lambda_x,lambda_z,f_o,N\n");
  pedi::ScootingPlan prev;
  double t0 = 0.0, total = 0.0;
  std::printf("%-6s %-12s %-12s\n", "cycle", "dx_o [m]", "x_o [m]");
  for (int c = 0; c < cycles; ++c) {
    const pedi::ScootingPlan plan = planner.plan(cycle, prev.ok() ? &prev : nullptr);
    if (!plan.ok()) {
      std::printf("cycle %d: %s (%s)\n", c + 1, pedi::toString(plan.status), plan.message.c_str());
      std::fclose(f);
      return 1;
    }
    total += plan.displacement_m;
    std::printf("%-6d %-12.4f %-12.4f\n", c + 1, plan.displacement_m, total);
    const double g = cycle.params.gravity_mps2, mo = cycle.params.object_mass_kg;
    for (int k = 0; k < plan.numIntervals(); ++k) {
      const auto x = plan.x.col(k);
      const auto u = plan.u.col(k);
      std::fprintf(f,
                   "%.4f,%d,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n",
                   t0 + plan.t[k], c + 1, plan.slip[k] ? 1 : 0, x[sg::kTorsoX], x[sg::kTorsoZ],
                   x[sg::kPitch], x[sg::kWheelX], x[sg::kObjectX], x[sg::kVel + sg::kObjectX],
                   u[sg::kForceX], u[sg::kForceZ], u[sg::kTorque], u[sg::kGrfX], u[sg::kGrfZ],
                   u[sg::kObjectFriction], u[sg::kGrfZ] + mo * g);
    }
    t0 += plan.t[plan.numIntervals()];
    // the next cycle starts where this one ended (at rest, shifted with the board)
    cycle.x_init = plan.x.col(plan.numIntervals());
    cycle.x_init.tail<7>().setZero();
    prev = plan;
  }
  std::fclose(f);
  std::printf(
      "total over %d cycles: %.4f m (paper, hardware: 0.228 m over 8 cycles, %.4f m per "
      "cycle)\n",
      cycles, total, 0.228 / 8.0);
  if (pedi::examples::runPlotScript(
          std::string(PEDI_SOURCE_DIR) + "/examples/scooting_plan/plot_scooting_plan.py",
          "\"" + csv + "\" \"" + out_dir + "/scooting_plan.png\""))
    std::printf("plot: %s/scooting_plan.png\n", out_dir.c_str());
  return 0;
}
