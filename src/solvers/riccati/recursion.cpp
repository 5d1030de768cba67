// The generalized Riccati recursion: constraint elimination, backward pass (factorisation,
// inertia correction) and forward pass.
#include "solvers/riccati/impl.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace pedi::ocp {

namespace {
// BA' P BA as a symmetric rank update through P = L L' (fewer flops) pays off with SSE2 only;
// with AVX, Eigen's general GEMM kernel is faster than its triangular ones at these sizes.
#if defined(__AVX2__) || defined(__AVX512F__)
constexpr bool kCholeskyProduct = false;
#else
constexpr bool kCholeskyProduct = true;
#endif
}  // namespace

using Eigen::MatrixXd;
using Eigen::VectorXd;
using riccati::addBATimes;
using riccati::addBAtransposeTimes;
using riccati::copyLowerToUpper;
using riccati::multiAxpy;
using riccati::multiAxpyFrom;
using riccati::seconds;
using riccati::transposeInto;

// Stage k's constraint rows E = [C c; Gp_{k+1} BA, Gp_{k+1} b + gp_{k+1}] (m_next = the
// rows stage k+1 propagates): Gaussian elimination with full pivoting on the u columns (rank
// rho, permutation perm / pidx, row operations L), the echelon form of the state-only rest
// (Gp_k, gp_k), and W' = -(U11^-1 [U12 Ex1 e1])' by back substitution. Needs nothing of the
// recursion but stage k+1's propagated rows, so without them it runs in the condensation.
void RiccatiIpmSolver::Impl::eliminate(int k, int m_next) {
  StageWork& w = wk[k];
  const StageEval& e = ev[k];
  const int nv = w.nv;
  w.nrows_next = m_next;
  w.nrows = w.nc + m_next;
  const int m = w.nrows;
  if (w.nc > 0) {
    w.rows.topLeftCorner(w.nc, nv) = e.eq_jac.topRows(w.nc);
    w.rows.col(nv).head(w.nc) = e.eq.head(w.nc);
  }
  if (m_next > 0) {
    const StageWork& wn = wk[k + 1];
    w.rows.block(w.nc, 0, m_next, nv).noalias() = wn.x_rows.topRows(m_next) * e.dyn_jac;
    w.rows.col(nv).segment(w.nc, m_next) = wn.x_rows_rhs.head(m_next);
    w.rows.col(nv).segment(w.nc, m_next).noalias() += wn.x_rows.topRows(m_next) * w.defect;
  }
  for (int i = 0; i < nu; ++i) w.u_perm[i] = i;
  w.rank_u = 0;
  if (m > 0) {
    w.row_ops.topLeftCorner(m, m).setIdentity();
    // phase 1: full pivoting on the u block
    double scale = w.rows.topLeftCorner(m, nu).lpNorm<Eigen::Infinity>();
    const double tol = opt.pivot_tol * std::max(1.0, scale);
    int t = 0;
    for (; t < std::min(m, nu); ++t) {
      int ip = t, jp = t;
      double best_abs = 0.0;
      for (int j = t; j < nu; ++j)
        for (int i = t; i < m; ++i)
          if (std::abs(w.rows(i, j)) > best_abs) best_abs = std::abs(w.rows(i, j)), ip = i, jp = j;
      if (best_abs <= tol) break;
      if (ip != t) {
        w.rows.row(t).swap(w.rows.row(ip));
        w.row_ops.row(t).head(m).swap(w.row_ops.row(ip).head(m));
      }
      if (jp != t) {
        w.rows.col(t).head(m).swap(w.rows.col(jp).head(m));
        std::swap(w.u_perm[t], w.u_perm[jp]);
      }
      const double piv = w.rows(t, t);
      for (int i = t + 1; i < m; ++i) {
        const double f = w.rows(i, t) / piv;
        if (f == 0.0) continue;
        w.rows.row(i).segment(t, nv + 1 - t) -= f * w.rows.row(t).segment(t, nv + 1 - t);
        w.row_ops.row(i).head(m) -= f * w.row_ops.row(t).head(m);
        w.rows(i, t) = 0.0;
      }
    }
    w.rank_u = t;
    if (m > w.rank_u) w.rows.block(w.rank_u, 0, m - w.rank_u, nu).setZero();
    // phase 2: echelon form of the state-only rows
    w.nrows_x = echelonX(w, w.rank_u, nu, w.inconsistency);
    w.x_rows.topRows(w.nrows_x) = w.rows.block(w.rank_u, nu, w.nrows_x, nx);
    w.x_rows_rhs.head(w.nrows_x) = w.rows.col(nv).segment(w.rank_u, w.nrows_x);
  } else {
    w.nrows_x = 0;
    w.inconsistency = 0.0;
  }
  const int na = nv + 1;
  const int rho = w.rank_u, n2 = na - rho;
  int* pidx = w.perm_idx.data();
  for (int i = 0; i < na; ++i) pidx[i] = i < nu ? w.u_perm[i] : i;
  double* ca = w.axpy_coef.data();
  const double** pa = w.axpy_src.data();
  for (int t = rho - 1; t >= 0; --t) {
    double* wt = &w.w_map_t(0, t);
    for (int i = 0; i < n2; ++i) wt[i] = -w.rows(t, rho + i);
    for (int r = t + 1; r < rho; ++r)
      ca[r - t - 1] = -w.rows(t, r), pa[r - t - 1] = &w.w_map_t(0, r);
    multiAxpy(n2, rho - t - 1, ca, pa, wt);
    const double inv = 1.0 / w.rows(t, t);
    for (int i = 0; i < n2; ++i) wt[i] *= inv;
  }
}

