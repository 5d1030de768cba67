// Riccati IPM: model Jacobians vs finite differences, Newton step vs a dense KKT solve,
// convergence from a cold start.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "ocp/ocp_test_problems.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"
#include "solvers/riccati/testing.hpp"

using namespace pedi::ocp;
using namespace pedi::ocp::testing;

namespace {

template <class Model>
void checkJacobians(Model& model, int N, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  const int nx = model.nx(), nu = model.nu();
  const double h = 1e-6;
  for (int k : {0, N / 3, N / 3 + 1, N - 5, N - 1, N}) {
    const int nuk = k < N ? nu : 0;
    Eigen::VectorXd uk = u.head(nuk);
    auto check = [&](auto fun, int m, const char* what) {
      if (m == 0) return;
      Eigen::VectorXd f(m), fp(m), fm(m);
      Eigen::MatrixXd Jx(m, nx), Ju(m, nuk), dummyx(m, nx), dummyu(m, nuk);
      fun(x, uk, f, Jx, Ju, true);
      for (int j = 0; j < nx + nuk; ++j) {
        Eigen::VectorXd xp = x, xm = x, up = uk, um = uk;
        if (j < nx)
          xp[j] += h, xm[j] -= h;
        else
          up[j - nx] += h, um[j - nx] -= h;
        fun(xp, up, fp, dummyx, dummyu, false);
        fun(xm, um, fm, dummyx, dummyu, false);
        const Eigen::VectorXd fd = (fp - fm) / (2 * h);
        const Eigen::VectorXd an =
            j < nx ? Eigen::VectorXd(Jx.col(j)) : Eigen::VectorXd(Ju.col(j - nx));
        EXPECT_LE((fd - an).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + an.lpNorm<Eigen::Infinity>()))
            << what << " stage " << k << " column " << j;
      }
    };
    if (k < N)
      check([&](auto& a, auto& b, auto& f, auto& A, auto& B,
                bool jac) { return model.dynamics(k, a, b, f, A, B, jac); },
            nx, "dynamics");
    check([&](auto& a, auto& b, auto& f, auto& A, auto& B,
              bool jac) { return model.equalities(k, a, b, f, A, B, jac); },
          model.numEqualities(k), "equalities");
    check([&](auto& a, auto& b, auto& f, auto& A, auto& B,
              bool jac) { return model.inequalities(k, a, b, f, A, B, jac); },
          model.numInequalities(k), "inequalities");
  }
}

