#pragma once
// Checks of a planner NLP (any CollocationNlp): its sparsity pattern, and its derivatives
// against central differences.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "pedi/planner/collocation_nlp.hpp"

namespace pedi::test {

/// The initial guess with Gaussian noise: `state_sigma` on the states, `input_sigma` on inputs.
inline Eigen::VectorXd perturbedGuess(const CollocationNlp& nlp, unsigned seed, double state_sigma,
                                      double input_sigma) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd z = nlp.initialGuess();
  const int stride = nlp.nx() + nlp.nu();
  for (int i = 0; i < z.size(); ++i)
    z[i] += (i % stride < nlp.nx() ? state_sigma : input_sigma) * n(rng);
  return z;
}

/// Jacobian entries outside the rows / columns plus Hessian entries above the diagonal.
inline int patternErrors(const CollocationNlp& nlp) {
  int bad = 0;
  for (int i = 0; i < nlp.numJacobianNonZeros(); ++i) {
    const int r = nlp.jacobianRows()[i], c = nlp.jacobianCols()[i];
    bad += (r < 0 || r >= nlp.numConstraints() || c < 0 || c >= nlp.numVariables()) ? 1 : 0;
  }
  for (int i = 0; i < nlp.numHessianNonZeros(); ++i)
    bad += nlp.hessianRows()[i] < nlp.hessianCols()[i] ? 1 : 0;
  return bad;
}

/// Largest |analytic - central difference| over the constraint Jacobian's entries.
inline double jacobianError(const CollocationNlp& nlp, const Eigen::VectorXd& z) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> vals(nlp.numJacobianNonZeros());
  nlp.jacobianValues(z.data(), vals.data());
  Eigen::MatrixXd Ja = Eigen::MatrixXd::Zero(m, n);
  for (size_t i = 0; i < vals.size(); ++i)
    Ja(nlp.jacobianRows()[i], nlp.jacobianCols()[i]) += vals[i];
  Eigen::VectorXd gp(m), gm(m);
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    const double eps = 1e-6 * std::max(1.0, std::abs(z[j]));
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += eps;
    zm[j] -= eps;
    nlp.constraints(zp.data(), gp.data());
    nlp.constraints(zm.data(), gm.data());
    const Eigen::VectorXd fd = (gp - gm) / (2.0 * eps);
    worst = std::max(worst, (fd - Ja.col(j)).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

struct GradientHessianError {
  double gradient = 0.0;  ///< relative (to max(1, |grad|)) error of the cost gradient
  double hessian = 0.0;   ///< absolute error of the Lagrangian Hessian
};

/// Cost gradient and Lagrangian Hessian (sigma f + lambda' g, random lambda) against central
/// differences of the cost and of the analytic Lagrangian gradient.
inline GradientHessianError gradientHessianError(const CollocationNlp& nlp,
                                                 const Eigen::VectorXd& z, unsigned seed) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::VectorXd lam(m);
  for (int i = 0; i < m; ++i) lam[i] = nd(rng);
  const double sigma = 0.7;
  auto gradL = [&](const Eigen::VectorXd& zz) {
    Eigen::VectorXd g(n);
    nlp.costGradient(zz.data(), g.data());
    g *= sigma;
    std::vector<double> v(nlp.numJacobianNonZeros());
    nlp.jacobianValues(zz.data(), v.data());
    for (size_t i = 0; i < v.size(); ++i)
      g[nlp.jacobianCols()[i]] += lam[nlp.jacobianRows()[i]] * v[i];
    return g;
  };
  Eigen::VectorXd grad(n);
  nlp.costGradient(z.data(), grad.data());
  std::vector<double> hv(nlp.numHessianNonZeros());
  nlp.hessianValues(z.data(), sigma, lam.data(), hv.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (size_t i = 0; i < hv.size(); ++i) {
    H(nlp.hessianRows()[i], nlp.hessianCols()[i]) += hv[i];
    if (nlp.hessianRows()[i] != nlp.hessianCols()[i])
      H(nlp.hessianCols()[i], nlp.hessianRows()[i]) += hv[i];
  }
  GradientHessianError e;
  for (int j = 0; j < n; ++j) {
    const double eps = 1e-5 * std::max(1.0, std::abs(z[j]));
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += eps;
    zm[j] -= eps;
    const double fd = (nlp.cost(zp.data()) - nlp.cost(zm.data())) / (2.0 * eps);
    e.gradient = std::max(e.gradient, std::abs(fd - grad[j]) / std::max(1.0, std::abs(grad[j])));
    const Eigen::VectorXd col = (gradL(zp) - gradL(zm)) / (2.0 * eps);
    e.hessian = std::max(e.hessian, (col - H.col(j)).lpNorm<Eigen::Infinity>());
  }
  return e;
}

}  // namespace pedi::test
