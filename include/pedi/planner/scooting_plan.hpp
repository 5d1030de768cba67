#pragma once
// The planner's output: time-indexed sagittal robot-object states and contact-force profiles.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pedi/planner/planner_status.hpp"

namespace pedi {

struct ScootingPlan {
  PlannerStatus status = PlannerStatus::InvalidInput;
  std::string message;
  Eigen::VectorXd t;       ///< knot times, N+1 [s]
  Eigen::MatrixXd x;       ///< 14 x (N+1) sagittal states (pedi::sagittal indices)
  Eigen::MatrixXd u;       ///< 6 x N inputs per interval [f_x, f_z, tau, lambda_x, lambda_z, f_o]
  std::vector<bool> slip;  ///< s_k per interval
  std::vector<bool> on_object;  ///< contact schedule per interval
  double displacement_m = 0.0;  ///< x_o(T) - x_o(0)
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
