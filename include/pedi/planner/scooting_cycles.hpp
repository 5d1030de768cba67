#pragma once
// Several scooting cycles planned one after the other: each cycle is the same problem started
// where the previous one ended (at rest, shifted with the board) and warm-started from it.
//
//   pedi::ScootingCycles c = pedi::planScootingCycles(planner, cycle, 8);
//   if (c.plan.ok()) liftScootingPlan(c.plan, c.problem, frame, model, t0, trajectory);
#include <vector>

#include "pedi/planner/scooting_plan.hpp"
#include "pedi/planner/scooting_planner.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

struct ScootingCycles {
  /// The cycle's phases repeated `cycles` times from the first cycle's x_init (what the plan
  /// solves, for liftScootingPlan).
  ScootingProblem problem;
  /// The cycles' plans end to end (knot times continue, shared knots once); status Solved when
  /// every cycle is, else the first failing cycle's status and message.
  ScootingPlan plan;
  std::vector<double> displacement_m;  ///< per planned cycle
  std::vector<double> solve_time_s;    ///< per planned cycle
};

/// Plans `cycles` cycles of `cycle` (its x_init starts the first; Periodic boundary). Stops at
/// the first cycle that is not Solved. `warm_start` (optional) seeds the first cycle.
ScootingCycles planScootingCycles(const ScootingPlanner& planner, const ScootingProblem& cycle,
                                  int cycles, const ScootingPlan* warm_start = nullptr);

}  // namespace pedi