// Row echelon reduction of rows [r0, m) of E on the x columns [c0, c0+nx); returns the rank
// and records the residual of the rows that became zero.
int RiccatiIpmSolver::Impl::echelonX(StageWork& w, int r0, int c0, double& incons) {
  const int m = w.nrows;
  int r = r0;
  double scale = 0.0;
  for (int i = r0; i < m; ++i)
    for (int j = c0; j < c0 + nx; ++j) scale = std::max(scale, std::abs(w.rows(i, j)));
  const double tol = opt.pivot_tol * std::max(1.0, scale);
  const int ncol = w.nv + 1;
  for (int j = c0; j < c0 + nx && r < m; ++j) {
    int ip = r;
    double best_abs = std::abs(w.rows(r, j));
    for (int i = r + 1; i < m; ++i)
      if (std::abs(w.rows(i, j)) > best_abs) best_abs = std::abs(w.rows(i, j)), ip = i;
    if (best_abs <= tol) continue;
    if (ip != r) {
      w.rows.row(r).head(ncol).swap(w.rows.row(ip).head(ncol));
      w.row_ops.row(r).head(m).swap(w.row_ops.row(ip).head(m));
    }
    const double piv = w.rows(r, j);
    for (int i = r + 1; i < m; ++i) {
      const double f = w.rows(i, j) / piv;
      if (f == 0.0) continue;
      w.rows.row(i).segment(j, ncol - j) -= f * w.rows.row(r).segment(j, ncol - j);
      w.row_ops.row(i).head(m) -= f * w.row_ops.row(r).head(m);
      w.rows(i, j) = 0.0;
    }
    ++r;
  }
  incons = 0.0;
  for (int i = r; i < m; ++i) incons = std::max(incons, std::abs(w.rows(i, w.nv)));
  return r - r0;
}

