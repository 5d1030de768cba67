// Chord (simplified Newton) steps on the last factorisation, and the real-time iteration
// (prepare / feedback).
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <cmath>

namespace pedi::ocp {

using Eigen::VectorXd;
using riccati::addBAtransposeTimes;
using riccati::seconds;

// Stage k's right-hand side for a chord step at the current iterate: J_f d = -F with J_f the
// KKT matrix of the factorisation point (its Jacobians are in `evf`, its Hessian and Sigma in
// wk) and F the KKT residuals here (the dual residual lagr_grad from residuals(), the defects, the
// inequality values). In the recursion's new-multiplier form the condensed gradient is
//   h = grad L + [0; lam_k] - BA_f' lam_{k+1} - C_f' mu + G_f' zc,  zc = z_new - z - sigma_f G_f dw
//     = (mu - s z)/s_f + sigma_f (g + s)
// (bounds alike), from z_f ds + s_f dz = mu - s z and ds = -(g + s) - G_f dw. At the
// factorisation point this is condenseStage()'s h.
void RiccatiIpmSolver::Impl::condenseRhs(int k, double mu_, const std::vector<StageEval>& evf) {
  StageWork& w = wk[k];
  const StageEval& e = ev[k];
  const StageEval& ef = evf[k];
  const StageVars& v = cur[k];
  w.grad = w.lagr_grad;
  w.grad.tail(nx) += v.lam;
  if (k < N) {
    w.tmp_x = -cur[k + 1].lam;
    addBAtransposeTimes(w, ef, w.tmp_x, w.grad, w.ba_values.data());
  }
  if (w.nc > 0) w.grad.noalias() -= ef.eq_jac.topRows(w.nc).transpose() * v.mu.head(w.nc);
  const int n = ni(k);
  for (int i = 0; i < n; ++i) {
    w.ineq_res[i] = ineqValue(v, e, k, i) + v.s[i];
    w.grad_coef[i] = (mu_ - v.s[i] * v.z[i]) / w.slack_fact[i] + w.sigma[i] * w.ineq_res[i];
  }
  for (int i = 0; i < w.ng; ++i)
    for (int t = w.g_rowptr[i]; t < w.g_rowptr[i + 1]; ++t)
      w.grad[w.g_col[t]] += w.g_val[t] * w.grad_coef[i];
  for (int j = 0; j < w.nb; ++j)
    w.grad[w.bound_index[j]] += w.bound_sign[j] * w.grad_coef[w.ng + j];
  if (k < N) w.defect = e.dyn - cur[k + 1].x;
}

// The elimination's row operations L applied to stage k's new constraint residuals
// [c; Gp_{k+1}' b + gp_{k+1}] (E's last column): the pivot rows' residuals, the propagated
// state-only rows' gp and the inconsistency of the rows that vanished.
void RiccatiIpmSolver::Impl::chordElimination(int k) {
  StageWork& w = wk[k];
  const int m = w.nrows;
  const int nv = w.nv;  // E's affine column (nx at k = N)
  if (m == 0) {
    w.inconsistency = 0.0;
    return;
  }
  auto e0 = w.row_mult_ech.head(m);
  e0.head(w.nc) = ev[k].eq.head(w.nc);
  if (k < N && w.nrows_next > 0) {
    const StageWork& wn = wk[k + 1];
    e0.segment(w.nc, w.nrows_next) = wn.x_rows_rhs.head(w.nrows_next);
    e0.segment(w.nc, w.nrows_next).noalias() += wn.x_rows.topRows(w.nrows_next) * w.defect;
  }
  w.row_mult.head(m).noalias() = w.row_ops.topLeftCorner(m, m) * e0;
  for (int i = 0; i < m; ++i) w.rows(i, nv) = w.row_mult[i];
  w.x_rows_rhs.head(w.nrows_x) = w.row_mult.segment(w.rank_u, w.nrows_x);
  w.inconsistency = 0.0;
  for (int i = w.rank_u + w.nrows_x; i < m; ++i)
    w.inconsistency = std::max(w.inconsistency, std::abs(w.row_mult[i]));
}

// The backward recursion's affine parts for the current right-hand sides (condenseRhs):
// aug_grad, E's residual column, the affine rows of W', Hp1', Z' and Hr, then k and p. The same
// formulas as backward() restricted to the last row / column of the augmented matrices.
void RiccatiIpmSolver::Impl::chordBackward(const std::vector<StageEval>& evf) {
  {
    StageWork& w = wk[N];
    w.ctg_grad = w.grad;
    chordElimination(N);
  }
  for (int k = N - 1; k >= 0; --k) {
    StageWork& w = wk[k];
    const int nv = w.nv, na = nv + 1, rho = w.rank_u, n2 = na - rho, nz = nu - rho, a = n2 - 1;
    w.aug_grad = w.grad;
    costToGoGradient(k, w.defect, w.tmp_x);
    addBAtransposeTimes(w, evf[k], w.tmp_x, w.aug_grad, w.ba_values.data());
    chordElimination(k);
    const int* pidx = w.perm_idx.data();
    for (int t = rho - 1; t >= 0; --t) {
      double acc = -w.rows(t, nv);
      for (int r = t + 1; r < rho; ++r) acc -= w.rows(t, r) * w.w_map_t(a, r);
      w.w_map_t(a, t) = acc / w.rows(t, t);
    }
    for (int t = 0; t < rho; ++t) w.hp1_t(nv, t) = w.aug_grad[pidx[t]];
    for (int t = 0; t < rho; ++t) {
      double acc = w.hp1_t(nv, t);
      for (int r = 0; r < rho; ++r) acc += 0.5 * w.hp1_t(r, t) * w.w_map_t(a, r);
      w.z_t(a, t) = acc;
    }
    double* hr = rs.red_aff.data();
    for (int j = 0; j < a; ++j) {
      double acc = w.aug_grad[pidx[rho + j]];
      for (int t = 0; t < rho; ++t)
        acc += w.z_t(a, t) * w.w_map_t(j, t) + w.w_map_t(a, t) * w.z_t(j, t);
      hr[j] = acc;
    }
    // k = -Ruu^-1 r_u (K''s affine row), p = q + K' r_u
    double* v1 = rs.chord_v.data();
    for (int t = 0; t < nz; ++t) {
      double acc = hr[t];
      for (int r = 0; r < t; ++r) acc -= w.ruu_chol(t, r) * v1[r];
      v1[t] = acc / w.ruu_chol(t, t);
    }
    for (int t = nz - 1; t >= 0; --t) {
      double acc = -v1[t];
      for (int r = t + 1; r < nz; ++r) acc -= w.ruu_chol(r, t) * w.gain_t(nx, r);
      w.gain_t(nx, t) = acc / w.ruu_chol(t, t);
    }
    w.ctg_grad = Eigen::Map<const VectorXd>(hr + nz, nx);
    if (nz > 0) w.ctg_grad.noalias() += w.gain_t.topLeftCorner(nx, nz) * rs.red_aff.head(nz);
  }
}

// Right-hand sides and affine recursion of a chord step at the current iterate; the last
// factorisation's evaluation is in evt (solve() swaps ev and evt when it accepts a step).
void RiccatiIpmSolver::Impl::chordSystem(double mu_) {
  const auto t0 = Clock::now();
  for (int k = 0; k <= N; ++k) condenseRhs(k, mu_, evt);
  chordBackward(evt);
  st.newton_time_s += seconds(t0, Clock::now());
}

SolverStatus RiccatiIpmSolver::Impl::prepare() {
  const auto t0 = Clock::now();
  chord_step = false;
  const riccati::BusyPhase busy(helper.get());
  prepared = false;
  st = SolverStats{};
  curv_shifted = false;  // the real-time iteration evaluates its own curvature (if any)
  curvature_evaluations.store(0, std::memory_order_relaxed);
  if (!checkAndSetup()) return invalid();
  if (!have_guess) {
    coldStart();
  }
  mu = opt.mu_rti;
  rti_cold = !have_guess;
  have_guess = true;
  bool ok;
  if (helper) {
    // the helper evaluates and condenses stages N, N-1, ... right ahead of the recursion
    ok = newtonSystem(mu, opt.rti_exact_hessian, true);
  } else {
    const auto tm = Clock::now();
    ok = true;
    for (int k = 0; k <= N && ok; ++k) ok = prepareStage(k);
    st.model_time_s += seconds(tm, Clock::now());
    ok = ok && newtonSystem(mu, opt.rti_exact_hessian);
  }
  if (!ok) {
    if (rti_cold) have_guess = false;
    status = SolverStatus::NumericalFailure;
    return status;
  }
  prepared = true;
  status = SolverStatus::Solved;
  st.curvature_evaluations = curvature_evaluations.load(std::memory_order_relaxed);
  st.solve_time_s = seconds(t0, Clock::now());
  return status;
}

// RTI, stage k of prepare(): evaluation with Jacobians at the guess and slacks made valid
// (initialised from the constraint values after a cold start or for new rows, kept positive
// otherwise). Stage-local, so it can run on the helper.
bool RiccatiIpmSolver::Impl::prepareStage(int k) {
  if (!evaluateStage(cur, ev, true, k)) return false;
  StageVars& v = cur[k];
  for (int i = 0; i < ni(k); ++i) {
    if (rti_cold || wk[k].cold_row[i]) {
      initSlack(k, i, false, mu);
      continue;
    }
    if (!(v.s[i] > 0.0)) v.s[i] = opt.slack_push_warm;
    if (!(v.z[i] > 0.0)) v.z[i] = mu / v.s[i];
  }
  return true;
}

SolverStatus RiccatiIpmSolver::Impl::feedback(const Eigen::Ref<const VectorXd>& x0) {
  const auto t0 = Clock::now();
  const riccati::BusyPhase busy(helper.get());
  if (x0.size() != nx || !x0.allFinite()) return invalid();
  if (!prepared) {
    status = SolverStatus::NumericalFailure;
    return status;
  }
  prob.x0 = x0;
  wk[0].tmp_x = x0 - cur[0].x;
  st.model_time_s = st.hessian_time_s = st.newton_time_s = 0.0;  // this call's only
  // Full Newton step on x, u and the equality multipliers (so that u_0 is the step's
  // feedback law at x0); slacks and inequality multipliers are kept positive componentwise,
  // by the forward pass.
  newtonStep(wk[0].tmp_x, std::max(opt.tau_min, 1.0 - mu));
  for (int k = 0; k <= N; ++k) {
    StageWork& w = wk[k];
    StageVars& v = cur[k];
    v.x += w.dx;
    if (w.nu > 0) v.u += w.du;
    v.lam = w.lam_new;
    if (w.nc > 0) v.mu.head(w.nc) = w.mu_new.head(w.nc);
  }
  prepared = false;
  writeSolution();
  st.iterations = 1;
  st.barrier = mu;
  st.solve_time_s = seconds(t0, Clock::now());
  status = SolverStatus::Solved;
  return status;
}

}  // namespace pedi::ocp
