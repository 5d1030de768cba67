// Dense QP solver: against Ipopt on random QPs of the WBC's size, KKT conditions, infeasibility,
// warm start, degenerate and ill-conditioned problems, bad input, and no heap in solve().
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <utility>

#include "common/alloc_counter.hpp"
#include "pedi/qp/dense_qp.hpp"
#include "pedi/qp/ipopt_qp.hpp"
#include "qp/qp_test_problems.hpp"

namespace pedi {
namespace {

using test::kWbcN;
using test::kWbcNeq;
using test::kWbcNineq;
using test::QpGenerator;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The KKT conditions of the returned point, checked independently of the solver's own report.
void expectKkt(const DenseQpData& d, const DenseQpResult& r, double tol) {
  const Eigen::VectorXd& z = r.z;
  const Eigen::VectorXd stat =
      d.H * z + d.g + d.A_eq.transpose() * r.y + d.C.transpose() * r.mu + r.nu;
  const double scale = 1.0 + d.g.lpNorm<Eigen::Infinity>();
  EXPECT_LE(stat.lpNorm<Eigen::Infinity>(), tol * scale) << "stationarity";
  EXPECT_LE((d.A_eq * z - d.b_eq).lpNorm<Eigen::Infinity>(), tol) << "equalities";
  const Eigen::VectorXd cz = d.C * z;
  for (int i = 0; i < d.C.rows(); ++i) {
    EXPECT_GE(cz[i], d.l[i] - tol) << "row " << i;
    EXPECT_LE(cz[i], d.u[i] + tol) << "row " << i;
    // Dual feasibility and complementarity: a positive multiplier only on an active upper side.
    if (r.mu[i] > tol) {
      EXPECT_NEAR(cz[i], d.u[i], tol * (1 + std::abs(d.u[i])));
    }
    if (r.mu[i] < -tol) {
      EXPECT_NEAR(cz[i], d.l[i], tol * (1 + std::abs(d.l[i])));
    }
  }
  for (int j = 0; j < z.size(); ++j) {
    EXPECT_GE(z[j], d.lb[j] - tol);
    EXPECT_LE(z[j], d.ub[j] + tol);
    if (r.nu[j] > tol) {
      EXPECT_NEAR(z[j], d.ub[j], tol * (1 + std::abs(d.ub[j])));
    }
    if (r.nu[j] < -tol) {
      EXPECT_NEAR(z[j], d.lb[j], tol * (1 + std::abs(d.lb[j])));
    }
  }
  EXPECT_LE(r.primal_residual, tol);
  EXPECT_LE(r.dual_residual, tol * scale);
  EXPECT_LE(r.complementarity, tol * scale);
}

IpoptQpSettings tightIpopt() {
  IpoptQpSettings s;
  s.tol = 1e-11;
  s.max_iter = 1000;
  return s;
}

TEST(DenseQp, RandomFeasibleMatchesIpopt) {
  QpGenerator gen(20261213);
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  qp.settings().warm_start = false;
  IpoptQpSolver ipopt(kWbcN, kWbcNeq, kWbcNineq, tightIpopt());
  int total_active = 0;
  for (int trial = 0; trial < 120; ++trial) {
    SCOPED_TRACE(trial);
    const DenseQpData d = gen.feasible();
    const DenseQpResult& r = qp.solve(d);
    ASSERT_EQ(r.status, QpStatus::Solved) << toString(r.status);
    expectKkt(d, r, 1e-8);
    total_active += r.active_set_size - kWbcNeq;
    const IpoptQpResult& ref = ipopt.solve(d);
    ASSERT_EQ(ref.status, QpStatus::Solved) << ref.ipopt_message;
    EXPECT_LE((r.z - ref.z).lpNorm<Eigen::Infinity>(), 1e-6);
    EXPECT_NEAR(r.objective, ref.objective, 1e-7 * (1 + std::abs(ref.objective)));
    EXPECT_LE((r.y - ref.y).lpNorm<Eigen::Infinity>(),
              1e-5 * (1 + ref.y.lpNorm<Eigen::Infinity>()));
  }
  // The problems exercise the inequalities: on average several sides are active.
  EXPECT_GT(total_active, 120 * 3);
}

TEST(DenseQp, RandomInfeasibleReported) {
  QpGenerator gen(7);
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  IpoptQpSolver ipopt(kWbcN, kWbcNeq, kWbcNineq, tightIpopt());
  for (int trial = 0; trial < 102; ++trial) {
    SCOPED_TRACE(trial);
    const DenseQpData d = gen.infeasible(trial);
    const DenseQpResult& r = qp.solve(d);
    EXPECT_EQ(r.status, QpStatus::Infeasible) << toString(r.status);
    if (trial % 3 == 0) {  // Ipopt agrees (its restoration phase is slow: a third suffices)
      const IpoptQpResult& ref = ipopt.solve(d);
      EXPECT_NE(ref.status, QpStatus::Solved) << ref.ipopt_message;
    }
  }
  // The solver recovers: a feasible problem after infeasible ones solves (warm start dropped).
  const DenseQpData d = gen.feasible();
  EXPECT_EQ(qp.solve(d).status, QpStatus::Solved);
}

TEST(DenseQp, WarmStartSameAnswerFewerIterations) {
  // A control-loop-like sequence: the data drift slowly between solves.
  QpGenerator gen(99);
  DenseQpData d = gen.feasible();
  DenseQpSolver warm(kWbcN, kWbcNeq, kWbcNineq);
  DenseQpSolver cold(kWbcN, kWbcNeq, kWbcNineq);
  cold.settings().warm_start = false;
  int it_warm = 0, it_cold = 0, n_warm = 0;
  for (int k = 0; k < 100; ++k) {
    SCOPED_TRACE(k);
    d.g += 0.05 * gen.gaussMat(kWbcN, 1);
    d.b_eq += 0.01 * gen.gaussMat(kWbcNeq, 1);
    const DenseQpResult& rc = cold.solve(d);
    const DenseQpResult& rw = warm.solve(d);
    ASSERT_EQ(rc.status, QpStatus::Solved);
    ASSERT_EQ(rw.status, QpStatus::Solved);
    EXPECT_LE((rc.z - rw.z).lpNorm<Eigen::Infinity>(), 1e-9);
    expectKkt(d, rw, 1e-8);
    if (k > 0) {
      EXPECT_TRUE(rw.warm_started);
      it_warm += rw.iterations;
      it_cold += rc.iterations;
      n_warm += rw.warm_started;
    }
  }
  EXPECT_EQ(n_warm, 99);
  EXPECT_LT(it_warm * 2, it_cold) << "warm " << it_warm << " cold " << it_cold;
  // The same problem again: the warm start is exact, no active-set change at all.
  warm.solve(d);
  EXPECT_EQ(warm.solve(d).iterations, 0);
}

TEST(DenseQp, DuplicateAndRedundantConstraints) {
  QpGenerator gen(3);
  IpoptQpSolver ipopt(kWbcN, kWbcNeq, kWbcNineq, tightIpopt());
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    DenseQpData d = gen.feasible();
    // Rows 1..3 copy row 0 (degenerate vertex when row 0 is active); an equality repeats another
    // (consistently); a row is an equality written as l == u; a variable is fixed by lb == ub.
    for (int i = 1; i < 4; ++i) {
      d.C.row(i) = d.C.row(0) * (1.0 + i);
      d.l[i] = d.l[0] * (1.0 + i);
      d.u[i] = d.u[0] * (1.0 + i);
    }
    d.A_eq.row(kWbcNeq - 1) = -2.0 * d.A_eq.row(0);
    d.b_eq[kWbcNeq - 1] = -2.0 * d.b_eq[0];
    const Eigen::VectorXd zf = d.A_eq.fullPivLu().solve(d.b_eq);  // some point on the equalities
    (void)zf;
    d.l[5] = d.u[5] = 0.5 * (std::isfinite(d.l[5]) ? d.l[5] : d.u[5] - 0.5) +
                      0.5 * (std::isfinite(d.u[5]) ? d.u[5] : d.l[5] + 0.5);
    d.lb[6] = d.ub[6] = std::isfinite(d.lb[6]) ? d.lb[6] : (std::isfinite(d.ub[6]) ? d.ub[6] : 0.0);
    DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
    const DenseQpResult& r = qp.solve(d);
    const IpoptQpResult& ref = ipopt.solve(d);
    if (ref.status == QpStatus::Solved) {
      ASSERT_EQ(r.status, QpStatus::Solved) << toString(r.status);
      expectKkt(d, r, 1e-8);
      EXPECT_LE((r.z - ref.z).lpNorm<Eigen::Infinity>(), 1e-6);
    } else {
      EXPECT_NE(r.status, QpStatus::Solved);
    }
  }
}

TEST(DenseQp, InconsistentDuplicateEqualityIsInfeasible) {
  QpGenerator gen(4);
  DenseQpData d = gen.feasible();
  d.A_eq.row(1) = d.A_eq.row(0);
  d.b_eq[1] = d.b_eq[0] + 1.0;
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  EXPECT_EQ(qp.solve(d).status, QpStatus::Infeasible);
  d.l[0] = 1.0;
  d.u[0] = 0.0;
  EXPECT_EQ(qp.solve(d).status, QpStatus::Infeasible);
}

TEST(DenseQp, IllConditionedHessian) {
  // Eigenvalues spread over 8 decades, as when regularisation weights are tiny against task
  // weights in the WBC.
  QpGenerator gen(5);
  IpoptQpSolver ipopt(kWbcN, kWbcNeq, kWbcNineq, tightIpopt());
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    DenseQpData d = gen.feasible();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(gen.gaussMat(kWbcN, kWbcN));
    const Eigen::MatrixXd Q = qr.householderQ();
    Eigen::VectorXd ev(kWbcN);
    for (int i = 0; i < kWbcN; ++i) ev[i] = std::pow(10.0, 4.0 - 8.0 * i / (kWbcN - 1));
    d.H = Q * ev.asDiagonal() * Q.transpose();
    d.H = 0.5 * (d.H + d.H.transpose()).eval();
    DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
    const DenseQpResult& r = qp.solve(d);
    ASSERT_EQ(r.status, QpStatus::Solved) << toString(r.status);
    expectKkt(d, r, 1e-7);
    const IpoptQpResult& ref = ipopt.solve(d);
    ASSERT_EQ(ref.status, QpStatus::Solved) << ref.ipopt_message;
    // Agreement in the objective is what conditioning permits; z differs at most along the
    // flat directions (eigenvalue 1e-4), scaled by the solvers' tolerances.
    EXPECT_NEAR(r.objective, ref.objective, 1e-6 * (1 + std::abs(ref.objective)));
    EXPECT_LE((r.z - ref.z).lpNorm<Eigen::Infinity>(), 1e-4);
  }
}

