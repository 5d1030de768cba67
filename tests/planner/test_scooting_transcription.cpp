// The scooting NLP's derivatives against central finite differences.
#include <gtest/gtest.h>

#include <random>

#include "pedi/planner/scooting_transcription.hpp"

namespace {

using pedi::ScootingProblem;
using pedi::ScootingTranscription;

Eigen::VectorXd randomPoint(const ScootingTranscription& tr, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd z = tr.initialGuess();
  for (int i = 0; i < z.size(); ++i) z[i] += (i % 20 < 14 ? 0.05 : 20.0) * n(rng);
  return z;
}

TEST(ScootingTranscription, SizesAndPattern) {
  const ScootingProblem pr = ScootingProblem::scootingCycle(0.2, 0.1, 0.2, 0.02);
  const ScootingTranscription tr(pr);
  EXPECT_EQ(tr.N(), 25);
  EXPECT_EQ(tr.numVariables(), 20 * 25 + 14);
  for (int i = 0; i < tr.numJacobianNonZeros(); ++i) {
    EXPECT_GE(tr.jacobianRows()[i], 0);
    EXPECT_LT(tr.jacobianRows()[i], tr.numConstraints());
    EXPECT_LT(tr.jacobianCols()[i], tr.numVariables());
  }
  for (int i = 0; i < tr.numHessianNonZeros(); ++i)
    EXPECT_GE(tr.hessianRows()[i], tr.hessianCols()[i]);
}

TEST(ScootingTranscription, ConstraintJacobianMatchesCentralDifferences) {
  const ScootingProblem pr = ScootingProblem::scootingCycle(0.2, 0.1, 0.2, 0.02);
  const ScootingTranscription tr(pr);
  const int n = tr.numVariables(), m = tr.numConstraints();
  const Eigen::VectorXd z = randomPoint(tr, 1);
  std::vector<double> vals(tr.numJacobianNonZeros());
  tr.jacobianValues(z.data(), vals.data());
  Eigen::MatrixXd Ja = Eigen::MatrixXd::Zero(m, n);
  for (size_t i = 0; i < vals.size(); ++i)
    Ja(tr.jacobianRows()[i], tr.jacobianCols()[i]) += vals[i];
  Eigen::VectorXd gp(m), gm(m);
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    const double eps = 1e-6 * std::max(1.0, std::abs(z[j]));
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += eps;
    zm[j] -= eps;
    tr.constraints(zp.data(), gp.data());
    tr.constraints(zm.data(), gm.data());
    const Eigen::VectorXd fd = (gp - gm) / (2.0 * eps);
    worst = std::max(worst, (fd - Ja.col(j)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(ScootingTranscription, CostGradientAndLagrangianHessianMatchFiniteDifferences) {
  const ScootingProblem pr = ScootingProblem::scootingCycle(0.1, 0.06, 0.1, 0.02);
  const ScootingTranscription tr(pr);
  const int n = tr.numVariables(), m = tr.numConstraints();
  const Eigen::VectorXd z = randomPoint(tr, 2);
  std::mt19937 rng(3);
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::VectorXd lam(m);
  for (int i = 0; i < m; ++i) lam[i] = nd(rng);
  const double sigma = 0.7;
  // gradient of the Lagrangian sigma f + lam' g, analytic
  auto gradL = [&](const Eigen::VectorXd& zz) {
    Eigen::VectorXd g(n);
    tr.costGradient(zz.data(), g.data());
    g *= sigma;
    std::vector<double> v(tr.numJacobianNonZeros());
    tr.jacobianValues(zz.data(), v.data());
    for (size_t i = 0; i < v.size(); ++i)
      g[tr.jacobianCols()[i]] += lam[tr.jacobianRows()[i]] * v[i];
    return g;
  };
  Eigen::VectorXd grad(n);
  tr.costGradient(z.data(), grad.data());
  std::vector<double> hv(tr.numHessianNonZeros());
  tr.hessianValues(z.data(), sigma, lam.data(), hv.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (size_t i = 0; i < hv.size(); ++i) {
    H(tr.hessianRows()[i], tr.hessianCols()[i]) += hv[i];
    if (tr.hessianRows()[i] != tr.hessianCols()[i])
      H(tr.hessianCols()[i], tr.hessianRows()[i]) += hv[i];
  }
  double worst_g = 0.0, worst_h = 0.0;
  for (int j = 0; j < n; ++j) {
    const double eps = 1e-5 * std::max(1.0, std::abs(z[j]));
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += eps;
    zm[j] -= eps;
    const double fd = (tr.cost(zp.data()) - tr.cost(zm.data())) / (2.0 * eps);
    worst_g = std::max(worst_g, std::abs(fd - grad[j]) / std::max(1.0, std::abs(grad[j])));
    const Eigen::VectorXd col = (gradL(zp) - gradL(zm)) / (2.0 * eps);
    worst_h = std::max(worst_h, (col - H.col(j)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst_g, 1e-6);
  EXPECT_LT(worst_h, 1e-5);
}

}  // namespace
