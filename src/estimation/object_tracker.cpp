#include "pedi/estimation/object_tracker.hpp"

#include <cmath>
#include <stdexcept>

namespace pedi {

ObjectTracker::ObjectTracker(const ObjectTrackerConfig& config) : cfg_(config) {
  if (!cfg_.axis_W.allFinite() || std::abs(cfg_.axis_W.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("ObjectTracker: axis_W must be a unit vector");
  const double a = cfg_.alpha, b = cfg_.beta;
  if (!(a > 0.0 && a <= 1.0 && b > 0.0 && b < 2.0 && 4.0 - 2.0 * a - b > 0.0))
    throw std::invalid_argument("ObjectTracker: alpha, beta outside the stable region");
  if (!(cfg_.max_gap_s > 0.0))
    throw std::invalid_argument("ObjectTracker: max_gap_s must be positive");
}

bool ObjectTracker::update(double t_s, const Eigen::Vector3d& p_W) {
  if (!std::isfinite(t_s) || !p_W.allFinite()) return false;
  if (samples_ > 0 && !(t_s > t_s_)) return false;
  const double z = cfg_.axis_W.dot(p_W);
  const double dt = t_s - t_s_;
  if (samples_ == 0 || dt > cfg_.max_gap_s) {
    s_m_ = z;
    sdot_ = 0.0;
    samples_ = 1;
  } else if (samples_ == 1) {
    // The second sample: a finite difference starts the velocity.
    sdot_ = (z - s_m_) / dt;
    s_m_ = z;
    samples_ = 2;
  } else {
    const double predicted = s_m_ + dt * sdot_;
    const double r = z - predicted;
    s_m_ = predicted + cfg_.alpha * r;
    sdot_ += cfg_.beta * r / dt;
  }
  t_s_ = t_s;
  return true;
}

}  // namespace pedi
