// The Riccati IPM and Ipopt reach the same optimum on the same OcpProblem.
#include <gtest/gtest.h>

#include "ocp/ocp_test_problems.hpp"
#include "ocp/ocp_test_utils.hpp"
#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

using namespace pedi::ocp;
using namespace pedi::ocp::testing;

namespace {

void compareSolvers(OcpProblem& p, const char* name) {
  RiccatiIpmSolver::Options fo;
  fo.tol = 1e-10;
  RiccatiIpmSolver fast(p, fo);
  IpoptOcpSolver::Options io;
  io.tol = 1e-10;
  IpoptOcpSolver ipopt(p, io);
  ASSERT_EQ(fast.solve(), SolverStatus::Solved) << name;
  ASSERT_EQ(ipopt.solve(), SolverStatus::Solved) << name;
  const double diff = relativeDifference(fast.solution(), ipopt.solution());
  std::printf(
      "%s: riccati %d it (%.2f ms), ipopt %d it (%.2f ms), rel diff %.2e, obj %.10g vs %.10g\n",
      name, fast.stats().iterations, 1e3 * fast.stats().solve_time_s, ipopt.stats().iterations,
      1e3 * ipopt.stats().solve_time_s, diff, fast.stats().objective, ipopt.stats().objective);
  EXPECT_LE(diff, 1e-5) << name;
  EXPECT_LE(maxViolation(p, fast.solution()), 1e-6) << name;
  EXPECT_LE(maxViolation(p, ipopt.solution()), 1e-6) << name;
  const auto a_fast = activeSet(p, fast.solution(), 1e-4);
  const auto a_ipopt = activeSet(p, ipopt.solution(), 1e-4);
  ASSERT_EQ(a_fast.size(), a_ipopt.size());
  int n_active = 0, n_diff = 0;
  for (size_t i = 0; i < a_fast.size(); ++i) {
    n_active += a_fast[i];
    n_diff += a_fast[i] != a_ipopt[i];
  }
  std::printf("%s: %d active inequalities/bounds, %d differ\n", name, n_active, n_diff);
  EXPECT_GT(n_active, 0) << name << ": the test problem should have active constraints";
  EXPECT_EQ(n_diff, 0) << name;
  // multipliers agree too (they are unique here)
  double dl = 0.0, ls = 1.0;
  for (int k = 1; k <= p.N(); ++k) {
    dl = std::max(dl, (fast.solution().lam[k] - ipopt.solution().lam[k]).lpNorm<Eigen::Infinity>());
    ls = std::max(ls, ipopt.solution().lam[k].lpNorm<Eigen::Infinity>());
  }
  EXPECT_LE(dl / ls, 1e-4) << name << " dynamics multipliers";
}

}  // namespace

TEST(OcpVsIpopt, WheeledPlanarSameOptimum) {
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  compareSolvers(p, "wheeled N=30");
}

TEST(OcpVsIpopt, MassChainTrbSizeSameOptimum) {
  OcpProblem p = MassChainModel::makeProblem(25);
  compareSolvers(p, "chain N=25");
}

TEST(OcpVsIpopt, CrossWeightsAndDenseStateWeightSameOptimum) {
  // non-diagonal Q and a state-input weight M (the Riccati IPM's non-diagonal cost path; Ipopt
  // builds its Hessian from the same OcpProblem independently)
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  std::srand(7);
  for (int k = 0; k <= p.N(); ++k) {
    StageCost& c = p.cost[k];
    const Eigen::MatrixXd E = 0.05 * Eigen::MatrixXd::Random(p.nx(), p.nx());
    c.Q += E * E.transpose();  // stays positive definite
    if (k < p.N()) {
      // |M| small against sqrt(Q R) so that [Q M; M' R] stays positive definite
      const double s = 0.1 * std::sqrt(c.Q.diagonal().minCoeff() * c.R.diagonal().minCoeff());
      c.M = s * Eigen::MatrixXd::Random(p.nx(), p.nu()) / std::max(p.nx(), p.nu());
    }
  }
  compareSolvers(p, "wheeled N=30, dense Q and M");
}

TEST(OcpVsIpopt, FactorySelectsBackend) {
  OcpProblem p = WheeledPlanarModel::makeProblem(20);
  auto a = makeOcpSolver(SolverBackend::RiccatiIpm, p);
  auto b = makeOcpSolver(SolverBackend::Ipopt, p);
  EXPECT_STREQ(a->name(), "riccati_ipm");
  EXPECT_STREQ(b->name(), "ipopt");
  EXPECT_EQ(a->solve(), SolverStatus::Solved);
  EXPECT_EQ(b->solve(), SolverStatus::Solved);
  EXPECT_LE(relativeDifference(a->solution(), b->solution()), 1e-5);
}

TEST(OcpVsIpopt, IpoptWarmStartFewerIterations) {
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  IpoptOcpSolver s(p);
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  const int cold = s.stats().iterations;
  p.x0 = s.solution().x[1];
  s.shift();
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  EXPECT_LT(s.stats().iterations, cold);
}
