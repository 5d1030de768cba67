#pragma once
// Outcome of a robot-object motion planning call.

namespace pedi {

enum class PlannerStatus {
  Solved,         ///< converged to a plan that satisfies every constraint to tolerance
  Infeasible,     ///< the task cannot be met (object too heavy, target too far, ...)
  MaxIterations,  ///< iteration or time limit reached before convergence
  InvalidInput,   ///< the problem description is malformed (NaN, non-positive durations, ...)
  SolverError,    ///< the NLP solver failed for another reason (numerical trouble, ...)
};

/// "Solved", "Infeasible", ...
const char* toString(PlannerStatus s);

}  // namespace pedi
