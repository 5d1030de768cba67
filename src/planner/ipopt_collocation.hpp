#pragma once
// Ipopt (MUMPS) back end of the planners: solves a CollocationNlp with its exact sparse
// Jacobian and, by default, its exact Lagrangian Hessian, and maps Ipopt's outcome and the
// plan's own violation check to a PlannerStatus. Internal to the library (Ipopt stays behind it).
#include <Eigen/Core>
#include <string>

#include "pedi/planner/collocation_nlp.hpp"
#include "pedi/planner/planner_options.hpp"
#include "pedi/planner/planner_status.hpp"

namespace pedi::detail {

struct CollocationSolve {
  PlannerStatus status = PlannerStatus::SolverError;
  std::string message;
  Eigen::VectorXd z;  ///< the returned point (empty when Ipopt returned none)
  double max_violation = 0.0;
  int iterations = 0;
};

/// Never throws: exceptions become SolverError with the message.
CollocationSolve solveWithIpopt(const CollocationNlp& nlp, const Eigen::VectorXd& z0,
                                const PlannerOptions& options);

}  // namespace pedi::detail
