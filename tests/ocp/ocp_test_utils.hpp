#pragma once
// Helpers shared by the OCP tests: constraint checks and active sets of a solution.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pedi/ocp/ocp_problem.hpp"

namespace pedi::ocp::testing {

/// Max violation of all constraints at a primal trajectory (dynamics, x0, c = 0, g <= 0, bounds).
inline double maxViolation(OcpProblem& p, const OcpSolution& s) {
  StageModel& m = p.model();
  const int N = p.N(), nx = p.nx(), nu = p.nu();
  double v = (s.x[0] - p.x0).lpNorm<Eigen::Infinity>();
  Eigen::MatrixXd A(nx, nx), B(nx, nu);
  Eigen::VectorXd f(nx), empty(0);
  for (int k = 0; k <= N; ++k) {
    const Eigen::VectorXd& u = k < N ? s.u[k] : empty;
    const int nuk = k < N ? nu : 0;
    if (k < N) {
      m.dynamics(k, s.x[k], u, f, A, B, false);
      v = std::max(v, (f - s.x[k + 1]).lpNorm<Eigen::Infinity>());
      v = std::max(v, (p.u_lb[k] - s.u[k]).maxCoeff());
      v = std::max(v, (s.u[k] - p.u_ub[k]).maxCoeff());
    }
    if (k > 0) {
      v = std::max(v, (p.x_lb[k] - s.x[k]).maxCoeff());
      v = std::max(v, (s.x[k] - p.x_ub[k]).maxCoeff());
    }
    const int nc = m.numEqualities(k), ng = m.numInequalities(k);
    Eigen::VectorXd c(nc), g(ng);
    Eigen::MatrixXd Cx(nc, nx), Cu(nc, nuk), Gx(ng, nx), Gu(ng, nuk);
    if (nc) {
      m.equalities(k, s.x[k], u, c, Cx, Cu, false);
      v = std::max(v, c.lpNorm<Eigen::Infinity>());
    }
    if (ng) {
      m.inequalities(k, s.x[k], u, g, Gx, Gu, false);
      v = std::max(v, g.maxCoeff());
    }
  }
  return v;
}

/// Active set by multipliers (> thr): one flag per inequality row and bound, stage by stage.
inline std::vector<bool> activeSet(const OcpProblem& p, const OcpSolution& s, double thr) {
  std::vector<bool> a;
  for (int k = 0; k <= p.N(); ++k) {
    const int ng = p.model().numInequalities(k);
    for (int i = 0; i < ng; ++i) a.push_back(s.z[k][i] > thr);
    if (k < p.N())
      for (int i = 0; i < p.nu(); ++i) {
        a.push_back(s.z_u_lb[k][i] > thr);
        a.push_back(s.z_u_ub[k][i] > thr);
      }
    if (k > 0)
      for (int i = 0; i < p.nx(); ++i) {
        a.push_back(s.z_x_lb[k][i] > thr);
        a.push_back(s.z_x_ub[k][i] > thr);
      }
  }
  return a;
}

/// max_k |a_k - b_k|_inf / max(1, max_k |b_k|_inf) over states and inputs.
inline double relativeDifference(const OcpSolution& a, const OcpSolution& b) {
  double d = 0.0, scale = 1.0;
  for (size_t k = 0; k < a.x.size(); ++k) {
    d = std::max(d, (a.x[k] - b.x[k]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, b.x[k].lpNorm<Eigen::Infinity>());
  }
  double du = 0.0, uscale = 1.0;
  for (size_t k = 0; k < a.u.size(); ++k) {
    du = std::max(du, (a.u[k] - b.u[k]).lpNorm<Eigen::Infinity>());
    uscale = std::max(uscale, b.u[k].lpNorm<Eigen::Infinity>());
  }
  return std::max(d / scale, du / uscale);
}

}  // namespace pedi::ocp::testing
