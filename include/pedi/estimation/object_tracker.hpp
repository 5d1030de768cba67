#pragma once
// The slid object's 1-D state along its slide axis from a stream of position samples (the
// paper's motion capture, 250 Hz): an alpha-beta filter. Once settled it follows a constant
// velocity without lag (zero steady-state error on a ramp) and smooths the samples' noise.
//
//   pedi::ObjectTracker tracker({/*axis_W=*/Eigen::Vector3d::UnitX()});
//   tracker.update(t, p_object_W);                    // every sample, no allocation
//   if (tracker.valid()) use(tracker.position(), tracker.velocity());
#include <Eigen/Core>

namespace pedi {

struct ObjectTrackerConfig {
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitY();  ///< slide axis e_o (unit, horizontal)
  /// Gains of the correction by the residual r: s += alpha r, sdot += beta r / dt. Stable for
  /// 0 < alpha <= 1, 0 < beta < 2, 4 - 2 alpha - beta > 0; alpha = beta = 1 is the raw
  /// finite difference.
  double alpha = 0.5, beta = 0.1;
  double max_gap_s = 0.1;  ///< a longer gap between samples restarts the filter at the sample
};

class ObjectTracker {
 public:
  /// Throws std::invalid_argument for a non-unit axis or gains outside the stable region.
  explicit ObjectTracker(const ObjectTrackerConfig& config = {});

  /// One sample at time t. Returns false (sample ignored) when it is not finite or not later
  /// than the previous one.
  bool update(double t_s, const Eigen::Vector3d& p_W);
  void reset() { samples_ = 0; }

  /// At least two samples since the (re)start: position and velocity are both estimated.
  bool valid() const { return samples_ >= 2; }
  double position() const { return s_m_; }   ///< s_o = e_o . p_o [m]
  double velocity() const { return sdot_; }  ///< sdot_o [m/s]
  double time() const { return t_s_; }       ///< of the last accepted sample
  const ObjectTrackerConfig& config() const { return cfg_; }

 private:
  ObjectTrackerConfig cfg_;
  double s_m_ = 0.0, sdot_ = 0.0, t_s_ = 0.0;
  int samples_ = 0;
};

}  // namespace pedi
