#pragma once
// Ipopt (MUMPS) back end of the planners: solves a CollocationNlp with its exact sparse
// Jacobian and, by default, its exact Lagrangian Hessian, and maps Ipopt's outcome and the
// plan's own violation check to a PlannerStatus. Internal to the library (Ipopt stays behind it).
#include <Eigen/Core>
#include <chrono>
#include <exception>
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

/// The planners' entry, in one order: `validate()` (a non-empty reason -> InvalidInput), then
/// the no-solve `infeasibility()` check (-> Infeasible), then `solve()`, whose exceptions become
/// SolverError; plan.solve_time_s is the wall time from the start, set when a solve was tried.
template <class Validate, class Infeasibility, class Solve>
void runPlanner(PlanarPlan& plan, Validate&& validate, Infeasibility&& infeasibility,
                Solve&& solve) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string why = validate();
  if (!why.empty()) {
    plan.status = PlannerStatus::InvalidInput;
    plan.message = "invalid input: " + why;
    return;
  }
  const std::string infeasible = infeasibility();
  if (!infeasible.empty()) {
    plan.status = PlannerStatus::Infeasible;
    plan.message = infeasible;
    return;
  }
  try {
    solve();
  } catch (const std::exception& e) {
    plan.status = PlannerStatus::SolverError;
    plan.message = std::string("exception: ") + e.what();
  }
  plan.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace pedi::detail