bool RiccatiIpmSolver::Impl::backward(double delta, LookAheadTimes& times) {
  // terminal stage
  if (la.active && !stageCondensed(N, times)) return false;
  {
    StageWork& w = wk[N];
    w.ctg_hess = w.hess.selfadjointView<Eigen::Lower>();
    w.ctg_hess.diagonal().array() += delta;
    w.ctg_grad = w.grad;
    w.nrows = w.nc;
    w.rank_u = 0;
    if (w.nrows > 0) {
      w.rows.topLeftCorner(w.nrows, nx) = ev[N].eq_jac.topRows(w.nc);
      w.rows.col(nx).head(w.nrows) = ev[N].eq.head(w.nc);
      w.row_ops.topLeftCorner(w.nrows, w.nrows).setIdentity();
      w.nrows_x = echelonX(w, 0, 0, w.inconsistency);
      w.x_rows.topRows(w.nrows_x) = w.rows.block(0, 0, w.nrows_x, nx);
      w.x_rows_rhs.head(w.nrows_x) = w.rows.col(nx).head(w.nrows_x);
    } else {
      w.nrows_x = 0;
      w.inconsistency = 0.0;
    }
  }
  for (int k = N - 1; k >= 0; --k) {
    if (la.active && !stageCondensed(k, times)) return false;
    StageWork& w = wk[k];
    const StageWork& wn = wk[k + 1];
    const StageEval& e = ev[k];
    const int nv = w.nv;
    // Ha = [H + BA' P BA, h + BA'(P b + p); ., 0]
    // (lower triangles only; P = L L' makes BA' P BA a symmetric rank-nx update)
    auto Hbar = rs.aug_hess.topLeftCorner(nv, nv);
    w.aug_grad = w.grad;
    if (w.sparse_ba) {
      // BA' P BA and BA'(P b + p) over the structural non-zeros of BA (contiguous axpys);
      // the first pass of each column reads H (P BA: nothing) instead of a separate copy
      const int* cp = w.ba_colptr.data();
      const double* val = w.ba_values.data();
      for (int j = 0; j < nv; ++j)
        multiAxpyFrom(nx, cp[j + 1] - cp[j], val + cp[j], w.ba_p_cols.data() + cp[j], nullptr,
                      &rs.p_ba(0, j));
      transposeInto(nx, nv, rs.p_ba.data(), static_cast<int>(rs.p_ba.outerStride()),
                    rs.p_ba_t.data(), static_cast<int>(rs.p_ba_t.outerStride()));
      for (int j = 0; j < nv; ++j) {
        multiAxpyFrom(nv - j, cp[j + 1] - cp[j], val + cp[j], w.ba_pbat_cols.data() + cp[j],
                      &w.hess(j, j), &rs.aug_hess(j, j));
        rs.aug_hess(j, j) += delta;
      }
      costToGoGradient(k, w.defect, w.tmp_x);
      addBAtransposeTimes(w, e, w.tmp_x, w.aug_grad, val);
    } else {
      // column copies of the lower triangle (Eigen's triangular assignment goes entry by entry)
      for (int j = 0; j < nv; ++j) {
        std::copy_n(&w.hess(j, j), nv - j, &rs.aug_hess(j, j));
        rs.aug_hess(j, j) += delta;
      }
      w.aug_grad.noalias() += e.dyn_jac.transpose() * wn.ctg_grad;
      bool chol = false;
      if (kCholeskyProduct) {
        rs.p_chol = wn.ctg_hess;
        Eigen::Ref<MatrixXd> Lr(rs.p_chol);
        Eigen::LLT<Eigen::Ref<MatrixXd>> lltp(Lr);
        chol = lltp.info() == Eigen::Success;
      }
      if (chol) {
        rs.p_ba.noalias() = rs.p_chol.triangularView<Eigen::Lower>().transpose() * e.dyn_jac;
        Hbar.selfadjointView<Eigen::Lower>().rankUpdate(rs.p_ba.transpose());
        w.tmp_x.noalias() = rs.p_chol.triangularView<Eigen::Lower>().transpose() * w.defect;
        w.aug_grad.noalias() += rs.p_ba.transpose() * w.tmp_x;
      } else {  // plain products (AVX builds, or P only semidefinite)
        rs.p_ba.noalias() = wn.ctg_hess * e.dyn_jac;
        Hbar.noalias() += e.dyn_jac.transpose() * rs.p_ba;
        w.tmp_x.noalias() = wn.ctg_hess * w.defect;
        w.aug_grad.noalias() += e.dyn_jac.transpose() * w.tmp_x;
      }
    }
    rs.aug_hess.row(nv).head(nv) = w.aug_grad.transpose();
    rs.aug_hess(nv, nv) = 0.0;
    // the constraint rows' elimination and W' (done in the condensation when stage k+1
    // propagates no rows, which is what it assumed)
    if (!(w.elim_done && wn.nrows_x == 0)) eliminate(k, wn.nrows_x);
    // Reduction onto [u2; x; 1] in the permuted order (pidx): with u1 = W [u2; x; 1],
    // Hr = Hp22 + Z'W + W'Z, Z = Hp12 + 1/2 Hp11 W (lower triangles only). The inner
    // dimensions here are rho and nz (a few rows), where column axpys beat Eigen's packed
    // GEMM kernels by a wide margin.
    const int na = nv + 1;
    const int rho = w.rank_u, n2 = na - rho, nz = nu - rho;
    const int* pidx = w.perm_idx.data();
    auto ha = [&](int i, int j) { return i >= j ? rs.aug_hess(i, j) : rs.aug_hess(j, i); };
    auto Hr = rs.red_hess.topLeftCorner(n2, n2);
    // gather the lower triangle of Hp22; the x and 1 rows/columns are not permuted (with
    // rho > 0 the update Z'W + W'Z below reads those columns from Ha itself)
    for (int j = 0; j < n2; ++j) {
      const int pj = pidx[rho + j];
      if (rho + j >= nu) {
        if (rho == 0) Hr.col(j).tail(n2 - j) = rs.aug_hess.col(pj).tail(n2 - j);
      } else {
        // u2 rows permuted, the x and 1 rows (below the diagonal of column pj) are not
        for (int i = j; i < nz; ++i) Hr(i, j) = ha(pidx[rho + i], pj);
        Hr.col(j).tail(na - nu) = rs.aug_hess.col(pj).tail(na - nu);
      }
    }
    if (rho > 0) {
      // Hp1' = (rows [0, rho) of Hp)'
      for (int t = 0; t < rho; ++t) {
        for (int i = 0; i < nu; ++i) w.hp1_t(i, t) = ha(pidx[i], pidx[t]);
        w.hp1_t.col(t).tail(na - nu) = rs.aug_hess.col(pidx[t]).tail(na - nu);
      }
      double* ca = w.axpy_coef.data();
      const double** pa = w.axpy_src.data();
      for (int t = 0; t < rho; ++t) {
        double* zt = &w.z_t(0, t);
        std::copy_n(&w.hp1_t(rho, t), n2, zt);
        for (int r = 0; r < rho; ++r) ca[r] = 0.5 * w.hp1_t(r, t), pa[r] = &w.w_map_t(0, r);
        multiAxpy(n2, rho, ca, pa, zt);
      }
      for (int t = 0; t < rho; ++t) pa[2 * t] = &w.z_t(0, t), pa[2 * t + 1] = &w.w_map_t(0, t);
      for (int j = 0; j < n2; ++j) {
        for (int t = 0; t < rho; ++t) ca[2 * t] = w.w_map_t(j, t), ca[2 * t + 1] = w.z_t(j, t);
        const double* src = j < nz ? &rs.red_hess(j, j) : &rs.aug_hess(rho + j, rho + j);
        multiAxpyFrom(n2 - j, 2 * rho, ca, pa, src, &rs.red_hess(j, j), j);
      }
    }
    // Riccati step on the free inputs u2: Ruu = L L', V' = Hr[u2 rows..]' L^-T,
    // P = Qxx - Vx' Vx, p = q - Vx' v1, K' = -V' L^-1
    MatrixXd& P = w.ctg_hess;
    if (nz > 0) {
      Eigen::Ref<MatrixXd> Ruu = rs.red_hess.topLeftCorner(nz, nz);
      Eigen::LLT<Eigen::Ref<MatrixXd>> llt(Ruu);
      if (llt.info() != Eigen::Success) return false;
      const auto Lr = rs.red_hess.topLeftCorner(nz, nz);
      for (int j = 0; j < nz; ++j)
        std::copy_n(&Lr(j, j), nz - j, &w.ruu_chol(j, j));  // chord steps
      // V' = rows [nz, n2) x columns [0, nz) of Hr ((nx+1) x nz), overwritten in place
      auto Vt = [&](int i, int t) -> double& { return rs.red_hess(nz + i, t); };
      double* ca = w.axpy_coef.data();
      const double** pa = w.axpy_src.data();
      for (int t = 0; t < nz; ++t) {
        double* vt = &Vt(0, t);
        for (int r = 0; r < t; ++r) ca[r] = -Lr(t, r), pa[r] = &Vt(0, r);
        multiAxpy(nx + 1, t, ca, pa, vt);
        const double inv = 1.0 / Lr(t, t);
        for (int i = 0; i <= nx; ++i) vt[i] *= inv;
      }
      for (int t = 0; t < nz; ++t) pa[t] = &Vt(0, t);
      for (int j = 0; j < nx; ++j) {
        for (int t = 0; t < nz; ++t) ca[t] = -Vt(j, t);
        multiAxpyFrom(nx - j, nz, ca, pa, &rs.red_hess(nz + j, nz + j), &P(j, j), j);
      }
      for (int i = 0; i < nx; ++i) w.ctg_grad[i] = rs.red_hess(nz + nx, nz + i);
      for (int t = 0; t < nz; ++t) ca[t] = -Vt(nx, t);
      multiAxpy(nx, nz, ca, pa, w.ctg_grad.data());
      // K' ((nx+1) x nz): u2 = K [x; 1]
      for (int t = nz - 1; t >= 0; --t) {
        double* kt = &w.gain_t(0, t);
        for (int i = 0; i <= nx; ++i) kt[i] = -Vt(i, t);
        for (int r = t + 1; r < nz; ++r) ca[r - t - 1] = -Lr(r, t), pa[r - t - 1] = &w.gain_t(0, r);
        multiAxpy(nx + 1, nz - t - 1, ca, pa, kt);
        const double inv = 1.0 / Lr(t, t);
        for (int i = 0; i <= nx; ++i) kt[i] *= inv;
      }
    } else {
      for (int j = 0; j < nx; ++j) P.col(j).tail(nx - j) = rs.red_hess.col(j).segment(j, nx - j);
      for (int i = 0; i < nx; ++i) w.ctg_grad[i] = rs.red_hess(nx, i);
    }
    copyLowerToUpper(nx, P.data(), static_cast<int>(P.outerStride()));
    // a NaN or Inf anywhere makes the sum non-finite (overflow only errs on the safe side)
    if (!std::isfinite(P.sum() + w.ctg_grad.sum())) return false;
  }
  return true;
}

