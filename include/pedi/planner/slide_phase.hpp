#pragma once
// One phase of a sliding task's pre-defined schedule (paper Sec. V-A, eq. 20): the object-ground
// contact sticks or slides in a fixed direction, the pedipulating wheel presses on the object or
// not. Shared by the scooting (sagittal) and lateral-slide (frontal) planners.
#include <string>
#include <vector>

namespace pedi {

/// `intervals` equal intervals of duration `duration_s / intervals`, with the object sticking
/// (`slip == false`) or sliding in direction `slip_direction`.
struct SlidePhase {
  double duration_s = 0.0;
  int intervals = 0;
  bool slip = false;       ///< s_k: the object-ground contact slides during this phase
  int slip_direction = 1;  ///< d in {+1, -1}: f_o = -d mu_o N, d sdot_o >= 0 while sliding
  bool on_object = true;   ///< the pedipulating wheel presses on the object; else lambda = 0
};

/// The phases expanded to one entry per interval.
struct IntervalSchedule {
  std::vector<double> dt_s;
  std::vector<bool> slip, on_object;
  std::vector<int> slip_direction;  ///< +1 / -1
  std::vector<int> phase;           ///< index of the interval's phase
};
IntervalSchedule expandPhases(const std::vector<SlidePhase>& phases);

/// Sum of the phases' interval counts.
int numIntervals(const std::vector<SlidePhase>& phases);
/// Sum of the phases' durations [s].
double duration(const std::vector<SlidePhase>& phases);
/// Empty when every phase is well formed (positive finite duration, >= 1 interval, d = +-1),
/// else the reason naming the phase.
std::string validatePhases(const std::vector<SlidePhase>& phases);

/// A certificate of infeasibility that needs no solve: a slip phase entered from rest needs the
/// wheel to push with |lambda_t| > mu_o (lambda_n + m_o g) inside its friction cone
/// |lambda_t| <= mu_wo lambda_n, so (mu_wo - mu_o) lambda_n >= mu_o m_o g at some
/// lambda_n <= lambda_n_max; a slip phase without the wheel on the object cannot start either.
/// Empty when no phase fails that test, else the reason. `object_at_rest`: the object's initial
/// velocity is zero.
std::string slipStartInfeasibility(const std::vector<SlidePhase>& phases, bool object_at_rest,
                                   double mu_wheel_object, double mu_object_ground,
                                   double lambda_n_max, double object_weight_N);

}  // namespace pedi