TEST(DenseQp, NoConstraintsAndBoundsOnly) {
  QpGenerator gen(6);
  DenseQpData d = gen.feasible(10, 0, 0);
  DenseQpSolver qp(10, 0, 0);
  const DenseQpResult& r = qp.solve(d);
  ASSERT_EQ(r.status, QpStatus::Solved);
  expectKkt(d, r, 1e-9);
  // Unconstrained: the Newton point.
  d.lb.setConstant(-kInf);
  d.ub.setConstant(kInf);
  const DenseQpResult& r2 = qp.solve(d);
  ASSERT_EQ(r2.status, QpStatus::Solved);
  EXPECT_LE((r2.z + d.H.llt().solve(d.g)).norm(), 1e-10);
}

TEST(DenseQp, NotPositiveDefiniteIsNumericalFailure) {
  QpGenerator gen(8);
  DenseQpData d = gen.feasible();
  d.H(0, 0) = -1.0;
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  EXPECT_EQ(qp.solve(d).status, QpStatus::NumericalFailure);
}

TEST(DenseQp, BadInputGivesStatus) {
  QpGenerator gen(9);
  const DenseQpData good = gen.feasible();
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  ASSERT_EQ(qp.solve(good).status, QpStatus::Solved);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expectInvalid = [&](DenseQpData d, const char* what) {
    const DenseQpResult& r = qp.solve(d);
    EXPECT_EQ(r.status, QpStatus::InvalidInput) << what;
    EXPECT_TRUE(r.z.allFinite()) << what;
  };
  {
    DenseQpData d = good;
    d.H(3, 2) = nan;
    expectInvalid(d, "NaN in H");
  }
  {
    DenseQpData d = good;
    d.g[0] = kInf;
    expectInvalid(d, "Inf in g");
  }
  {
    DenseQpData d = good;
    d.C(1, 1) = nan;
    expectInvalid(d, "NaN in C");
  }
  {
    DenseQpData d = good;
    d.b_eq[2] = nan;
    expectInvalid(d, "NaN in b_eq");
  }
  {
    DenseQpData d = good;
    d.lb[2] = nan;
    expectInvalid(d, "NaN in lb");
  }
  {
    DenseQpData d = good;
    d.l[0] = kInf;
    expectInvalid(d, "l = +inf");
  }
  {
    DenseQpData d = good;
    d.g.resize(kWbcN - 1);
    d.g.setZero();
    expectInvalid(d, "wrong size g");
  }
  {
    DenseQpData d = good;
    d.C.resize(kWbcNineq + 1, kWbcN);
    d.C.setZero();
    expectInvalid(d, "wrong size C");
  }
  expectInvalid(DenseQpData{}, "empty data");
  // After bad input the solver still solves.
  EXPECT_EQ(qp.solve(good).status, QpStatus::Solved);
  IpoptQpSolver ipopt(kWbcN, kWbcNeq, kWbcNineq);
  DenseQpData d = good;
  d.H(0, 0) = nan;
  EXPECT_EQ(ipopt.solve(d).status, QpStatus::InvalidInput);
}

