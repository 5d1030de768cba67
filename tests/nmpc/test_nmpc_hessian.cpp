// The NMPC stage model's Jacobians against central differences of its values, and its exact
// constraint curvature (StageModel::constraintHessian) against a
// central finite difference of the Lagrangian gradient assembled from its own Jacobians, on
// every row kind the reference instances (nmpc_instances.hpp) produce (rolling, swing, touchdown,
// clearance, friction faces, TRBO stick/slip), and its declared sparsity pattern covers every
// non-zero.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "nmpc/nmpc_instances.hpp"
#include "pedi/nmpc/testing/nmpc_access.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {

struct Multipliers {
  Eigen::VectorXd lam, mu, z;
};

// grad_[x;u] (lam' F_k + mu' c_k + z' g_k) from the model's Jacobians.
Eigen::VectorXd lagrangianGradient(ocp::StageModel& m, int k, int N, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& u, const Multipliers& y) {
  const int nx = m.nx(), nu = k < N ? m.nu() : 0;
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nx + nu);
  if (k < N) {
    Eigen::VectorXd f(nx);
    Eigen::MatrixXd A(nx, nx), B(nx, nu);
    m.dynamics(k, x, u, f, A, B, true);
    g.head(nx) += A.transpose() * y.lam;
    g.tail(nu) += B.transpose() * y.lam;
  }
  const int nc = m.numEqualities(k), ng = m.numInequalities(k);
  Eigen::VectorXd c(nc), gi(ng);
  Eigen::MatrixXd Cx(nc, nx), Cu(nc, nu), Gx(ng, nx), Gu(ng, nu);
  if (nc > 0) {
    m.equalities(k, x, u, c, Cx, Cu, true);
    g.head(nx) += Cx.transpose() * y.mu;
    g.tail(nu) += Cu.transpose() * y.mu;
  }
  if (ng > 0) {
    m.inequalities(k, x, u, gi, Gx, Gu, true);
    g.head(nx) += Gx.transpose() * y.z;
    g.tail(nu) += Gu.transpose() * y.z;
  }
  return g;
}

// An NMPC on an instance after one solve, which loads the schedule into its stage model; the
// points checked are its solution, perturbed.
struct SolvedInstance {
  Nmpc nmpc;
  InstanceSetup s;
  std::mt19937 rng;
  std::uniform_real_distribution<double> U{-1.0, 1.0};
  SolvedInstance(Instance inst, unsigned seed)
      : nmpc(TrbParams::tron1(), baseConfig(inst)), rng(seed) {
    fill(inst, nmpc, s);
    nmpc.solve(s.x0, s.ref, s.schedule);
  }
  ocp::StageModel& model() { return NmpcTestAccess::problem(nmpc).model(); }
  // stage k's solution point, x by up to 0.05 and u by up to 5 in each entry
  void perturbedPoint(int k, Eigen::VectorXd& x, Eigen::VectorXd& u) {
    const NmpcSolution& sol = nmpc.solution();
    x = sol.x[k];
    u = k < nmpc.horizon() ? sol.u[k] : Eigen::VectorXd(0);
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += 0.05 * U(rng);
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] += 5.0 * U(rng);
  }
};

// Central differences of f(x, u) (a vector) w.r.t. [x; u], step rel_step * max(1, |entry|).
template <class F>
Eigen::MatrixXd centralDifferences(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                   double rel_step, F f) {
  const Eigen::Index nx = x.size(), nv = nx + u.size();
  Eigen::MatrixXd D;
  for (Eigen::Index j = 0; j < nv; ++j) {
    Eigen::VectorXd xp = x, xm = x, up = u, um = u;
    double& vp = j < nx ? xp[j] : up[j - nx];
    double& vm = j < nx ? xm[j] : um[j - nx];
    const double h = rel_step * std::max(1.0, std::abs(vp));
    vp += h;
    vm -= h;
    const Eigen::VectorXd col = (f(xp, up) - f(xm, um)) / (2.0 * h);
    if (j == 0) D.resize(col.size(), nv);
    D.col(j) = col;
  }
  return D;
}