// Dense KKT of the Newton QP: min sum 1/2 w'Hw + h'w s.t. dynamics, equalities, dx0.
void denseKkt(const NewtonSystemDump& d, int N, int nx, int nu, std::vector<Eigen::VectorXd>& dx,
              std::vector<Eigen::VectorXd>& du, std::vector<Eigen::VectorXd>& lam,
              std::vector<Eigen::VectorXd>& mu) {
  const int nw = N * (nu + nx) + nx;
  int ncon = nx;  // initial
  for (int k = 0; k < N; ++k) ncon += nx;
  for (int k = 0; k <= N; ++k) ncon += d.c[k].size();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nw + ncon, nw + ncon);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nw + ncon);
  auto off = [&](int k) { return k * (nu + nx); };  // stage k: [u_k; x_k]; x_N at off(N)
  for (int k = 0; k <= N; ++k) {
    const int n = k < N ? nu + nx : nx;
    K.block(off(k), off(k), n, n) = d.H[k];
    rhs.segment(off(k), n) = -d.h[k];
  }
  int r = nw;
  // initial: dx_0 = dx0  -> row: -dx_0 = -dx0  (multiplier lam_0 with L term lam0'(x0 - x_0))
  K.block(r, off(0) + nu, nx, nx) = -Eigen::MatrixXd::Identity(nx, nx);
  rhs.segment(r, nx) = -d.dx0;
  const int r_lam0 = r;
  r += nx;
  std::vector<int> r_lam(N + 1), r_mu(N + 1);
  r_lam[0] = r_lam0;
  for (int k = 0; k < N; ++k) {
    // A dx + B du + b - dx_{k+1} = 0
    K.block(r, off(k), nx, nu) = d.B[k];
    K.block(r, off(k) + nu, nx, nx) = d.A[k];
    const int nn = k + 1 < N ? nu : 0;
    K.block(r, off(k + 1) + nn, nx, nx) = -Eigen::MatrixXd::Identity(nx, nx);
    rhs.segment(r, nx) = -d.b[k];
    r_lam[k + 1] = r;
    r += nx;
  }
  for (int k = 0; k <= N; ++k) {
    const int nc = d.c[k].size();
    const int nuk = k < N ? nu : 0;
    if (nc) {
      K.block(r, off(k), nc, nuk) = d.Cu[k];
      K.block(r, off(k) + nuk, nc, nx) = d.Cx[k];
      rhs.segment(r, nc) = -d.c[k];
    }
    r_mu[k] = r;
    r += nc;
  }
  K.bottomLeftCorner(ncon, nw) = K.block(nw, 0, ncon, nw);
  K.topRightCorner(nw, ncon) = K.block(nw, 0, ncon, nw).transpose();
  K.bottomRightCorner(ncon, ncon).setZero();
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  EXPECT_LE((K * sol - rhs).lpNorm<Eigen::Infinity>(), 1e-8 * (1 + rhs.lpNorm<Eigen::Infinity>()));
  dx.resize(N + 1), du.resize(N), lam.resize(N + 1), mu.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    const int nuk = k < N ? nu : 0;
    if (k < N) du[k] = sol.segment(off(k), nu);
    dx[k] = sol.segment(off(k) + nuk, nx);
    lam[k] = sol.segment(r_lam[k], nx);
    mu[k] = sol.segment(r_mu[k], d.c[k].size());
  }
  // sign: the rows above are written as +constraint, so the Lagrangian multipliers are sol
  // for the dynamics (F - x_{k+1}) and equalities; the initial row -x_0 matches lam0'(x0 - x_0).
}

// A guess near x0 / u_ref, perturbed so that the defects and all residuals are non-trivial.
OcpSolution perturbedGuess(const OcpProblem& p, unsigned seed) {
  OcpSolution guess(p);
  std::srand(seed);
  for (int k = 0; k <= p.N(); ++k) {
    guess.x[k] = p.x0 + 0.01 * Eigen::VectorXd::Random(p.nx());
    if (k < p.N()) guess.u[k] = p.cost[k].u_ref + 0.1 * Eigen::VectorXd::Random(p.nu());
  }
  return guess;
}