// Cases that used to report Solved at a point that is not the solution.
TEST(DenseQp, NonSymmetricHessianIsInvalidInput) {
  QpGenerator gen(31);
  DenseQpData d = gen.feasible();
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  ASSERT_EQ(qp.solve(d).status, QpStatus::Solved);
  d.H(0, 5) += 1.0;  // the factorisation reads the lower triangle only
  const DenseQpResult& r = qp.solve(d);
  EXPECT_EQ(r.status, QpStatus::InvalidInput);
  EXPECT_TRUE(r.z.allFinite());
  // Rounding-level asymmetry (as a product A'A leaves it) is accepted.
  d.H(0, 5) = d.H(5, 0) * (1.0 + 1e-14);
  EXPECT_EQ(qp.solve(d).status, QpStatus::Solved);
}

TEST(DenseQp, InvalidSettingsAreInvalidInput) {
  QpGenerator gen(32);
  const DenseQpData d = gen.feasible();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::pair<const char*, void (*)(DenseQpSettings&, double)> cases[] = {
      {"feasibility_tol = NaN", [](DenseQpSettings& s, double v) { s.feasibility_tol = v; }},
      {"dependency_tol = NaN", [](DenseQpSettings& s, double v) { s.dependency_tol = v; }},
      {"optimality_tol = NaN", [](DenseQpSettings& s, double v) { s.optimality_tol = v; }},
  };
  for (const auto& [what, set] : cases) {
    for (const double v : {nan, kInf, 0.0, -1e-9}) {
      DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
      set(qp.settings(), v);
      EXPECT_FALSE(qp.settings().valid()) << what << " " << v;
      EXPECT_EQ(qp.solve(d).status, QpStatus::InvalidInput) << what << " " << v;
    }
  }
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  qp.settings().dependency_tol = 1.0;
  EXPECT_EQ(qp.solve(d).status, QpStatus::InvalidInput);
  qp.settings() = DenseQpSettings{};
  qp.settings().max_iterations = -1;
  EXPECT_EQ(qp.solve(d).status, QpStatus::InvalidInput);
  qp.settings() = DenseQpSettings{};
  EXPECT_EQ(qp.solve(d).status, QpStatus::Solved);
}

