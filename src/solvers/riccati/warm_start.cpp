// Cold starts, warm starts (initial guesses, shifts) and the solution copied out.
#include "solvers/riccati/impl.hpp"

#include <algorithm>

namespace pedi::ocp {

void RiccatiIpmSolver::Impl::coldStart() {
  curv_shifted = false;  // the stored curvature belongs to another point
  for (int k = 0; k <= N; ++k) {
    cur[k].x = prob.x0;
    if (k < N) cur[k].u = prob.cost[k].u_ref;
    cur[k].lam.setZero();
    cur[k].mu.setZero();
  }
  // keep inputs inside their bounds
  for (int k = 0; k < N; ++k) cur[k].u = cur[k].u.cwiseMax(prob.u_lb[k]).cwiseMin(prob.u_ub[k]);
}

// x_k <- x_{k+1}, u_k <- u_{k+1}, lam_k <- lam_{k+1} (the last stage's repeated). Equality
// multipliers, slacks and inequality multipliers move from k+1 to k only where stage k+1 has
// the same row (same equality / general inequality count; the same bound), using the sizes of
// the last solve; the other rows, and all of stage N-1 (the terminal stage's constraints are
// unrelated), are re-initialised as in a cold start by the next solve()/prepare().
// Stage k + 1's curvature becomes stage k's (k < N - 1), as shift() moves the iterate.
void RiccatiIpmSolver::Impl::shiftCurvature() {
  for (int k = 0; k + 1 < N; ++k) {
    std::swap(wk[k].curv, wk[k + 1].curv);
    std::swap(wk[k].curv_valid, wk[k + 1].curv_valid);
  }
  wk[N - 1].curv_valid = false;
  curv_shifted = true;
}

void RiccatiIpmSolver::Impl::shift() {
  shiftCurvature();
  for (int k = 0; k < N; ++k) {
    StageVars& a = cur[k];
    const StageVars& b = cur[k + 1];
    StageWork& wa = wk[k];
    const StageWork& wb = wk[k + 1];
    a.x = b.x;
    a.lam = b.lam;
    a.mu.setZero();  // as coldStart()
    std::fill(wa.cold_row.begin(), wa.cold_row.end(), 1);
    if (k + 1 == N) continue;
    a.u = b.u;
    if (wa.nc == wb.nc) a.mu.head(wa.nc) = b.mu.head(wb.nc);
    if (wa.ng == wb.ng) {
      a.s.head(wa.ng) = b.s.head(wb.ng);
      a.z.head(wa.ng) = b.z.head(wb.ng);
      std::copy(wb.cold_row.begin(), wb.cold_row.begin() + wb.ng, wa.cold_row.begin());
    }
    // bound rows are sorted by (index, lower before upper) at every stage: merge
    auto key = [](const StageWork& w, int j) {
      return 2 * w.bound_index[j] + (w.bound_sign[j] > 0 ? 1 : 0);
    };
    for (int ja = 0, jb = 0; ja < wa.nb; ++ja) {
      while (jb < wb.nb && key(wb, jb) < key(wa, ja)) ++jb;
      if (jb == wb.nb) break;
      if (key(wb, jb) != key(wa, ja)) continue;
      a.s[wa.ng + ja] = b.s[wb.ng + jb];
      a.z[wa.ng + ja] = b.z[wb.ng + jb];
      wa.cold_row[wa.ng + ja] = wb.cold_row[wb.ng + jb];
    }
  }
  prepared = false;
}

void RiccatiIpmSolver::Impl::setInitialGuess(const OcpSolution& g) {
  curv_shifted = false;  // unless shiftCurvature() follows
  if (static_cast<int>(g.x.size()) != N + 1 || static_cast<int>(g.u.size()) != N) return;
  for (int k = 0; k <= N; ++k)
    if (g.x[k].size() != nx || !g.x[k].allFinite()) return;
  for (int k = 0; k < N; ++k)
    if (g.u[k].size() != nu || !g.u[k].allFinite()) return;
  for (int k = 0; k <= N; ++k) {
    cur[k].x = g.x[k];
    if (k < N) cur[k].u = g.u[k];
  }
  have_guess = true;
  have_duals = false;
  bool duals = static_cast<int>(g.lam.size()) == N + 1 && static_cast<int>(g.mu.size()) == N + 1 &&
               static_cast<int>(g.z.size()) == N + 1;
  if (duals) {
    setup(false);
    for (int k = 0; k <= N && duals; ++k)
      duals = g.lam[k].size() == nx && g.mu[k].size() == cur[k].mu.size() &&
              g.z[k].size() == wk[k].ng_max;
    if (duals) {
      for (int k = 0; k <= N; ++k) {
        StageWork& w = wk[k];
        cur[k].lam = g.lam[k];
        cur[k].mu = g.mu[k];
        cur[k].z.head(w.ng) = g.z[k].head(w.ng);
        for (int j = 0; j < w.nb; ++j) {
          const int idx = w.bound_index[j];
          const bool up = w.bound_sign[j] > 0;
          double zj = 0.0;
          if (idx < w.nu && static_cast<int>(g.z_u_lb.size()) == N)
            zj = (up ? g.z_u_ub[k] : g.z_u_lb[k])[idx];
          else if (idx >= w.nu && static_cast<int>(g.z_x_lb.size()) == N + 1)
            zj = (up ? g.z_x_ub[k] : g.z_x_lb[k])[idx - w.nu];
          cur[k].z[w.ng + j] = zj;
        }
      }
      for (int k = 0; k <= N; ++k) std::fill(wk[k].cold_row.begin(), wk[k].cold_row.end(), 0);
      have_duals = true;
    }
  }
}

void RiccatiIpmSolver::Impl::writeSolution() {
  for (int k = 0; k <= N; ++k) {
    const StageWork& w = wk[k];
    const StageVars& v = cur[k];
    sol.x[k] = v.x;
    sol.lam[k] = v.lam;
    sol.mu[k].setZero();
    sol.mu[k].head(w.nc) = v.mu.head(w.nc);
    sol.z[k].setZero();
    sol.z[k].head(w.ng) = v.z.head(w.ng);
    sol.z_x_lb[k].setZero();
    sol.z_x_ub[k].setZero();
    if (k < N) {
      sol.u[k] = v.u;
      sol.z_u_lb[k].setZero();
      sol.z_u_ub[k].setZero();
    }
    for (int j = 0; j < w.nb; ++j) {
      const int idx = w.bound_index[j];
      const double zj = v.z[w.ng + j];
      if (idx < w.nu)
        (w.bound_sign[j] > 0 ? sol.z_u_ub[k] : sol.z_u_lb[k])[idx] = zj;
      else
        (w.bound_sign[j] > 0 ? sol.z_x_ub[k] : sol.z_x_lb[k])[idx - w.nu] = zj;
    }
  }
}

}  // namespace pedi::ocp
