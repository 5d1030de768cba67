#pragma once
// Ipopt (MUMPS) back end of the planners: solves a CollocationNlp with its exact sparse
// Jacobian and, by default, its exact Lagrangian Hessian, and maps Ipopt's outcome and the
// plan's own violation check to a PlannerStatus. Internal to the library (Ipopt stays behind it).
#include <Eigen/Core>
#include <string>

#include "pedi/planner/collocation_nlp.hpp"
#include "pedi/planner/planar_plan.hpp"
#include "pedi/planner/planner_options.hpp"
#include "pedi/planner/planner_status.hpp"

namespace pedi::detail {

struct CollocationSolve {
  PlannerStatus status = PlannerStatus::SolverError;
  std::string message;
  Eigen::VectorXd z;  ///< the returned point (empty when Ipopt returned none)
  Eigen::VectorXd z_lower, z_upper, lambda;  ///< its bound and row multipliers
  double max_violation = 0.0;
  int iterations = 0;
};

/// Never throws: exceptions become SolverError with the message. `duals` (optional): a plan whose
/// multipliers (of nlp's sizes) start Ipopt from a primal-dual point (warm_start_init_point,
/// barrier options.warm_start_mu_init).
CollocationSolve solveWithIpopt(const CollocationNlp& nlp, const Eigen::VectorXd& z0,
                                const PlannerOptions& options, const PlanarPlan* duals = nullptr);

/// The planners' solve: from nlp's initial guess, or from `warm` when it is a finite plan of
/// nlp's sizes (its first state replaced by the fixed initial state; its multipliers too when
/// options.warm_start_duals and they fit), fills plan's status, message, iterations,
/// max_violation and, when Ipopt returned a point, t, x, u, cost and the multipliers.
void solvePlan(const CollocationNlp& nlp, const PlanarPlan* warm, const PlannerOptions& options,
               PlanarPlan& plan);

}  // namespace pedi::detail
