#pragma once
// Random QPs of the whole-body controller's size for the dense QP tests and benchmarks.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>

#include "pedi/qp/dense_qp.hpp"

namespace pedi::test {

constexpr int kWbcN = 28;      // qdd (14) + tau (8) + lambda (6)
constexpr int kWbcNeq = 14;    // full-order dynamics
constexpr int kWbcNineq = 30;  // friction pyramids, task-space limits, ...

struct QpGenerator {
  explicit QpGenerator(unsigned seed) : rng(seed) {}
  std::mt19937 rng;
  double gauss() { return std::normal_distribution<double>(0.0, 1.0)(rng); }
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  Eigen::MatrixXd gaussMat(int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = gauss();
    return m;
  }

  /// A feasible problem: z0 satisfies every constraint; a large linear term pushes the optimum
  /// onto the constraints, so that many are active.
  DenseQpData feasible(int n = kWbcN, int neq = kWbcNeq, int nineq = kWbcNineq,
                       double g_scale = 10.0) {
    const double inf = std::numeric_limits<double>::infinity();
    DenseQpData d(n, neq, nineq);
    const Eigen::MatrixXd M = gaussMat(n, n);
    d.H = M.transpose() * M / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
    d.g = g_scale * gaussMat(n, 1);
    d.A_eq = gaussMat(neq, n);
    const Eigen::VectorXd z0 = gaussMat(n, 1);
    d.b_eq = d.A_eq * z0;
    d.C = gaussMat(nineq, n);
    const Eigen::VectorXd c0 = d.C * z0;
    for (int i = 0; i < nineq; ++i) {
      d.l[i] = uni(0, 1) < 0.2 ? -inf : c0[i] - uni(0.1, 1.0);
      d.u[i] = uni(0, 1) < 0.2 ? inf : c0[i] + uni(0.1, 1.0);
    }
    for (int j = 0; j < n; ++j) {
      d.lb[j] = uni(0, 1) < 0.3 ? -inf : z0[j] - uni(0.5, 2.0);
      d.ub[j] = uni(0, 1) < 0.3 ? inf : z0[j] + uni(0.5, 2.0);
    }
    return d;
  }

  /// An infeasible problem, of one of three kinds (kind % 3): two rows whose ranges exclude each
  /// other's sum, an equality the bound box cannot reach, or bounds and rows that contradict.
  DenseQpData infeasible(int kind) {
    DenseQpData d = feasible();
    const int n = kWbcN;
    switch (kind % 3) {
      case 0: {  // row k = row i + row j with l_k above u_i + u_j
        const int i = 0, j = 1, k = 2;
        d.u[i] = std::isfinite(d.u[i]) ? d.u[i] : d.C.row(i).norm();
        d.u[j] = std::isfinite(d.u[j]) ? d.u[j] : d.C.row(j).norm();
        d.C.row(k) = d.C.row(i) + d.C.row(j);
        d.l[k] = d.u[i] + d.u[j] + uni(0.01, 1.0);
        d.u[k] = d.l[k] + 1.0;
        break;
      }
      case 1: {  // an equality outside the range of a_i' z over the (finite) box
        for (int j = 0; j < n; ++j) {
          if (!std::isfinite(d.lb[j])) d.lb[j] = d.ub[j] - 2.0;
          if (!std::isfinite(d.ub[j])) d.ub[j] = d.lb[j] + 2.0;
          if (!std::isfinite(d.lb[j])) d.lb[j] = -1.0;
          if (!std::isfinite(d.ub[j])) d.ub[j] = 1.0;
        }
        const int i = static_cast<int>(uni(0, kWbcNeq - 1e-9));
        double hi = 0.0;
        for (int j = 0; j < n; ++j) hi += std::max(d.A_eq(i, j) * d.lb[j], d.A_eq(i, j) * d.ub[j]);
        d.b_eq[i] = hi + uni(0.01, 1.0);
        break;
      }
      default: {  // z_j <= ub_j while a row says z_j >= ub_j + margin
        const int j = static_cast<int>(uni(0, n - 1e-9));
        if (!std::isfinite(d.ub[j])) d.ub[j] = uni(-1, 1);
        d.C.row(3).setZero();
        d.C(3, j) = 1.0;
        d.l[3] = d.ub[j] + uni(0.01, 1.0);
        d.u[3] = std::numeric_limits<double>::infinity();
        break;
      }
    }
    return d;
  }
};

}  // namespace pedi::test
