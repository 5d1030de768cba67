#pragma once
// Ipopt settings of the robot-object motion planners (scooting, lateral slide).
#include <string>

namespace pedi {

struct PlannerOptions {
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

}  // namespace pedi
