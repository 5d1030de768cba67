#include "pedi/control/stand_up.hpp"

#include <algorithm>
#include <cmath>

#include "common/config_checks.hpp"
#include "pedi/rbd/algorithms.hpp"

namespace pedi {

void StandUpConfig::validate() const {
  auto require = [](bool ok, const char* what) { detail::require(ok, "StandUpConfig", what); };
  require(detail::isNonNegative(hold_s), "hold_s must be >= 0");
  require(detail::isPositive(rise_s), "rise_s must be positive");
  require(detail::isPositive(-min_offset_m), "min_offset_m must be negative");
}

const char* toString(StandUpPhase phase) {
  switch (phase) {
    case StandUpPhase::NotStarted:
      return "NotStarted";
    case StandUpPhase::Hold:
      return "Hold";
    case StandUpPhase::Rise:
      return "Rise";
    case StandUpPhase::Standing:
      return "Standing";
  }
  return "unknown";
}

StandUp::StandUp(const StandUpConfig& config) : cfg_((config.validate(), config)) {}

bool StandUp::start(double t0_s, double offset_m) {
  started_ = std::isfinite(t0_s);
  t0_s_ = started_ ? t0_s : 0.0;
  if (!std::isfinite(offset_m)) {
    offset_m_ = 0.0;
    return false;
  }
  offset_m_ = std::clamp(offset_m, cfg_.min_offset_m, 0.0);
  return started_ && offset_m_ == offset_m;
}

StandUpPhase StandUp::phase(double t_s) const {
  if (!started_) return StandUpPhase::NotStarted;
  const double tau = t_s - t0_s_;
  if (tau < cfg_.hold_s) return StandUpPhase::Hold;
  if (tau < cfg_.hold_s + cfg_.rise_s) return StandUpPhase::Rise;
  return StandUpPhase::Standing;
}

double StandUp::heightOffset(double t_s) const {
  if (!started_ || !std::isfinite(t_s)) return started_ ? offset_m_ : 0.0;
  const double s = std::clamp((t_s - t0_s_ - cfg_.hold_s) / cfg_.rise_s, 0.0, 1.0);
  return offset_m_ * (1.0 - s);
}

double crouchHeightOffset(const rbd::RobotModel& robot, const Eigen::VectorXd& q,
                          const std::string& wheel_frame) {
  const int frame = robot.frameId(wheel_frame);
  rbd::RobotData data(robot);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(robot.nv());
  auto height = [&](const Eigen::VectorXd& qq) {
    rbd::forwardKinematics(robot, data, qq, v0);
    return qq[2] - rbd::framePlacement(robot, data, frame).p.z();
  };
  Eigen::VectorXd q_stand = robot.neutralConfiguration();
  q_stand.head<7>() = q.head<7>();
  return height(q) - height(q_stand);
}

}  // namespace pedi