void checkInstance(Instance inst) {
  SolvedInstance si(inst, 7);
  ocp::StageModel& m = si.model();
  ASSERT_TRUE(m.hasConstraintHessian());
  const int N = si.nmpc.horizon(), nx = m.nx();
  auto& U = si.U;
  auto& rng = si.rng;
  double worst = 0.0;
  int checked = 0;
  for (int k = 0; k <= N; ++k) {
    const int nu = k < N ? m.nu() : 0, nv = nx + nu;
    const int nc = m.numEqualities(k), ng = m.numInequalities(k);
    for (int trial = 0; trial < 4; ++trial) {
      Eigen::VectorXd x, u;
      si.perturbedPoint(k, x, u);
      Multipliers y;
      y.lam = k < N
                  ? Eigen::VectorXd(10.0 * Eigen::VectorXd::NullaryExpr(nx, [&] { return U(rng); }))
                  : Eigen::VectorXd(0);
      y.mu = Eigen::VectorXd::NullaryExpr(nc, [&] { return 3.0 * U(rng); });
      y.z = Eigen::VectorXd::NullaryExpr(ng, [&] { return 1.0 + U(rng); });
      // exact, accumulated onto a non-zero start (the contract is +=)
      Eigen::MatrixXd Hxx = Eigen::MatrixXd::Ones(nx, nx), Hxu = Eigen::MatrixXd::Ones(nx, nu),
                      Huu = Eigen::MatrixXd::Ones(nu, nu);
      ASSERT_TRUE(m.constraintHessian(k, x, u, y.lam, y.mu, y.z, Hxx, Hxu, Huu));
      Eigen::MatrixXd H(nv, nv);
      H.topLeftCorner(nx, nx) = Hxx.array() - 1.0;
      H.topRightCorner(nx, nu) = Hxu.array() - 1.0;
      H.bottomLeftCorner(nu, nx) = (Hxu.array() - 1.0).matrix().transpose();
      H.bottomRightCorner(nu, nu) = Huu.array() - 1.0;
      ASSERT_TRUE(H.allFinite());
      // central differences of the gradient
      const Eigen::MatrixXd Hfd =
          centralDifferences(x, u, 1e-5, [&](const Eigen::VectorXd& xv, const Eigen::VectorXd& uv) {
            return lagrangianGradient(m, k, N, xv, uv, y);
          });
      const double scale = std::max(1.0, Hfd.lpNorm<Eigen::Infinity>());
      const double err = (H - Hfd).lpNorm<Eigen::Infinity>() / scale;
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-6) << name(inst) << " stage " << k;
      EXPECT_LE((Hxx - Hxx.transpose()).lpNorm<Eigen::Infinity>(), 1e-12);
      EXPECT_LE((Huu - Huu.transpose()).lpNorm<Eigen::Infinity>(), 1e-12);
      // declared pattern covers every non-zero
      ocp::BoolMatrix Pxx(nx, nx), Pxu(nx, nu), Puu(nu, nu);
      m.constraintHessianSparsity(k, Pxx, Pxu, Puu);
      for (int j = 0; j < nx; ++j)
        for (int i = 0; i < nx; ++i)
          if (!Pxx(i, j)) {
            EXPECT_EQ(H(i, j), 0.0) << "xx " << i << "," << j << " stage " << k;
          }
      for (int j = 0; j < nu; ++j) {
        for (int i = 0; i < nx; ++i)
          if (!Pxu(i, j)) {
            EXPECT_EQ(H(i, nx + j), 0.0) << "xu " << i << "," << j;
          }
        for (int i = 0; i < nu; ++i)
          if (!Puu(i, j)) {
            EXPECT_EQ(H(nx + i, nx + j), 0.0) << "uu " << i << "," << j;
          }
      }
      ++checked;
    }
  }
  std::printf("%s: %d stage points, worst relative error %.2e\n", name(inst), checked, worst);
}

