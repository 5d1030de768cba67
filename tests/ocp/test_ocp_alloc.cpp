// No heap allocation inside solve(), prepare(), feedback() and shift() after construction.
#include <gtest/gtest.h>

#include "common/alloc_counter.hpp"
#include "ocp/ocp_test_problems.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

using namespace pedi::ocp;
using namespace pedi::ocp::testing;

TEST(OcpNoAlloc, SolvePrepareFeedbackShift) {
  if (!pedi::test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  OcpProblem p = MassChainModel::makeProblem(25);
  RiccatiIpmSolver s(p);
  OcpSolution guess(p);
  Eigen::VectorXd x1(p.nx());
  {
    pedi::test::AllocationCounter c;
    EXPECT_EQ(s.solve(), SolverStatus::Solved);  // cold
    EXPECT_EQ(c.count(), 0u) << "cold solve";
    c.reset();
    x1 = s.solution().x[1];
    x1.segment(14, 14).array() += 0.02;
    p.x0 = x1;
    static_cast<MassChainModel&>(p.model()).phase = 1;  // active equality counts change
    s.shift();
    EXPECT_EQ(s.solve(), SolverStatus::Solved);  // warm
    EXPECT_EQ(c.count(), 0u) << "shift + warm solve";
    c.reset();
    s.shift();
    EXPECT_EQ(s.prepare(), SolverStatus::Solved);
    EXPECT_EQ(c.count(), 0u) << "prepare";
    c.reset();
    EXPECT_EQ(s.feedback(x1), SolverStatus::Solved);
    EXPECT_EQ(c.count(), 0u) << "feedback";
    c.reset();
    s.options().max_iterations = 2;
    EXPECT_EQ(s.solve(), SolverStatus::MaxIterations);
    EXPECT_EQ(c.count(), 0u) << "max iterations";
    c.reset();
    p.x0[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(s.solve(), SolverStatus::InvalidInput);
    EXPECT_EQ(c.count(), 0u) << "limits / invalid input";
    c.reset();
    guess = s.solution();  // copy outside: allocation expected here, not counted below
  }
  pedi::test::AllocationCounter c;
  s.setInitialGuess(guess);
  EXPECT_EQ(c.count(), 0u) << "setInitialGuess";
}

// A cold start of the wheeled problem backtracks in the line search and needs inertia-free
// steps with changing filters: still no allocation.
TEST(OcpNoAlloc, BacktrackingLineSearch) {
  if (!pedi::test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  RiccatiIpmSolver::Options o;
  RiccatiIpmSolver s(p, o);
  RiccatiIpmSolver::Options oa;
  oa.barrier = RiccatiIpmOptions::Barrier::Adaptive;
  RiccatiIpmSolver sa(p, oa);
  pedi::test::AllocationCounter c;
  EXPECT_EQ(s.solve(), SolverStatus::Solved);
  EXPECT_EQ(sa.solve(), SolverStatus::Solved);
  EXPECT_EQ(c.count(), 0u);
}
