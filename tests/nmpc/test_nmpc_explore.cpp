#include <gtest/gtest.h>

#include <cstdio>

#include "nmpc/nmpc_instances.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

TEST(NmpcExplore, AllInstances) {
  for (Instance inst :
       {Instance::StanceForward, Instance::Spin, Instance::LateralStep, Instance::TrboPush}) {
    for (auto be : {ocp::SolverBackend::RiccatiIpm, ocp::SolverBackend::Ipopt}) {
      NmpcConfig c = baseConfig(inst);
      c.backend = be;
      c.tol = 1e-9;
      c.max_iterations = 200;
      c.riccati.print_level = getenv("PRINT") ? 1 : 0;
      Nmpc nmpc(TrbParams::tron1(), c);
      InstanceSetup s;
      fill(inst, nmpc, s);
      const NmpcSolution& sol = nmpc.solve(s.x0, s.ref, s.schedule);
      std::printf("%s %s: %s it %d pr %.2e du %.2e obj %.8g t %.2f ms dare it %d res %.2e\n",
                  name(inst), be == ocp::SolverBackend::Ipopt ? "ipopt" : "riccati",
                  toString(sol.status), sol.stats.iterations, sol.stats.primal_residual,
                  sol.stats.dual_residual, sol.stats.objective, 1e3 * sol.stats.solve_time_s,
                  nmpc.terminalWeight().dare.iterations, nmpc.terminalWeight().dare.residual);
    }
  }
}
