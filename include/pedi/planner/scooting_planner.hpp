#pragma once
// Robot-object motion planner for scooting (paper Sec. V-A): solves the ScootingTranscription
// with Ipopt (MUMPS), exact sparse Jacobians from the generated sagittal model and, by default,
// the exact Lagrangian Hessian (generated weighted Hessian); limited-memory BFGS on request.
// Ipopt stays behind the implementation file; this header needs Eigen and std only.
#include <string>

#include "pedi/planner/planner_options.hpp"
#include "pedi/planner/scooting_plan.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

using ScootingPlannerOptions = PlannerOptions;

class ScootingPlanner {
 public:
  explicit ScootingPlanner(const ScootingPlannerOptions& options = {}) : options_(options) {}

  /// Validates and solves. Never throws on a bad or infeasible task: see ScootingPlan::status.
  /// `warm_start` (optional): a previous plan with the same number of intervals.
  ScootingPlan plan(const ScootingProblem& problem, const ScootingPlan* warm_start = nullptr) const;

  /// Empty when the problem is well formed, else the reason (used for InvalidInput).
  static std::string validate(const ScootingProblem& problem);

  ScootingPlannerOptions& options() { return options_; }

 private:
  ScootingPlannerOptions options_;
};

}  // namespace pedi