// The model's Jacobians of the dynamics, equalities and inequalities against central
// differences of its values, written over buffers filled with garbage (the model must write
// every entry), inside its declared constraint sparsity.
void checkJacobians(Instance inst) {
  SolvedInstance si(inst, 11);
  ocp::StageModel& m = si.model();
  const int N = si.nmpc.horizon(), nx = m.nx();
  double worst = 0.0;
  for (int k = 0; k <= N; ++k) {
    const int nu = k < N ? m.nu() : 0, nv = nx + nu;
    const int nc = m.numEqualities(k), ng = m.numInequalities(k), nf = k < N ? nx : 0;
    // rows: [F; c; g] stacked, columns [x; u]
    auto values = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::MatrixXd* J) {
      Eigen::VectorXd out(nf + nc + ng);
      Eigen::MatrixXd A = Eigen::MatrixXd::Constant(nx, nx, 7.0),
                      B = Eigen::MatrixXd::Constant(nx, nu, 7.0);
      Eigen::MatrixXd Cx = Eigen::MatrixXd::Constant(nc, nx, 7.0),
                      Cu = Eigen::MatrixXd::Constant(nc, nu, 7.0);
      Eigen::MatrixXd Gx = Eigen::MatrixXd::Constant(ng, nx, 7.0),
                      Gu = Eigen::MatrixXd::Constant(ng, nu, 7.0);
      Eigen::VectorXd f(nx), cv(nc), gv(ng);
      const bool jac = J != nullptr;
      if (k < N) {
        EXPECT_TRUE(m.dynamics(k, x, u, f, A, B, jac));
      }
      if (nc > 0) {
        EXPECT_TRUE(m.equalities(k, x, u, cv, Cx, Cu, jac));
      }
      if (ng > 0) {
        EXPECT_TRUE(m.inequalities(k, x, u, gv, Gx, Gu, jac));
      }
      out << f.head(nf), cv, gv;
      if (jac) {
        J->resize(nf + nc + ng, nv);
        if (nf > 0)
          *J << A, B, Cx, Cu, Gx, Gu;
        else
          *J << Cx, Cu, Gx, Gu;
      }
      return out;
    };
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x, u;
      si.perturbedPoint(k, x, u);
      Eigen::MatrixXd J;
      values(x, u, &J);
      const Eigen::MatrixXd Jfd =
          centralDifferences(x, u, 1e-6, [&](const Eigen::VectorXd& xv, const Eigen::VectorXd& uv) {
            return values(xv, uv, nullptr);
          });
      const double err =
          (J - Jfd).lpNorm<Eigen::Infinity>() / std::max(1.0, Jfd.lpNorm<Eigen::Infinity>());
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-6) << name(inst) << " stage " << k;
      ocp::BoolMatrix Pcx(nc, nx), Pcu(nc, nu), Pgx(ng, nx), Pgu(ng, nu);
      m.constraintSparsity(k, Pcx, Pcu, Pgx, Pgu);
      for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nc; ++i)
          if (!(j < nx ? Pcx(i, j) : Pcu(i, j - nx))) {
            EXPECT_EQ(J(nf + i, j), 0.0) << "c " << i << "," << j << " stage " << k;
          }
        for (int i = 0; i < ng; ++i)
          if (!(j < nx ? Pgx(i, j) : Pgu(i, j - nx))) {
            EXPECT_EQ(J(nf + nc + i, j), 0.0) << "g " << i << "," << j << " stage " << k;
          }
      }
    }
  }
  std::printf("%s: Jacobians, worst relative error %.2e\n", name(inst), worst);
}

}  // namespace

TEST(NmpcJacobian, StanceForwardMatchesFiniteDifferences) {
  checkJacobians(Instance::StanceForward);
}
TEST(NmpcJacobian, LateralStepMatchesFiniteDifferences) { checkJacobians(Instance::LateralStep); }
TEST(NmpcJacobian, TrboPushMatchesFiniteDifferences) { checkJacobians(Instance::TrboPush); }

TEST(NmpcHessian, StanceForwardMatchesFiniteDifferences) { checkInstance(Instance::StanceForward); }
TEST(NmpcHessian, LateralStepMatchesFiniteDifferences) { checkInstance(Instance::LateralStep); }
TEST(NmpcHessian, TrboPushMatchesFiniteDifferences) { checkInstance(Instance::TrboPush); }
