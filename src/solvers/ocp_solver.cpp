// What the OCP back ends share (ocp_solver.hpp).
#include "pedi/solvers/ocp_solver.hpp"

namespace pedi::ocp {

const char* toString(SolverStatus s) {
  switch (s) {
    case SolverStatus::Solved:
      return "solved";
    case SolverStatus::MaxIterations:
      return "max iterations";
    case SolverStatus::TimeLimit:
      return "time limit";
    case SolverStatus::LocalInfeasibility:
      return "local infeasibility";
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
