#pragma once
// Robot-object motion planner for scooting (paper Sec. V-A): solves the ScootingTranscription
// with Ipopt (MUMPS), exact sparse Jacobians from the generated sagittal model and, by default,
// the exact Lagrangian Hessian (generated weighted Hessian); limited-memory BFGS on request.
// Ipopt stays behind the implementation file; this header needs Eigen and std only.
#include <string>

#include "pedi/planner/scooting_plan.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

struct ScootingPlannerOptions {
  bool exact_hessian = true;  ///< false: Ipopt's limited-memory quasi-Newton
  int max_iterations = 500;
  double tol = 1e-7;
  double constraint_tol = 1e-6;  ///< also the post-check on the returned plan [SI units]
  double time_limit_s = 60.0;
  int print_level = 0;
  std::string linear_solver = "mumps";
  /// With a warm start that carries multipliers: start Ipopt from the primal-dual point with
  /// the barrier at warm_start_mu_init (instead of the primal point only, barrier 0.1).
  bool warm_start_duals = true;
  double warm_start_mu_init = 1e-4;
};

class ScootingPlanner {
 public:
  explicit ScootingPlanner(const ScootingPlannerOptions& options = {}) : options_(options) {}

  /// Validates and solves. Never throws on a bad or infeasible task: see ScootingPlan::status.
  /// `warm_start` (optional): a previous plan with the same number of intervals (its
  /// multipliers, when present, start the duals too).
  ScootingPlan plan(const ScootingProblem& problem, const ScootingPlan* warm_start = nullptr) const;

  /// Empty when the problem is well formed, else the reason (used for InvalidInput).
  static std::string validate(const ScootingProblem& problem);

  ScootingPlannerOptions& options() { return options_; }

 private:
  ScootingPlannerOptions options_;
};

}  // namespace pedi
