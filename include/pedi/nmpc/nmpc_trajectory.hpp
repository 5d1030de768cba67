#pragma once
// A time-indexed reference for the NMPC (a motion plan lifted to the TRB / TRBO-1D model):
// knot states x_k at times t_k, and per interval [t_k, t_k+1] an input and a stage mode.
// sample() puts it onto the NMPC's stages t + j dt: states linearly interpolated between knots,
// input and mode of the interval that contains the stage time; before the first knot the first
// values, after the last knot the last state at rest with the last interval's input and mode.
#include <Eigen/Core>
#include <vector>

#include "pedi/nmpc/contact_schedule.hpp"
#include "pedi/nmpc/nmpc.hpp"

namespace pedi {

struct NmpcTrajectory {
  std::vector<double> t;           ///< knot times, increasing, K+1 [s]
  std::vector<Eigen::VectorXd> x;  ///< K+1 states (TRB 28 or TRBO-1D 30)
  std::vector<Eigen::VectorXd> u;  ///< K inputs
  std::vector<StageMode> modes;    ///< K stage modes

  int numIntervals() const { return static_cast<int>(u.size()); }
  bool empty() const { return u.empty(); }
  double startTime() const { return t.empty() ? 0.0 : t.front(); }
  double endTime() const { return t.empty() ? 0.0 : t.back(); }

  /// Empty when sizes, times and values are consistent for states of size nx and inputs of
  /// size nu, else the reason.
  const char* check(int nx, int nu) const;

  /// Fills ref.x[j], ref.u[j], schedule[j] for the stages t0 + j dt (sizes of
  /// Nmpc::makeReference()). No allocation. Returns false, leaving them untouched, when the
  /// trajectory is empty or the sizes disagree.
  bool sample(double t0, double dt, NmpcReference& ref, ContactSchedule& schedule) const;
};

}  // namespace pedi
