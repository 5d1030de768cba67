// What the OCP back ends share (ocp_solver.hpp).
#include "pedi/solvers/ocp_solver.hpp"

#include <cmath>

namespace pedi::ocp {

OptionCheck CommonSolverOptions::check() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (max_iterations < 0) return {"max_iterations", "must be >= 0"};
  if (!positive(tol)) return {"tol", "must be finite and > 0"};
  if (!(time_limit_s >= 0.0)) return {"time_limit_s", "must be >= 0"};
  if (!positive(mu_init)) return {"mu_init", "must be finite and > 0"};
  if (!positive(mu_init_warm)) return {"mu_init_warm", "must be finite and > 0"};
  return {};
}

const char* toString(SolverStatus s) {
  switch (s) {
    case SolverStatus::Solved:
      return "solved";
    case SolverStatus::MaxIterations:
      return "max iterations";
    case SolverStatus::TimeLimit:
      return "time limit";
    case SolverStatus::Infeasible:
      return "infeasible";
    case SolverStatus::NumericalFailure:
      return "numerical failure";
    case SolverStatus::InvalidInput:
      return "invalid input";
    case SolverStatus::NotSupported:
      return "not supported by this back end";
  }
  return "?";
}

}  // namespace pedi::ocp