// Rows scaled by 1e200 or 1e-200 describe the same feasible set: the same point comes back
// (the row norms of the scaled rows overflowed or underflowed before).
TEST(DenseQp, RowScaleDoesNotChangeTheSolution) {
  QpGenerator gen(33);
  const DenseQpData d = gen.feasible();
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  qp.settings().warm_start = false;
  const DenseQpResult ref = qp.solve(d);
  ASSERT_EQ(ref.status, QpStatus::Solved);
  for (const double scale : {1e200, 1e-200, 1e150}) {
    SCOPED_TRACE(scale);
    DenseQpData s = d;
    s.C *= scale;
    s.l *= scale;
    s.u *= scale;
    s.A_eq *= scale;
    s.b_eq *= scale;
    const DenseQpResult& r = qp.solve(s);
    ASSERT_EQ(r.status, QpStatus::Solved) << toString(r.status);
    EXPECT_LE((r.z - ref.z).lpNorm<Eigen::Infinity>(),
              1e-8 * (1 + ref.z.lpNorm<Eigen::Infinity>()));
    // multipliers of the scaled rows are those of the original ones divided by the scale
    EXPECT_LE((r.mu * scale - ref.mu).lpNorm<Eigen::Infinity>(),
              1e-6 * (1 + ref.mu.lpNorm<Eigen::Infinity>()));
    EXPECT_LE((r.y * scale - ref.y).lpNorm<Eigen::Infinity>(),
              1e-6 * (1 + ref.y.lpNorm<Eigen::Infinity>()));
  }
  // One huge row that is infeasible with the bounds: not Solved.
  DenseQpData bad(2, 0, 1);
  bad.C << 1e200, 1e200;
  bad.l[0] = 3e200;  // z0 + z1 >= 3
  bad.lb.setConstant(-1.0);
  bad.ub.setConstant(1.0);
  DenseQpSolver small(2, 0, 1);
  EXPECT_EQ(small.solve(bad).status, QpStatus::Infeasible);
}

