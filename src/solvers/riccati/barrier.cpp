// Barrier parameter, slacks and inequality multipliers: initialisation, the slack step,
// fraction-to-boundary and the multiplier update.
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <cmath>

namespace pedi::ocp {

using riccati::kInf;

// The barrier update: adaptive (LOQO's centrality rule) until a line search fails, then
// monotone (Fiacco-McCormick, as Ipopt). Clears the filter when mu changes.
void RiccatiIpmSolver::Impl::updateBarrier(bool adaptive, const riccati::KktResiduals& r) {
  const double primal = r.primal, dual = r.dual, sd = r.sd, sc = r.sc;
  double cmu = r.complmu;
  if (adaptive) {
    double avg, mn;
    if (complementarity(avg, mn)) {
      const double xi = std::max(mn / avg, 1e-12);
      const double sigma = 0.1 * std::pow(std::min(0.05 * (1.0 - xi) / xi, 2.0), 3);
      // safeguard: keep the barrier above a fraction of the infeasibility
      const double floor_mu = std::max({opt.mu_min, opt.tol / 10.0, 1e-2 * primal});
      const double mu_new = std::min(std::max(sigma * avg, floor_mu), 1e5);
      if (mu_new != mu) nfilter = 0;
      mu = mu_new;
    }
  }
  while (!adaptive && mu > opt.mu_min &&
         std::max({primal, dual / sd, cmu / sc}) <= opt.kappa_eps * mu) {
    const double mu_new = std::max(std::max(opt.mu_min, opt.tol / 10.0),
                                   std::min(opt.kappa_mu * mu, std::pow(mu, opt.theta_mu)));
    if (mu_new >= mu) break;
    mu = mu_new;
    nfilter = 0;
    cmu = 0.0;
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < ni(k); ++i) cmu = std::max(cmu, std::abs(cur[k].s[i] * cur[k].z[i] - mu));
  }
}

// Mean and smallest s_i z_i over all inequality rows of the current iterate; false if none.
bool RiccatiIpmSolver::Impl::complementarity(double& avg, double& mn) const {
  double sum = 0.0;
  int n = 0;
  mn = kInf;
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < ni(k); ++i) {
      const double c = cur[k].s[i] * cur[k].z[i];
      sum += c;
      mn = std::min(mn, c);
      ++n;
    }
  avg = n > 0 ? sum / n : 0.0;
  return n > 0;
}

// Slack of inequality row i of stage k from its value; z from mu/s (cold, or a row shift()
// marked cold) or kept (warm).
void RiccatiIpmSolver::Impl::initSlack(int k, int i, bool warm, double mu_) {
  StageWork& w = wk[k];
  StageVars& v = cur[k];
  warm = warm && !w.cold_row[i];
  w.cold_row[i] = 0;
  const double push = warm ? opt.slack_push_warm : opt.slack_push;
  const double gi = ineqValue(v, ev[k], k, i);
  v.s[i] = std::max(-gi, push * std::max(1.0, std::abs(gi)));
  if (!warm || !have_duals || !(v.z[i] > 0.0))
    v.z[i] = std::min(1e3, mu_ / v.s[i]);
  else
    v.z[i] = std::max(v.z[i], 1e-2 * mu_ / v.s[i]);
}

void RiccatiIpmSolver::Impl::initSlacks(bool warm, double mu_) {
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < ni(k); ++i) initSlack(k, i, warm, mu_);
}

// Stage k's slack and inequality-multiplier steps from its du, dx (the forward pass calls it
// as soon as they are known).
void RiccatiIpmSolver::Impl::slackStep(int k) {
  StageWork& w = wk[k];
  const StageVars& v = cur[k];
  const int n = ni(k);
  w.dw.head(w.nu) = w.du;
  w.dw.segment(w.nu, nx) = w.dx;
  // ds = -G dw - rg over G's non-zeros at the factorisation
  const double* dw = w.dw.data();
  double* ds = w.ds.data();
  const double* rg = w.ineq_res.data();
  for (int i = 0; i < w.ng; ++i) ds[i] = -rg[i];
  const int nnz = w.g_rowptr[w.ng];
  for (int t = 0; t < nnz; ++t) ds[w.gc_row[t]] -= w.gc_val[t] * dw[w.gc_col[t]];
  for (int j = 0; j < w.nb; ++j)
    ds[w.ng + j] = -w.bound_sign[j] * dw[w.bound_index[j]] - rg[w.ng + j];
  // (two branch-free loops, which vectorise: the divisions set their cost)
  const double *s = v.s.data(), *z = v.z.data(), *sig = w.sigma.data();
  double* dz = w.dz.data();
  if (chord_step) {
    // the complementarity row linearised at the factorisation point (s_f, z_f):
    // z_f ds + s_f dz = mu - s z
    const double* sf = w.slack_fact.data();
    for (int i = 0; i < n; ++i) dz[i] = (mu - s[i] * z[i]) / sf[i] - sig[i] * ds[i];
  } else {
    for (int i = 0; i < n; ++i) dz[i] = mu / s[i] - z[i] - sig[i] * ds[i];
  }
}

// The real-time iteration's update of stage k's slacks and inequality multipliers: the full
// step, kept positive by the fraction tau.
void RiccatiIpmSolver::Impl::applySlackStep(int k, double tau) {
  const StageWork& w = wk[k];
  StageVars& v = cur[k];
  for (int i = 0; i < ni(k); ++i) {
    v.s[i] = std::max(v.s[i] + w.ds[i], (1.0 - tau) * v.s[i]);
    v.z[i] = std::max(v.z[i] + w.dz[i], (1.0 - tau) * v.z[i]);
  }
}

void RiccatiIpmSolver::Impl::fractionToBoundary(double tau, double& ap, double& ad) const {
  ap = 1.0;
  ad = 1.0;
  for (int k = 0; k <= N; ++k) {
    const StageWork& w = wk[k];
    const StageVars& v = cur[k];
    for (int i = 0; i < ni(k); ++i) {
      if (w.ds[i] < 0.0) ap = std::min(ap, -tau * v.s[i] / w.ds[i]);
      if (w.dz[i] < 0.0) ad = std::min(ad, -tau * v.z[i] / w.dz[i]);
    }
  }
}

void RiccatiIpmSolver::Impl::acceptTrial(double a, double ad, double mu_) {
  for (int k = 0; k <= N; ++k) {
    StageWork& w = wk[k];
    StageVars& v = cur[k];
    v.x.swap(trial[k].x);
    v.u.swap(trial[k].u);
    v.s.swap(trial[k].s);
    v.lam += a * (w.lam_new - v.lam);
    if (w.nc > 0) v.mu.head(w.nc) += a * (w.mu_new.head(w.nc) - v.mu.head(w.nc));
    const int n = ni(k);
    for (int i = 0; i < n; ++i) {
      double zi = v.z[i] + ad * w.dz[i];
      const double kap = 1e10;
      zi = std::min(std::max(zi, mu_ / (kap * v.s[i])), kap * mu_ / v.s[i]);
      v.z[i] = zi;
    }
  }
}

}  // namespace pedi::ocp
