#pragma once
// What every planar robot-object plan holds (ScootingPlan, LateralSlidePlan add their own):
// the outcome, the knot times, the states and inputs of the planner's planar model, the
// stick/slip schedule and the solve's figures.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pedi/planner/planner_status.hpp"

namespace pedi {

struct PlanarPlan {
  PlannerStatus status = PlannerStatus::InvalidInput;
  std::string message;
  Eigen::VectorXd t;            ///< knot times, N+1 [s]
  Eigen::MatrixXd x;            ///< nx x (N+1) states of the planar model
  Eigen::MatrixXd u;            ///< nu x N inputs, one per interval
  std::vector<bool> slip;       ///< s_k per interval
  double displacement_m = 0.0;  ///< object position at the end minus at the start [m]
  double cost = 0.0;
  double max_violation = 0.0;  ///< largest constraint / bound violation of the returned plan
  int iterations = 0;
  double solve_time_s = 0.0;
  /// The solver's multipliers at the returned point (bounds of every variable, rows of the
  /// transcription): a primal-dual warm start for the next solve of the same size.
  Eigen::VectorXd bound_multipliers_lower, bound_multipliers_upper, constraint_multipliers;

  bool ok() const { return status == PlannerStatus::Solved; }
  int numIntervals() const { return static_cast<int>(u.cols()); }
};

}  // namespace pedi