// Inertia correction after backward(0) failed.
bool RiccatiIpmSolver::Impl::factoriseRegularised() {
  double delta = delta_w_last == 0.0 ? 1e-4 : std::max(1e-20, delta_w_last / 3.0);
  for (int it = 0; it < 40; ++it) {
    ++nreg;
    if (backward(delta)) {
      delta_w_last = delta;
      return true;
    }
    delta *= delta_w_last == 0.0 ? 100.0 : 8.0;
    if (delta > 1e40) break;
  }
  return false;
}

// tau_apply > 0 (the real-time iteration): the slack steps are also applied, kept positive by
// the fraction tau_apply, as each stage's is computed.
void RiccatiIpmSolver::Impl::newtonStep(const Eigen::Ref<const VectorXd>& dx0, double tau_apply) {
  const auto t0 = Clock::now();
  forward(dx0, chord_step ? evt : ev, tau_apply);
  st.newton_time_s += seconds(t0, Clock::now());
}

void RiccatiIpmSolver::Impl::forward(const Eigen::Ref<const VectorXd>& dx0,
                                     const std::vector<StageEval>& em, double tau_apply) {
  // With a helper, the slack steps follow the recursion on the helper, stage by stage: their
  // data (G's non-zeros, Sigma, the residuals) come from the condensation, which the helper
  // ran for most stages, so this thread neither waits for them nor pulls them across.
  // The dynamics multiplier lam_k (from the cost-to-go at dx_k) goes with them: the recursion
  // below does not read it, and P_k dx_k is the largest product of a forward stage.
  auto slacks = [this, tau_apply](int k) {
    dynamicsMultiplier(k);
    slackStep(k);
    if (tau_apply > 0.0) applySlackStep(k, tau_apply);
  };
  auto follow = [this, &slacks](int k) {
    awaitFlag(stepped[k]);
    slacks(k);
  };
  if (helper) {
    for (int k = 0; k <= N; ++k) stepped[k].store(0, std::memory_order_relaxed);
    helper->begin(N + 1, follow);
  }
  auto stageStepped = [this, &slacks](int k) {
    if (helper)
      stepped[k].store(1, std::memory_order_release);
    else
      slacks(k);
  };
  wk[0].dx = dx0;
  wk[0].x_row_mult.head(wk[0].nrows_x).setZero();
  for (int k = 0; k < N; ++k) {
    StageWork& w = wk[k];
    StageWork& wn = wk[k + 1];
    const int rho = w.rank_u, nz = nu - rho, nv = w.nv;
    // up = [u1; u2; x; 1] in permuted order
    auto u2 = w.perm_step.segment(rho, nz);
    if (nz > 0) {
      u2.noalias() = w.gain_t.topLeftCorner(nx, nz).transpose() * w.dx;
      u2 += w.gain_t.row(nx).head(nz).transpose();
    }
    w.perm_step.segment(nu, nx) = w.dx;
    w.perm_step[nv] = 1.0;
    if (rho > 0)
      w.perm_step.head(rho).noalias() =
          w.w_map_t.topLeftCorner(nv + 1 - rho, rho).transpose() * w.perm_step.tail(nv + 1 - rho);
    for (int i = 0; i < nu; ++i) w.du[w.u_perm[i]] = w.perm_step[i];
    // multipliers of the stage's constraint rows
    const int m = w.nrows;
    if (m > 0) {
      w.row_mult_ech.head(m).setZero();
      if (rho > 0) {
        w.pivot_grad.head(rho).noalias() = w.hp1_t.leftCols(rho).transpose() * w.perm_step;
        auto e1 = w.row_mult_ech.head(rho);
        e1 = -w.pivot_grad.head(rho);
        w.rows.topLeftCorner(rho, rho).transpose().triangularView<Eigen::Lower>().solveInPlace(e1);
      }
      if (w.nrows_x > 0) w.row_mult_ech.segment(rho, w.nrows_x) = w.x_row_mult.head(w.nrows_x);
      w.row_mult.head(m).noalias() =
          w.row_ops.topLeftCorner(m, m).transpose() * w.row_mult_ech.head(m);
      w.mu_new.head(w.nc) = w.row_mult.head(w.nc);
      wn.x_row_mult.head(w.nrows_next) = w.row_mult.segment(w.nc, w.nrows_next);
    } else {
      wn.x_row_mult.head(w.nrows_next).setZero();
    }
    stageStepped(k);
    // state propagation
    wn.dx = w.defect;
    addBATimes(w, em[k], w.du, w.dx, wn.dx, w.ba_values.data());
  }
  {
    StageWork& w = wk[N];
    if (w.nrows > 0) {
      w.row_mult_ech.head(w.nrows).setZero();
      w.row_mult_ech.head(w.nrows_x) = w.x_row_mult.head(w.nrows_x);
      w.row_mult.head(w.nrows).noalias() =
          w.row_ops.topLeftCorner(w.nrows, w.nrows).transpose() * w.row_mult_ech.head(w.nrows);
      w.mu_new.head(w.nc) = w.row_mult.head(w.nc);
    }
  }
  stageStepped(N);
  if (helper) helper->finish();
}

// lam_k = P_k dx_k + p_k + Gp_k' nu_k, once the forward pass knows dx_k and nu_k (at stage 0
// nu_0 is zero: x_0 is fixed).
void RiccatiIpmSolver::Impl::dynamicsMultiplier(int k) {
  StageWork& w = wk[k];
  if (k == 0) {
    w.lam_new = w.ctg_grad;
    w.lam_new.noalias() += w.ctg_hess * w.dx;
    return;
  }
  costToGoGradient(k - 1, w.dx, w.lam_new);
  if (w.nrows_x > 0)
    w.lam_new.noalias() += w.x_rows.topRows(w.nrows_x).transpose() * w.x_row_mult.head(w.nrows_x);
}

// Linear inconsistency of the step (constraint rows the recursion could not satisfy).
double RiccatiIpmSolver::Impl::inconsistency() const {
  double r = 0.0;
  for (int k = 0; k <= N; ++k) r = std::max(r, wk[k].inconsistency);
  const StageWork& w = wk[0];
  for (int i = 0; i < w.nrows_x; ++i)
    r = std::max(r, std::abs(w.x_rows.row(i).dot(w.dx) + w.x_rows_rhs[i]));
  return r;
}

}  // namespace pedi::ocp
