// The real-time iteration through the OcpSolver interface: the Riccati IPM's prepare() /
// feedback() behind a base reference are its own, and Ipopt answers NotSupported without
// changing its solution.
#include <gtest/gtest.h>

#include <memory>

#include "ocp/ocp_test_problems.hpp"
#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

using namespace pedi::ocp;
using namespace pedi::ocp::testing;

TEST(OcpSolverInterface, RealTimeIterationThroughTheBaseClass) {
  OcpProblem p = MassChainModel::makeProblem(20);
  RiccatiIpmSolver direct(p);
  std::unique_ptr<OcpSolver> base = makeOcpSolver(SolverBackend::RiccatiIpm, p);
  ASSERT_TRUE(base->supportsRealTimeIteration());
  ASSERT_EQ(direct.solve(), SolverStatus::Solved);
  ASSERT_EQ(base->solve(), SolverStatus::Solved);
  Eigen::VectorXd x1 = direct.solution().x[1];
  x1.segment(14, 14).array() += 0.01;
  direct.shift();
  base->shift();
  ASSERT_EQ(direct.prepare(), SolverStatus::Solved);
  ASSERT_EQ(base->prepare(), SolverStatus::Solved);
  ASSERT_EQ(direct.feedback(x1), SolverStatus::Solved);
  ASSERT_EQ(base->feedback(x1), SolverStatus::Solved);
  for (int k = 0; k < p.N(); ++k) EXPECT_EQ(base->solution().u[k], direct.solution().u[k]);
  // feedback() needs a prepare() of its own
  EXPECT_EQ(base->feedback(x1), SolverStatus::NumericalFailure);
}

TEST(OcpSolverInterface, IpoptHasNoRealTimeIteration) {
  OcpProblem p = MassChainModel::makeProblem(10);
  IpoptOcpSolver ipopt(p);
  OcpSolver& s = ipopt;
  EXPECT_FALSE(s.supportsRealTimeIteration());
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  const OcpSolution before = s.solution();
  EXPECT_EQ(s.prepare(), SolverStatus::NotSupported);
  EXPECT_EQ(s.feedback(p.x0), SolverStatus::NotSupported);
  EXPECT_EQ(s.status(), SolverStatus::Solved);
  for (int k = 0; k < p.N(); ++k) EXPECT_EQ(s.solution().u[k], before.u[k]);
  EXPECT_STREQ(toString(SolverStatus::NotSupported), "not supported by this back end");
}
