// The inequalities condensed into each stage's Newton system (Hessian, gradient, the constraint
// curvature), on the helper thread ahead of the recursion when there is one.
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <cmath>

#include "common/finite_block.hpp"

namespace pedi::ocp {

using riccati::seconds;

// Newton system: condensation of the inequalities into H, h.
// Returns false when the model's constraint Hessian failed or is not finite.
bool RiccatiIpmSolver::Impl::condense(double mu_, bool exact) {
  for (int k = 0; k <= N; ++k)
    if (!condenseStage(k, mu_, exact, st.hessian_time_s)) return false;
  return true;
}

// Stage k of condense(); the curvature's time is added to hess_s. Runs on the helper thread
// (look-ahead of the recursion) when there is one.
bool RiccatiIpmSolver::Impl::condenseStage(int k, double mu_, bool exact, double& hess_s) {
  StageModel& model = prob.model();
  exact = exact && model.hasConstraintHessian();
  StageWork& w = wk[k];
  const StageEval& e = ev[k];
  const StageVars& v = cur[k];
  if (w.cost_diagonal) {
    w.hess.setZero();
    w.hess.diagonal() = w.cost_hess_diag;
  } else {
    const StageCost& c = prob.cost[k];
    w.hess.topLeftCorner(w.nu, w.nu) = c.R;
    w.hess.bottomRightCorner(nx, nx) = c.Q;
    w.hess.bottomLeftCorner(nx, w.nu) = c.M;
    w.hess.topRightCorner(w.nu, nx) = c.M.transpose();
  }
  if (exact) {
    // H is [u; x] ordered; the recursion reads its lower triangle only
    const int nv = w.nv;
    if (curv_reuse_active && k < N - 1 && w.curv_valid) {
      for (int j = 0; j < nv; ++j) {  // H += the shifted curvature (shiftCurvature())
        const double* src = &w.curv(j, j);
        double* dst = &w.hess(j, j);
        for (int i = 0; i < nv - j; ++i) dst[i] += src[i];
      }
      // reused once: only an evaluated curvature is shifted on (else it would age a stage
      // per solve whenever a warm solve ends after this one factorisation)
      w.curv_valid = false;
    } else {
      const auto th = Clock::now();
      curvature_evaluations.fetch_add(1, std::memory_order_relaxed);
      w.curv_valid = false;
      const bool ok = model.constraintHessian(
          k, v.x, v.u, k < N ? cur[k + 1].lam : empty_u, v.mu.head(w.nc), v.z.head(w.ng),
          w.hess.bottomRightCorner(nx, nx), w.hess.bottomLeftCorner(nx, w.nu),
          w.hess.topLeftCorner(w.nu, w.nu));
      hess_s += seconds(th, Clock::now());
      if (!ok) return false;
      if (!std::isfinite(w.hess.sum())) return false;  // (Eigen's allFinite() is a scalar loop)
      // the curvature alone (H less the cost Hessian), kept for the next warm solve's first
      // step; stages with a diagonal cost Hessian only (the NMPC's; with a general one the
      // next step evaluates the curvature)
      if (w.cost_diagonal && opt.reuse_shifted_curvature) {
        for (int j = 0; j < nv; ++j) std::copy_n(&w.hess(j, j), nv - j, &w.curv(j, j));
        w.curv.diagonal() -= w.cost_hess_diag;
        w.curv_valid = true;
      }
    }
  } else {
    w.curv_valid = false;
  }
  w.grad = e.cost_grad;
  const int n = ni(k);
  for (int i = 0; i < n; ++i) {
    const double si = v.s[i];
    w.slack_fact[i] = si;
    w.sigma[i] = v.z[i] / si;
    w.ineq_res[i] = ineqValue(v, e, k, i) + si;
    w.grad_coef[i] = mu_ / si + w.sigma[i] * w.ineq_res[i];
  }
  // H += G' Sigma G (lower triangle; the recursion reads only that) over the non-zeros of
  // each row: constraint rows touch a few variables (friction faces ~12 of 42), so this is
  // ~10x fewer multiply-adds than the dense rank update.
  // The rows' non-zeros are kept (g_rowptr, g_col, g_val) for the other products with G of this
  // factorisation (h here, the chord right-hand side; read from the rows of the column-major
  // G, each costs a strided pass), and in column order (gc_row, gc_col, gc_val) for the slack step.
  int nnz = 0;
  for (int i = 0; i < w.ng; ++i) {
    w.g_rowptr[i] = nnz;
    int* nzi = w.g_col.data() + nnz;
    double* gv = w.g_val.data() + nnz;
    int n = 0;
    for (int j = 0; j < w.nv; ++j) {
      const double g = e.ineq_jac(i, j);
      if (g != 0.0) nzi[n] = j, gv[n++] = g;
    }
    nnz += n;
    const double sg = w.sigma[i], ci = w.grad_coef[i];
    for (int a = 0; a < n; ++a) {
      const double ga = sg * gv[a];
      double* hcol = &w.hess(0, nzi[a]);
      for (int b = a; b < n; ++b) hcol[nzi[b]] += ga * gv[b];
      w.grad[nzi[a]] += ci * gv[a];
    }
  }
  w.g_rowptr[w.ng] = nnz;
  // column order by a counting sort of the row lists
  int* start = w.gc_start.data();
  std::fill_n(start, w.nv + 1, 0);
  for (int t = 0; t < nnz; ++t) ++start[w.g_col[t] + 1];
  for (int j = 0; j < w.nv; ++j) start[j + 1] += start[j];
  for (int i = 0; i < w.ng; ++i)
    for (int t = w.g_rowptr[i]; t < w.g_rowptr[i + 1]; ++t) {
      const int q = start[w.g_col[t]]++;
      w.gc_row[q] = i, w.gc_col[q] = w.g_col[t], w.gc_val[q] = w.g_val[t];
    }
  for (int j = 0; j < w.nb; ++j) {
    const int idx = w.bound_index[j];
    w.hess(idx, idx) += w.sigma[w.ng + j];
    w.grad[idx] += w.bound_sign[j] * w.grad_coef[w.ng + j];
  }
  if (k < N) {
    w.defect = e.dyn - cur[k + 1].x;
    if (w.sparse_ba) {
      const double* ba = e.dyn_jac.data();
      const int* lin = w.ba_offset.data();
      double* val = w.ba_values.data();
      const int nnz = static_cast<int>(w.ba_values.size());
      for (int t = 0; t < nnz; ++t) val[t] = ba[lin[t]];
    }
  }
  // the elimination, assuming stage k+1 propagates no rows (the recursion checks): here it
  // runs ahead of the recursion on the helper, when the helper has time for it
  w.elim_done = k < N && elim_in_condensation;
  if (w.elim_done) eliminate(k, 0);
  return true;
}

// Newton system at the current iterate (condensation, curvature, backward recursion), timed.
// With a helper thread, the helper condenses stages N, N-1, ... while this thread runs the
// recursion right behind it (the recursion at stage k needs only stage k's condensed system);
// a stage the helper has not claimed yet when the recursion reaches it is condensed here.
// With `evaluate_stages` (RTI with a helper), each stage is also evaluated there first
// (prepareStage), so the model evaluations run beside the recursion as well.
bool RiccatiIpmSolver::Impl::newtonSystem(double mu_, bool exact, bool evaluate_stages) {
  const auto t0 = Clock::now();
  elim_in_condensation = !(exact && prob.model().hasConstraintHessian()) || curv_reuse_active;
  const double hess0 = st.hessian_time_s;
  bool ok;
  if (helper) {
    for (int k = 0; k <= N; ++k) ready[k].store(0, std::memory_order_relaxed);
    la.failed.store(false, std::memory_order_relaxed);
    la.mu = mu_;
    la.exact = exact;
    la.evaluate = evaluate_stages;
    LookAheadTimes times[2];  // on this thread / on the helper
    auto item = [&](int i) { condenseClaimed(N - i, times[currentStageWorker() == 0 ? 0 : 1]); };
    helper->begin(N + 1, item);  // item i = stage N - i
    la.active = true;
    ok = backward(0.0, times[0]);
    la.active = false;
    helper->finish();
    ok = ok || (!la.failed.load() && factoriseRegularised());
    // the curvature (and model) ran beside the recursion: its time is reported, not subtracted
    st.hessian_time_s += times[0].hess_s + times[1].hess_s;
    st.model_time_s += times[0].model_s + times[1].model_s;
    st.newton_time_s += seconds(t0, Clock::now());
  } else {
    ok = condense(mu_, exact) && factorise();
    st.newton_time_s += seconds(t0, Clock::now()) - (st.hessian_time_s - hess0);
  }
  return ok;
}

// Look-ahead condensation: condense stage k (claimed by this thread) and publish its flag.
void RiccatiIpmSolver::Impl::condenseClaimed(int k, LookAheadTimes& times) {
  bool okk = !la.failed.load(std::memory_order_relaxed);
  if (okk && la.evaluate) {
    const auto tm = Clock::now();
    okk = prepareStage(k);
    times.model_s += seconds(tm, Clock::now());
  }
  okk = okk && condenseStage(k, la.mu, la.exact, times.hess_s);
  if (!okk) la.failed.store(true, std::memory_order_relaxed);
  ready[k].store(okk ? 1 : 2, std::memory_order_release);
}

// The recursion's wait for stage k's condensed system: condenses it here when the helper has
// not claimed it yet. False when a condensation failed.
bool RiccatiIpmSolver::Impl::stageCondensed(int k, LookAheadTimes& times) {
  if (helper->claimIf(N - k)) {
    condenseClaimed(k, times);
    helper->complete();
  }
  return awaitFlag(ready[k]) == 1;
}

}  // namespace pedi::ocp
