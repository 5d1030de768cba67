// The interior-point iteration: residuals, barrier update, Newton or chord step, line search,
// termination.
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pedi::ocp {

using riccati::addBAtransposeTimes;
using riccati::kInf;
using riccati::seconds;

// KKT residuals at the current iterate (needs ev with Jacobians); leaves each stage's
// Lagrangian gradient in wk[k].lagr_grad.
void RiccatiIpmSolver::Impl::residuals(double mu_, riccati::KktResiduals& res) {
  forEachStage([&](int k) { stageResiduals(k, mu_, measures[k]); });
  double primal = (cur[0].x - prob.x0).lpNorm<Eigen::Infinity>();
  double max_viol = primal, dual = 0.0, compl0 = 0.0, complmu = 0.0;
  double sum_mult = 0.0, sum_z = 0.0;
  int n_mult = 0, n_z = 0;
  for (int k = 0; k <= N; ++k) {
    const riccati::StageMeasures& r = measures[k];
    primal = std::max(primal, r.primal);
    max_viol = std::max(max_viol, r.viol);
    dual = std::max(dual, r.dual);
    compl0 = std::max(compl0, r.compl0);
    complmu = std::max(complmu, r.complmu);
    sum_z += r.sum_z;
    sum_mult += r.sum_mult;
    n_z += r.n_z;
    n_mult += r.n_mult;
  }
  const double smax = 100.0;
  res.primal = primal;
  res.viol = max_viol;
  res.dual = dual;
  res.compl0 = compl0;
  res.complmu = complmu;
  res.sd = std::max(smax, (sum_mult + sum_z) / std::max(1, n_mult + n_z)) / smax;
  res.sc = std::max(smax, sum_z / std::max(1, n_z)) / smax;
}

void RiccatiIpmSolver::Impl::stageResiduals(int k, double mu_, riccati::StageMeasures& r) {
  r = riccati::StageMeasures{};
  StageWork& w = wk[k];
  const StageEval& e = ev[k];
  const StageVars& v = cur[k];
  if (k < N) {
    const double d = (e.dyn - cur[k + 1].x).lpNorm<Eigen::Infinity>();
    r.primal = std::max(r.primal, d);
    r.viol = std::max(r.viol, d);
  }
  if (w.nc > 0) {
    const double d = e.eq.head(w.nc).lpNorm<Eigen::Infinity>();
    r.primal = std::max(r.primal, d);
    r.viol = std::max(r.viol, d);
  }
  // Lagrangian gradient in [u; x]
  w.lagr_grad = e.cost_grad;
  if (k < N) addBAtransposeTimes(w, e, cur[k + 1].lam, w.lagr_grad);
  w.lagr_grad.tail(nx) -= v.lam;
  if (w.nc > 0) w.lagr_grad.noalias() += e.eq_jac.topRows(w.nc).transpose() * v.mu.head(w.nc);
  if (w.ng > 0) w.lagr_grad.noalias() += e.ineq_jac.topRows(w.ng).transpose() * v.z.head(w.ng);
  for (int j = 0; j < w.nb; ++j) w.lagr_grad[w.bound_index[j]] += w.bound_sign[j] * v.z[w.ng + j];
  if (k == 0) {
    // lam_0, the multiplier of x_0 = x0, appears in no other equation: take the value that
    // makes the x_0-gradient vanish (the primal iterate and the other multipliers are
    // unchanged; the Newton step's lam_0 is only accurate to first order)
    cur[0].lam += w.lagr_grad.tail(nx);
    w.lagr_grad.tail(nx).setZero();
  }
  r.dual = w.lagr_grad.lpNorm<Eigen::Infinity>();
  if (opt.print_level > 1 && r.dual > 0.0) {
    Eigen::Index im;
    w.lagr_grad.cwiseAbs().maxCoeff(&im);
    std::printf("   dual max stage %d comp %d val %.3e\n", k, int(im), w.lagr_grad[im]);
  }
  for (int i = 0; i < ni(k); ++i) {
    const double gi = ineqValue(v, e, k, i);
    r.primal = std::max(r.primal, std::abs(gi + v.s[i]));
    r.viol = std::max(r.viol, gi);
    r.compl0 = std::max(r.compl0, v.s[i] * v.z[i]);
    r.complmu = std::max(r.complmu, std::abs(v.s[i] * v.z[i] - mu_));
    r.sum_z += std::abs(v.z[i]);
    ++r.n_z;
  }
  r.sum_mult = v.lam.lpNorm<1>() + v.mu.head(w.nc).lpNorm<1>();
  r.n_mult = nx + w.nc;
}

void RiccatiIpmSolver::Impl::copyVars(std::vector<StageVars>& dst,
                                      const std::vector<StageVars>& src) {
  for (int k = 0; k <= N; ++k) {
    dst[k].x = src[k].x;
    dst[k].u = src[k].u;
    dst[k].lam = src[k].lam;
    dst[k].mu = src[k].mu;
    dst[k].s = src[k].s;
    dst[k].z = src[k].z;
  }
}

SolverStatus RiccatiIpmSolver::Impl::invalid() {
  status = SolverStatus::InvalidInput;
  st = SolverStats{};
  return status;
}

SolverStatus RiccatiIpmSolver::Impl::finish(SolverStatus s, Clock::time_point t0, double best_err,
                                            double err) {
  chord_step = false;
  if (s != SolverStatus::Solved && best_err < err) {
    copyVars(cur, best);
  }
  writeSolution();
  have_guess = true;
  have_duals = true;
  status = s;
  st.solve_time_s = seconds(t0, Clock::now());
  st.barrier = mu;
  st.regularisations = nreg;
  st.curvature_evaluations = curvature_evaluations.load(std::memory_order_relaxed);
  return s;
}

SolverStatus RiccatiIpmSolver::Impl::solve() {
  const auto t0 = Clock::now();
  const riccati::BusyPhase busy(helper.get());  // waking takes tens of microseconds: now
  st = SolverStats{};
  nreg = 0;
  curvature_evaluations.store(0, std::memory_order_relaxed);
  prepared = false;
  if (!checkAndSetup()) return invalid();
  const bool warm = have_guess;
  for (int k = 0; k <= N; ++k)
    if (!cur[k].x.allFinite() || !cur[k].u.allFinite()) {
      coldStart();
      break;
    }
  if (!warm) coldStart();
  mu = warm ? opt.mu_init_warm : opt.mu_init;
  if (!evaluate(cur, ev, true)) {
    // a warm start may have left the model's domain: retry cold
    coldStart();
    if (!evaluate(cur, ev, true)) {
      status = SolverStatus::NumericalFailure;
      writeSolution();
      st.solve_time_s = seconds(t0, Clock::now());
      return status;
    }
  }
  initSlacks(warm, mu);
  // the first Newton step of a shifted warm start reuses the last solve's curvature (a cold
  // start, here or on the way, has cleared curv_shifted)
  bool reuse_curv = warm && curv_shifted && opt.reuse_shifted_curvature && opt.exact_hessian;
  curv_shifted = false;
  double avg_compl, min_compl;
  if (warm && have_duals && opt.warm_barrier_from_complementarity &&
      complementarity(avg_compl, min_compl)) {
    // a warm start near a solution has s z ~ the last barrier: start there, not at
    // mu_init_warm, or the first iterations only re-centre and come back
    mu = std::min(mu, std::max({opt.mu_min, opt.tol / 10.0, avg_compl}));
  }
  nfilter = 0;
  double theta, phi, cost;
  meritValues(cur, ev, mu, theta, phi, cost);
  const double theta_max = 1e4 * std::max(1.0, theta);
  const double theta_min = 1e-4 * std::max(1.0, theta);
  double best_err = kInf, err = kInf;
  int ls_fail = 0, incons_count = 0;
  bool adaptive = opt.barrier == RiccatiIpmOptions::Barrier::Adaptive;
  bool factor_fresh = false;  // the last step was a full Newton step (a chord step may follow)
  chord_step = false;
  for (int iter = 0;; ++iter) {
    riccati::KktResiduals res;
    residuals(mu, res);
    const double primal = res.primal, dual = res.dual, c0 = res.compl0, sd = res.sd, sc = res.sc;
    st.iterations = iter;
    st.primal_residual = std::max(primal, 0.0);
    st.dual_residual = dual;
    st.complementarity = c0;
    st.objective = cost;
    err = std::max({primal, dual / sd, c0 / sc});
    if (!std::isfinite(err)) return finish(SolverStatus::NumericalFailure, t0, best_err, kInf);
    if (err < best_err) {
      best_err = err;
      copyVars(best, cur);
    }
    if (err <= opt.tol) return finish(SolverStatus::Solved, t0, best_err, err);
    updateBarrier(adaptive, res);
    if (iter >= opt.max_iterations) return finish(SolverStatus::MaxIterations, t0, best_err, err);
    if (seconds(t0, Clock::now()) > opt.time_limit_s)
      return finish(SolverStatus::TimeLimit, t0, best_err, err);
    // Newton step, or a chord step on the last factorisation
    chord_step = factor_fresh && err <= opt.chord_tol_factor * opt.tol;
    if (chord_step) {
      chordSystem(mu);
      ++st.chord_steps;
    } else {
      curv_reuse_active = reuse_curv;
      reuse_curv = false;
      const bool ok = newtonSystem(mu, opt.exact_hessian);
      curv_reuse_active = false;
      if (!ok) return finish(SolverStatus::NumericalFailure, t0, best_err, err);
    }
    factor_fresh = !chord_step;
    wk[0].tmp_x = prob.x0 - cur[0].x;
    newtonStep(wk[0].tmp_x);
    const double inc = inconsistency();
    incons_count = inc > std::max(1e-6, 10 * opt.tol) ? incons_count + 1 : 0;
    if (incons_count >= 8) return finish(SolverStatus::Infeasible, t0, best_err, err);
    const double tau = std::max(opt.tau_min, 1.0 - mu);
    double amax, az;
    fractionToBoundary(tau, amax, az);
    meritValues(cur, ev, mu, theta, phi, cost);
    const double dphi = gradPhiDir(mu);
    const riccati::LineSearchResult ls =
        filterLineSearch(theta, phi, dphi, amax, theta_max, theta_min);
    bool accepted = ls.accepted, trial_has_jac = ls.trial_has_jac;
    double a = ls.alpha, th_t = ls.theta, ph_t = ls.phi, c_t = ls.cost;
    if (!accepted && chord_step) {
      --st.chord_steps;
      chord_step = false;
      continue;  // a full Newton step from the same iterate
    }
    if (!accepted && adaptive) {
      // fall back to the monotone strategy (Ipopt does the same) and retry from here
      adaptive = false;
      mu = std::max(mu, 0.1 * std::max(primal, c0));
      nfilter = 0;
      factor_fresh = false;  // evt holds line-search trials, not the factorisation's point
      continue;
    }
    if (!accepted) {
      ++ls_fail;
      if (ls_fail >= opt.max_line_search_failures)
        return finish(
            theta > std::sqrt(opt.tol) ? SolverStatus::Infeasible : SolverStatus::NumericalFailure,
            t0, best_err, err);
      // recovery: take the full fraction-to-boundary step and forget the filter
      nfilter = 0;
      a = amax;
      makeTrial(a);
      trial_has_jac = true;
      if (!evaluate(trial, evt, true))
        return finish(SolverStatus::NumericalFailure, t0, best_err, err);
      meritValues(trial, evt, mu, th_t, ph_t, c_t);
    } else {
      ls_fail = 0;
    }
    if (!trial_has_jac) {
      if (!evaluate(trial, evt, true))
        return finish(SolverStatus::NumericalFailure, t0, best_err, err);
    }
    if (opt.print_level > 0)
      std::printf(
          "%3d mu %.1e th %.3e phi %.6e pr %.2e du %.2e co %.2e a %.2e az %.2e amax %.2e acc %d "
          "dphi %.2e reg %d chord %d\n",
          iter, mu, theta, phi, primal, dual, c0, a, az, amax, accepted ? 1 : 0, dphi, nreg,
          chord_step ? 1 : 0);
    acceptTrial(a, az, mu);
    std::swap(ev, evt);
    cost = c_t;
    theta = th_t;
  }
}

}  // namespace pedi::ocp
