#pragma once
// The internals of an Nmpc, for tests and benchmarks only (a controller has no use for them):
// the OCP it solves, the solver back end and the stage model. Changing them behind the Nmpc's
// back voids its guarantees.
#include "pedi/nmpc/nmpc.hpp"

namespace pedi {

struct NmpcTestAccess {
  static ocp::OcpProblem& problem(Nmpc& nmpc) { return *nmpc.problem_; }
  static ocp::OcpSolver& solver(Nmpc& nmpc) { return *nmpc.solver_; }
  static NmpcStageModel& stageModel(Nmpc& nmpc) { return *nmpc.model_; }
  static const NmpcStageModel& stageModel(const Nmpc& nmpc) { return *nmpc.model_; }
};

}  // namespace pedi
