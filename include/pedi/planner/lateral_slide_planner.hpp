#pragma once
// Robot-object motion planner for lateral sliding (paper Sec. V-A, VI-B): solves the
// LateralSlideTranscription with the planners' Ipopt back end (exact sparse Jacobians of the
// generated frontal model and of the hip-roll torque rows; exact Lagrangian Hessian by default,
// limited-memory BFGS on request). This header needs Eigen and std only.
#include <string>

#include "pedi/planner/lateral_slide_plan.hpp"
#include "pedi/planner/lateral_slide_problem.hpp"
#include "pedi/planner/planner_options.hpp"

namespace pedi {

class LateralSlidePlanner {
 public:
  explicit LateralSlidePlanner(const PlannerOptions& options = {}) : options_(options) {}

  /// Validates and solves. Never throws on a bad or infeasible task: see LateralSlidePlan::status.
  /// `warm_start` (optional): a previous plan with the same number of intervals.
  LateralSlidePlan plan(const LateralSlideProblem& problem,
                        const LateralSlidePlan* warm_start = nullptr) const;

  /// Empty when the problem is well formed, else the reason (used for InvalidInput).
  static std::string validate(const LateralSlideProblem& problem);
  /// Empty unless a cheap check proves the task infeasible without a solve (the object cannot
  /// start sliding, or a commanded distance takes the object wheel out of its reach), else why.
  static std::string infeasibility(const LateralSlideProblem& problem);

  PlannerOptions& options() { return options_; }

 private:
  PlannerOptions options_;
};

}  // namespace pedi
