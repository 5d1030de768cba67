// The merit function and Ipopt's filter line search.
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <cmath>

namespace pedi::ocp {

using riccati::sumLog;

// Constraint violation (l1) and barrier objective.
void RiccatiIpmSolver::Impl::meritValues(const std::vector<StageVars>& v,
                                         const std::vector<StageEval>& es, double mu_,
                                         double& theta, double& phi, double& cost) {
  forEachStage([&](int k) {
    riccati::StageMeasures& r = measures[k];
    const StageWork& w = wk[k];
    const StageEval& e = es[k];
    const StageVars& vk = v[k];
    r.cost = e.cost;
    r.theta = 0.0;
    if (k < N) r.theta += (e.dyn - v[k + 1].x).lpNorm<1>();
    if (w.nc > 0) r.theta += e.eq.head(w.nc).lpNorm<1>();
    const int n = ni(k);
    for (int i = 0; i < n; ++i) r.theta += std::abs(ineqValue(vk, e, k, i) + vk.s[i]);
    r.log_s = sumLog(vk.s.data(), n);
  });
  theta = (v[0].x - prob.x0).lpNorm<1>();
  phi = 0.0;
  cost = 0.0;
  for (int k = 0; k <= N; ++k) {
    cost += measures[k].cost;
    theta += measures[k].theta;
    phi -= measures[k].log_s;
  }
  phi = cost + mu_ * phi;
}

double RiccatiIpmSolver::Impl::gradPhiDir(double mu_) const {
  double d = 0.0;
  for (int k = 0; k <= N; ++k) {
    const StageWork& w = wk[k];
    const StageEval& e = ev[k];
    if (w.nu > 0) d += e.cost_grad.head(w.nu).dot(w.du);
    d += e.cost_grad.tail(nx).dot(w.dx);
    for (int i = 0; i < ni(k); ++i) d -= mu_ * w.ds[i] / cur[k].s[i];
  }
  return d;
}

void RiccatiIpmSolver::Impl::makeTrial(double a) {
  for (int k = 0; k <= N; ++k) {
    const StageWork& w = wk[k];
    trial[k].x = cur[k].x + a * w.dx;
    if (w.nu > 0) trial[k].u = cur[k].u + a * w.du;
    const int n = ni(k);
    trial[k].s.head(n) = cur[k].s.head(n) + a * w.ds.head(n);
  }
}

bool RiccatiIpmSolver::Impl::filterAcceptable(double theta, double phi) const {
  for (int i = 0; i < nfilter; ++i)
    if (theta >= filter[i].first && phi >= filter[i].second) return false;
  return true;
}

void RiccatiIpmSolver::Impl::filterAdd(double theta, double phi) {
  if (nfilter < static_cast<int>(filter.size())) {
    filter[nfilter++] = {theta, phi};
  } else {
    // overwrite the entry with the largest theta (least useful)
    int j = 0;
    for (int i = 1; i < nfilter; ++i)
      if (filter[i].first > filter[j].first) j = i;
    filter[j] = {theta, phi};
  }
}

// Ipopt's filter line search along the step in wk from cur, backtracking from the
// fraction-to-boundary step amax (a chord step: its first trial only). The last trial is left
// in trial / evt.
riccati::LineSearchResult RiccatiIpmSolver::Impl::filterLineSearch(double theta, double phi,
                                                                   double dphi, double amax,
                                                                   double theta_max,
                                                                   double theta_min) {
  riccati::LineSearchResult r;
  double& a = r.alpha;
  a = amax;
  const double gamma_theta = 1e-5, gamma_phi = 1e-8, eta_phi = 1e-8, s_theta = 1.1, s_phi = 2.3,
               delta_sw = 1.0;
  double a_min = 1e-10;
  if (dphi < 0.0)
    a_min = std::max(
        1e-12, 0.05 * std::min({gamma_theta, gamma_phi * theta / (-dphi),
                                delta_sw * std::pow(theta, s_theta) / std::pow(-dphi, s_phi)}));
  else
    a_min = std::max(1e-12, 0.05 * gamma_theta);
  bool first = true, last_finite = false;
  double &th_t = r.theta, &ph_t = r.phi, &c_t = r.cost;
  for (int ls = 0; ls < 60; ++ls) {
    makeTrial(a);
    r.trial_has_jac = first;
    const bool ok = evaluate(trial, evt, first);
    first = false;
    if (ok) {
      meritValues(trial, evt, mu, th_t, ph_t, c_t);
      last_finite = std::isfinite(th_t) && std::isfinite(ph_t);
    } else {
      last_finite = false;
    }
    if (last_finite && th_t <= theta_max) {
      if (filterAcceptable(th_t, ph_t)) {
        const bool switching =
            dphi < 0.0 && a * std::pow(-dphi, s_phi) > delta_sw * std::pow(theta, s_theta);
        if (switching && theta <= theta_min) {
          if (ph_t <= phi + eta_phi * a * dphi) {
            r.accepted = true;
            break;
          }
        } else if (th_t <= (1.0 - gamma_theta) * theta || ph_t <= phi - gamma_phi * theta) {
          filterAdd((1.0 - gamma_theta) * theta, phi - gamma_phi * theta);
          r.accepted = true;
          break;
        }
      }
    }
    if (chord_step) break;  // a chord step is taken whole or not at all
    a *= 0.5;
    if (a < a_min) break;
  }
  return r;
}

}  // namespace pedi::ocp
