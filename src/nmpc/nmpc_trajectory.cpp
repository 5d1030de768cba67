#include "pedi/nmpc/nmpc_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace pedi {

const char* NmpcTrajectory::check(int nx, int nu) const {
  const std::size_t K = u.size();
  if (K == 0) return "no intervals";
  if (t.size() != K + 1 || x.size() != K + 1 || modes.size() != K)
    return "t and x need K+1 entries, u and modes K";
  for (std::size_t k = 0; k <= K; ++k) {
    if (!std::isfinite(t[k]) || (k > 0 && !(t[k] > t[k - 1]))) return "times must increase";
    if (x[k].size() != nx || !x[k].allFinite()) return "a state has the wrong size or NaN/Inf";
  }
  for (std::size_t k = 0; k < K; ++k)
    if (u[k].size() != nu || !u[k].allFinite()) return "an input has the wrong size or NaN/Inf";
  return "";
}

bool NmpcTrajectory::sample(double t0, double dt, NmpcReference& ref,
                            ContactSchedule& schedule) const {
  const int K = numIntervals();
  const int N = static_cast<int>(ref.u.size());
  if (K == 0 || static_cast<int>(ref.x.size()) != N + 1 || schedule.size() != N) return false;
  const Eigen::Index nx = x[0].size(), nu = u[0].size();
  if (ref.x[0].size() != nx || ref.u.empty() || ref.u[0].size() != nu) return false;
  const Eigen::Index nq = nx / 2;
  for (int j = 0; j <= N; ++j) {
    const double tj = t0 + j * dt;
    // Interval k with t[k] <= tj < t[k+1], clamped to [0, K-1].
    const auto it = std::upper_bound(t.begin(), t.end(), tj);
    const int k = std::clamp(static_cast<int>(it - t.begin()) - 1, 0, K - 1);
    Eigen::VectorXd& xr = ref.x[j];
    if (tj >= t.back()) {
      xr = x[K];
      xr.tail(nq).setZero();
    } else if (tj <= t.front()) {
      xr = x[0];
    } else {
      const double a = (tj - t[k]) / (t[k + 1] - t[k]);
      xr = (1.0 - a) * x[k] + a * x[k + 1];
    }
    if (j < N) {
      ref.u[j] = u[k];
      schedule[j] = modes[k];
    }
  }
  return true;
}

}  // namespace pedi
