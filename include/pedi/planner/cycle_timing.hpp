#pragma once
// Phase timing of a scooting cycle: an NLopt derivative-free search (COBYLA by default) over the
// phase durations around the collocation solve (ScootingPlanner), maximising the object
// displacement per cycle under the planner's limits and a bound on the cycle duration. The
// interval count of every phase stays fixed (the step length scales with the duration), so the
// objective is smooth in the durations and each solve warm-starts from the best plan so far.
#include <string>
#include <vector>

#include "pedi/planner/scooting_plan.hpp"
#include "pedi/planner/scooting_planner.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

enum class CycleTimingMethod { Cobyla, Bobyqa, NelderMead };

struct CycleTimingOptions {
  CycleTimingMethod method = CycleTimingMethod::Cobyla;
  double min_phase_s = 0.08;       ///< lower bound of every phase duration
  double max_phase_s = 1.0;        ///< upper bound of every phase duration
  double max_cycle_s = 0.0;        ///< bound on the sum; <= 0: the initial cycle's duration
  int max_evaluations = 40;        ///< collocation solves
  double initial_step_s = 0.05;    ///< NLopt's initial step on the durations
  double xtol_s = 2e-3;            ///< stop when the durations move less than this
  ScootingPlannerOptions planner;  ///< options of every inner solve
};

struct CycleTimingResult {
  PlannerStatus status = PlannerStatus::InvalidInput;  ///< of the best plan
  std::string message;
  std::vector<double> initial_durations_s, best_durations_s;
  double initial_displacement_m = 0.0;  ///< hand-set timing (0 when its solve failed)
  double best_displacement_m = 0.0;     ///< never below initial_displacement_m
  int evaluations = 0;
  int failed_evaluations = 0;  ///< inner solves that did not reach Solved
  double total_time_s = 0.0;
  ScootingPlan best_plan;
};

/// Optimises the durations of `problem.phases` (the maximise-displacement form, no target).
CycleTimingResult optimiseCycleTiming(const ScootingProblem& problem,
                                      const CycleTimingOptions& options = {});

}  // namespace pedi