template <class Model>
void checkNewtonStep(OcpProblem& p, bool multipliers, bool eliminate_in_condensation) {
  RiccatiIpmSolver solver(p);
  solver.setInitialGuess(perturbedGuess(p, 3));
  NewtonSystemDump d;
  ASSERT_TRUE(RiccatiIpmTesting::newtonStep(solver, 0.1, d, eliminate_in_condensation));
  std::vector<Eigen::VectorXd> dx, du, lam, mu;
  denseKkt(d, p.N(), p.nx(), p.nu(), dx, du, lam, mu);
  double scale = 1.0;
  for (int k = 0; k <= p.N(); ++k) scale = std::max(scale, dx[k].lpNorm<Eigen::Infinity>());
  for (int k = 0; k <= p.N(); ++k) {
    EXPECT_LE((dx[k] - d.dx[k]).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "dx stage " << k;
    if (k < p.N()) {
      EXPECT_LE((du[k] - d.du[k]).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "du stage " << k;
    }
  }
  if (!multipliers) return;
  double lscale = 1.0;
  for (int k = 0; k <= p.N(); ++k) lscale = std::max(lscale, lam[k].lpNorm<Eigen::Infinity>());
  for (int k = 0; k <= p.N(); ++k) {
    EXPECT_LE((lam[k] - d.lam[k]).lpNorm<Eigen::Infinity>(), 1e-9 * lscale) << "lam stage " << k;
    if (mu[k].size()) {
      EXPECT_LE((mu[k] - d.mu[k]).lpNorm<Eigen::Infinity>(), 1e-9 * lscale) << "mu stage " << k;
    }
  }
}

// Both ways of eliminating the constraint rows: in the recursion, and in the condensation (the
// recursion redoing it at the stages before one that propagates state-only rows).
template <class Model>
void checkNewtonStep(OcpProblem& p, bool multipliers) {
  for (bool early : {false, true}) {
    SCOPED_TRACE(early ? "eliminated in the condensation" : "eliminated in the recursion");
    checkNewtonStep<Model>(p, multipliers, early);
  }
}

// The largest entry-wise difference of two step dumps, relative to the step's size (dx, du)
// and the multipliers' (lam, mu).
double stepDifference(const NewtonSystemDump& a, const NewtonSystemDump& b, int N) {
  double sx = 1.0, sl = 1.0, dx = 0.0, dl = 0.0;
  for (int k = 0; k <= N; ++k) {
    sx = std::max({sx, a.dx[k].lpNorm<Eigen::Infinity>(), a.du[k].lpNorm<Eigen::Infinity>()});
    sl = std::max(sl, a.lam[k].lpNorm<Eigen::Infinity>());
    dx = std::max({dx, (a.dx[k] - b.dx[k]).lpNorm<Eigen::Infinity>(),
                   (a.du[k] - b.du[k]).lpNorm<Eigen::Infinity>()});
    dl = std::max(dl, (a.lam[k] - b.lam[k]).lpNorm<Eigen::Infinity>());
    if (a.mu[k].size()) {
      sl = std::max(sl, a.mu[k].lpNorm<Eigen::Infinity>());
      dl = std::max(dl, (a.mu[k] - b.mu[k]).lpNorm<Eigen::Infinity>());
    }
  }
  return std::max(dx / sx, dl / sl);
}

// A chord step (RiccatiIpmOptions::chord_tol_factor) reuses the last factorisation: at the
// factorisation point it must be the Newton step, and at another point it must solve the
// factorisation's KKT system with that point's residuals (checked against a dense solve).
void checkChordStep(OcpProblem& p) {
  RiccatiIpmSolver solver(p);
  OcpSolution guess = perturbedGuess(p, 5);
  solver.setInitialGuess(guess);
  NewtonSystemDump newton, chord;
  ASSERT_TRUE(RiccatiIpmTesting::newtonStep(solver, 0.1, newton));
  ASSERT_TRUE(RiccatiIpmTesting::chordStep(solver, 0.1, chord));
  EXPECT_LE(stepDifference(newton, chord, p.N()), 1e-10) << "chord at the factorisation point";

  // another point (other multipliers too): the factorisation's matrices, the new residuals
  for (int k = 0; k <= p.N(); ++k) {
    guess.x[k] += 0.005 * Eigen::VectorXd::Random(p.nx());
    if (k < p.N()) guess.u[k] += 0.05 * Eigen::VectorXd::Random(p.nu());
    guess.lam[k] = Eigen::VectorXd::Random(p.nx());
  }
  solver.setInitialGuess(guess);
  ASSERT_TRUE(RiccatiIpmTesting::chordStep(solver, 0.1, chord));
  double dh = 0.0;
  for (int k = 0; k <= p.N(); ++k) {
    EXPECT_LE((chord.H[k] - newton.H[k]).lpNorm<Eigen::Infinity>(), 0.0) << "H stage " << k;
    dh = std::max(dh, (chord.h[k] - newton.h[k]).lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(dh, 1e-3) << "the right-hand side did not change";
  NewtonSystemDump dense = chord;
  denseKkt(chord, p.N(), p.nx(), p.nu(), dense.dx, dense.du, dense.lam, dense.mu);
  EXPECT_LE(stepDifference(dense, chord, p.N()), 1e-9) << "chord step vs dense KKT solve";
}

}  // namespace

TEST(OcpModels, WheeledPlanarJacobiansMatchFiniteDifferences) {
  const int N = 30;
  WheeledPlanarModel m(N);
  Eigen::VectorXd x(10), u(5);
  x << 0.1, 0.5, 0.05, 0.02, 0.1, 0.3, -0.1, 0.2, 0.25, 0.05;
  u << 3.0, 90.0, 0.5, 4.0, 100.0;
  checkJacobians(m, N, x, u);
}

TEST(OcpModels, MassChainJacobiansMatchFiniteDifferences) {
  const int N = 25;
  MassChainModel m(N);
  Eigen::VectorXd x = MassChainModel::initialState();
  x += 0.05 * Eigen::VectorXd::Random(28);
  Eigen::VectorXd u = Eigen::VectorXd::Random(14) * 5.0;
  checkJacobians(m, N, x, u);
}

TEST(RiccatiIpm, NewtonStepEqualsDenseKktWheeled) {
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  // the waypoint / terminal state-only equalities make the multipliers unique too
  checkNewtonStep<WheeledPlanarModel>(p, true);
}

TEST(RiccatiIpm, NewtonStepEqualsDenseKktChain) {
  OcpProblem p = MassChainModel::makeProblem(12);
  checkNewtonStep<MassChainModel>(p, true);
}

TEST(RiccatiIpm, ColdStartConvergesWheeled) {
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  RiccatiIpmSolver solver(p);
  const SolverStatus s = solver.solve();
  const auto& st = solver.stats();
  EXPECT_EQ(s, SolverStatus::Solved)
      << toString(s) << " it " << st.iterations << " pr " << st.primal_residual << " du "
      << st.dual_residual << " co " << st.complementarity;
  std::printf("wheeled: %d iterations, obj %.8g, %.3f ms\n", st.iterations, st.objective,
              1e3 * st.solve_time_s);
}

TEST(RiccatiIpm, ColdStartConvergesChain) {
  OcpProblem p = MassChainModel::makeProblem(25);
  RiccatiIpmSolver solver(p);
  const SolverStatus s = solver.solve();
  const auto& st = solver.stats();
  EXPECT_EQ(s, SolverStatus::Solved)
      << toString(s) << " it " << st.iterations << " pr " << st.primal_residual << " du "
      << st.dual_residual << " co " << st.complementarity;
  std::printf("chain: %d iterations, obj %.8g, %.3f ms\n", st.iterations, st.objective,
              1e3 * st.solve_time_s);
}

TEST(RiccatiIpm, AdaptiveBarrierReachesSameOptimum) {
  for (int which = 0; which < 2; ++which) {
    OcpProblem p = which ? MassChainModel::makeProblem(25) : WheeledPlanarModel::makeProblem(30);
    RiccatiIpmSolver mono(p);
    RiccatiIpmSolver::Options o;
    o.barrier = RiccatiIpmOptions::Barrier::Adaptive;
    RiccatiIpmSolver adapt(p, o);
    ASSERT_EQ(mono.solve(), SolverStatus::Solved);
    ASSERT_EQ(adapt.solve(), SolverStatus::Solved);
    std::printf("monotone %d iterations, adaptive %d iterations\n", mono.stats().iterations,
                adapt.stats().iterations);
    double d = 0.0;
    for (int k = 0; k <= p.N(); ++k)
      d = std::max(d, (mono.solution().x[k] - adapt.solution().x[k]).lpNorm<Eigen::Infinity>());
    EXPECT_LE(d, 1e-5);
  }
}

// The structural patterns given to the Ipopt back end cover every nonzero of the Jacobians.
TEST(OcpModels, SparsityPatternsCoverJacobians) {
  const int N = 25;
  MassChainModel chain(N);
  WheeledPlanarModel wheeled(N);
  for (StageModel* m : {static_cast<StageModel*>(&chain), static_cast<StageModel*>(&wheeled)}) {
    const int nx = m->nx(), nu = m->nu();
    for (int trial = 0; trial < 5; ++trial) {
      for (int k : {0, 3, 7, 8, 9, N - 1, N}) {
        chain.phase = trial;
        const int nuk = k < N ? nu : 0;
        Eigen::VectorXd x = Eigen::VectorXd::Random(nx), u = Eigen::VectorXd::Random(nuk);
        if (m == &chain) x += MassChainModel::initialState();
        const int nc = m->numEqualities(k), ng = m->numInequalities(k);
        BoolMatrix pa(nx, nx), pb(nx, nu), cx(nc, nx), cu(nc, nuk), gx(ng, nx), gu(ng, nuk);
        m->dynamicsSparsity(k, pa, pb);
        m->constraintSparsity(k, cx, cu, gx, gu);
        Eigen::MatrixXd A(nx, nx), B(nx, nu), Cx(nc, nx), Cu(nc, nuk), Gx(ng, nx), Gu(ng, nuk);
        Eigen::VectorXd f(nx), c(nc), g(ng);
        auto covered = [](const Eigen::MatrixXd& J, const BoolMatrix& P) {
          for (int j = 0; j < J.cols(); ++j)
            for (int i = 0; i < J.rows(); ++i)
              if (J(i, j) != 0.0 && !P(i, j)) return false;
          return true;
        };
        if (k < N) {
          m->dynamics(k, x, u, f, A, B, true);
          EXPECT_TRUE(covered(A, pa) && covered(B, pb)) << "dynamics stage " << k;
        }
        if (nc) {
          m->equalities(k, x, u, c, Cx, Cu, true);
          EXPECT_TRUE(covered(Cx, cx) && covered(Cu, cu)) << "equalities stage " << k;
        }
        if (ng) {
          m->inequalities(k, x, u, g, Gx, Gu, true);
          EXPECT_TRUE(covered(Gx, gx) && covered(Gu, gu)) << "inequalities stage " << k;
        }
      }
    }
  }
}

// The products with [B A] over StageModel::dynamicsSparsity() give the same Newton step and the
// same solution as the dense products.
TEST(RiccatiIpm, SparseDynamicsProductsEqualDense) {
  for (int which = 0; which < 2; ++which) {
    OcpProblem p = which ? MassChainModel::makeProblem(12) : WheeledPlanarModel::makeProblem(20);
    RiccatiIpmSolver::Options dense_opt, sparse_opt;
    dense_opt.sparse_dynamics_density = 0.0;    // never sparse
    sparse_opt.sparse_dynamics_density = 1.01;  // sparse whenever a pattern is given
    RiccatiIpmSolver dense(p, dense_opt), sparse(p, sparse_opt);
    NewtonSystemDump a, b;
    ASSERT_TRUE(RiccatiIpmTesting::newtonStep(dense, 1e-2, a));
    ASSERT_TRUE(RiccatiIpmTesting::newtonStep(sparse, 1e-2, b));
    double d = 0.0, s = 1.0;
    for (int k = 0; k <= p.N(); ++k) {
      d = std::max({d, (a.dx[k] - b.dx[k]).lpNorm<Eigen::Infinity>(),
                    (a.du[k] - b.du[k]).lpNorm<Eigen::Infinity>(),
                    (a.lam[k] - b.lam[k]).lpNorm<Eigen::Infinity>()});
      s = std::max({s, a.dx[k].lpNorm<Eigen::Infinity>(), a.lam[k].lpNorm<Eigen::Infinity>()});
    }
    EXPECT_LE(d / s, 1e-10) << (which ? "chain" : "wheeled");
    dense.reset();
    sparse.reset();
    ASSERT_EQ(dense.solve(), SolverStatus::Solved);
    ASSERT_EQ(sparse.solve(), SolverStatus::Solved);
    // (rounding differs, so the line searches may take different paths to the same optimum)
    double dx = 0.0;
    for (int k = 0; k <= p.N(); ++k)
      dx = std::max(dx, (dense.solution().x[k] - sparse.solution().x[k]).lpNorm<Eigen::Infinity>());
    EXPECT_LE(dx, 1e-6);
  }
}

TEST(RiccatiIpm, ChordStepReusesTheFactorisationWheeled) {
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  checkChordStep(p);
}

TEST(RiccatiIpm, ChordStepReusesTheFactorisationChain) {
  OcpProblem p = MassChainModel::makeProblem(12);
  checkChordStep(p);
}