// A Solved result satisfies the final checks that solve() documents, independently recomputed.
TEST(DenseQp, SolvedIsConfirmedByTheResiduals) {
  QpGenerator gen(34);
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    const DenseQpData d = gen.feasible();
    const DenseQpResult& r = qp.solve(d);
    ASSERT_EQ(r.status, QpStatus::Solved);
    const Eigen::VectorXd stat =
        d.H * r.z + d.g + d.A_eq.transpose() * r.y + d.C.transpose() * r.mu + r.nu;
    EXPECT_NEAR(stat.lpNorm<Eigen::Infinity>(), r.dual_residual, 1e-12);
    expectKkt(d, r, 1e-8);
  }
}

TEST(DenseQp, SolveDoesNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  QpGenerator gen(10);
  std::vector<DenseQpData> problems;
  for (int i = 0; i < 5; ++i) problems.push_back(gen.feasible());
  problems.push_back(gen.infeasible(0));
  problems.push_back(gen.infeasible(1));
  DenseQpData bad = problems[0];
  bad.H(0, 0) = std::numeric_limits<double>::quiet_NaN();
  problems.push_back(bad);
  DenseQpSolver qp(kWbcN, kWbcNeq, kWbcNineq);
  qp.solve(problems[0]);
  test::AllocationCounter counter;
  int solved = 0;
  for (int rep = 0; rep < 3; ++rep) {
    for (const auto& p : problems) solved += qp.solve(p).status == QpStatus::Solved;  // warm
    qp.resetWarmStart();
    for (const auto& p : problems) solved += qp.solve(p).status == QpStatus::Solved;  // cold
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(solved, 30);
}

}  // namespace
}  // namespace pedi
