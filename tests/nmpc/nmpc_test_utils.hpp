#pragma once
// Checks on NMPC solutions shared by the NMPC tests.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "pedi/nmpc/nmpc.hpp"
#include "pedi/nmpc/testing/nmpc_access.hpp"

namespace pedi::nmpc_test {

/// Max violation of every constraint of the NMPC's OCP at (x, u): x_0 = x0, dynamics, stage
/// equalities, inequalities (g <= 0) and input bounds.
inline double maxViolation(Nmpc& nmpc, const std::vector<Eigen::VectorXd>& x,
                           const std::vector<Eigen::VectorXd>& u) {
  ocp::OcpProblem& p = NmpcTestAccess::problem(nmpc);
  ocp::StageModel& m = p.model();
  const int N = p.N(), nx = p.nx(), nu = p.nu();
  double v = (x[0] - p.x0).lpNorm<Eigen::Infinity>();
  Eigen::MatrixXd A(nx, nx), B(nx, nu);
  Eigen::VectorXd f(nx), empty(0);
  for (int k = 0; k <= N; ++k) {
    const Eigen::VectorXd& uk = k < N ? u[k] : empty;
    const int nuk = k < N ? nu : 0;
    if (k < N) {
      m.dynamics(k, x[k], uk, f, A, B, false);
      v = std::max(v, (f - x[k + 1]).lpNorm<Eigen::Infinity>());
      v = std::max(v, (p.u_lb[k] - u[k]).maxCoeff());
      v = std::max(v, (u[k] - p.u_ub[k]).maxCoeff());
    }
    const int nc = m.numEqualities(k), ng = m.numInequalities(k);
    Eigen::VectorXd c(nc), g(ng);
    Eigen::MatrixXd Cx(nc, nx), Cu(nc, nuk), Gx(ng, nx), Gu(ng, nuk);
    if (nc) {
      m.equalities(k, x[k], uk, c, Cx, Cu, false);
      v = std::max(v, c.lpNorm<Eigen::Infinity>());
    }
    if (ng) {
      m.inequalities(k, x[k], uk, g, Gx, Gu, false);
      v = std::max(v, g.maxCoeff());
    }
  }
  return v;
}

/// max_k |a_k - b_k|_inf / max(1, max_k |b_k|_inf), states and inputs separately, the larger.
inline double relativeDifference(const std::vector<Eigen::VectorXd>& xa,
                                 const std::vector<Eigen::VectorXd>& ua,
                                 const std::vector<Eigen::VectorXd>& xb,
                                 const std::vector<Eigen::VectorXd>& ub) {
  double dx = 0.0, sx = 1.0, du = 0.0, su = 1.0;
  for (size_t k = 0; k < xa.size(); ++k) {
    dx = std::max(dx, (xa[k] - xb[k]).lpNorm<Eigen::Infinity>());
    sx = std::max(sx, xb[k].lpNorm<Eigen::Infinity>());
  }
  for (size_t k = 0; k < ua.size(); ++k) {
    du = std::max(du, (ua[k] - ub[k]).lpNorm<Eigen::Infinity>());
    su = std::max(su, ub[k].lpNorm<Eigen::Infinity>());
  }
  return std::max(dx / sx, du / su);
}

/// Active inequality rows and input bounds by value (g > -tol), one flag per row, all stages.
inline std::vector<bool> activeByValue(Nmpc& nmpc, const std::vector<Eigen::VectorXd>& x,
                                       const std::vector<Eigen::VectorXd>& u, double tol) {
  ocp::OcpProblem& p = NmpcTestAccess::problem(nmpc);
  ocp::StageModel& m = p.model();
  const int N = p.N(), nx = p.nx(), nu = p.nu();
  std::vector<bool> a;
  Eigen::VectorXd empty(0);
  for (int k = 0; k <= N; ++k) {
    const int ng = m.numInequalities(k), nuk = k < N ? nu : 0;
    Eigen::VectorXd g(ng);
    Eigen::MatrixXd Gx(ng, nx), Gu(ng, nuk);
    if (ng) m.inequalities(k, x[k], k < N ? u[k] : empty, g, Gx, Gu, false);
    for (int i = 0; i < ng; ++i) a.push_back(g[i] > -tol);
    if (k < N)
      for (int i = 0; i < nu; ++i) {
        a.push_back(u[k][i] - p.u_lb[k][i] < tol);
        a.push_back(p.u_ub[k][i] - u[k][i] < tol);
      }
  }
  return a;
}

}  // namespace pedi::nmpc_test
