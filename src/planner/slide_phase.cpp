// Phase schedule helpers (see pedi/planner/slide_phase.hpp).
#include "pedi/planner/slide_phase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pedi {

IntervalSchedule expandPhases(const std::vector<SlidePhase>& phases) {
  IntervalSchedule s;
  for (size_t p = 0; p < phases.size(); ++p) {
    const SlidePhase& ph = phases[p];
    for (int i = 0; i < ph.intervals; ++i) {
      s.dt_s.push_back(ph.duration_s / ph.intervals);
      s.slip.push_back(ph.slip);
      s.on_object.push_back(ph.on_object);
      s.slip_direction.push_back(ph.slip_direction >= 0 ? 1 : -1);
      s.phase.push_back(static_cast<int>(p));
    }
  }
  return s;
}

int numIntervals(const std::vector<SlidePhase>& phases) {
  int n = 0;
  for (const SlidePhase& p : phases) n += p.intervals;
  return n;
}

double duration(const std::vector<SlidePhase>& phases) {
  double t = 0.0;
  for (const SlidePhase& p : phases) t += p.duration_s;
  return t;
}

std::string validatePhases(const std::vector<SlidePhase>& phases) {
  if (phases.empty()) return "no phases";
  for (size_t i = 0; i < phases.size(); ++i) {
    const SlidePhase& ph = phases[i];
    if (!std::isfinite(ph.duration_s) || ph.duration_s <= 0.0)
      return "phase " + std::to_string(i) + ": duration must be positive and finite";
    if (ph.intervals < 1) return "phase " + std::to_string(i) + ": needs at least one interval";
    if (ph.slip_direction != 1 && ph.slip_direction != -1)
      return "phase " + std::to_string(i) + ": slip_direction must be +1 or -1";
  }
  if (numIntervals(phases) > 100000) return "too many intervals";
  return {};
}

std::string slipStartInfeasibility(const std::vector<SlidePhase>& phases, bool object_at_rest,
                                   double mu_wheel_object, double mu_object_ground,
                                   double lambda_n_max, double object_weight_N) {
  const double need = mu_object_ground * object_weight_N;
  const double can = (mu_wheel_object - mu_object_ground) * lambda_n_max;
  bool from_rest = object_at_rest;
  for (const SlidePhase& ph : phases) {
    if (ph.slip && from_rest && (!ph.on_object || can < need)) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "infeasible task: the object cannot start sliding: it needs (mu_wo - mu_o) "
                    "lambda_z >= mu_o m_o g = %.1f N, the limits allow at most %.1f N",
                    need, ph.on_object ? std::max(0.0, can) : 0.0);
      return buf;
    }
    from_rest = !ph.slip;
  }
  return {};
}

}  // namespace pedi
