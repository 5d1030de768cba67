#include "pedi/hw/tron1/safety_guard.hpp"

#include <algorithm>
#include <cmath>

namespace pedi::hw::tron1 {
namespace {

bool finite(const MotorArray& a) {
  for (float x : a)
    if (!std::isfinite(x)) return false;
  return true;
}
template <int N>
bool finite(const float (&a)[N]) {
  for (float x : a)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

const char* toString(SafetyCause cause) {
  switch (cause) {
    case SafetyCause::None:
      return "None";
    case SafetyCause::StaleState:
      return "StaleState";
    case SafetyCause::NonFiniteState:
      return "NonFiniteState";
    case SafetyCause::OutOfRangeState:
      return "OutOfRangeState";
    case SafetyCause::NonFiniteCommand:
      return "NonFiniteCommand";
    case SafetyCause::TorqueClamp:
      return "TorqueClamp";
    case SafetyCause::VelocityGuard:
      return "VelocityGuard";
    case SafetyCause::JointLimitGuard:
      return "JointLimitGuard";
    case SafetyCause::GainClamp:
      return "GainClamp";
    case SafetyCause::Count:
      break;
  }
  return "?";
}

SafetyGuard::SafetyGuard(const rbd::RobotModel& robot, const JointMap& map,
                         const SafetyConfig& config)
    : cfg_(config) {
  cfg_.validate();
  const Eigen::VectorXd lo = robot.lowerPositionLimits(), hi = robot.upperPositionLimits(),
                        vel = robot.velocityLimits(), eff = robot.effortLimits();
  for (int i = 0; i < kNumMotors; ++i) {
    const int j = map.modelIndex(i);
    // model = sign * SDK: a negative sign swaps and negates the position limits.
    lower_[i] = static_cast<float>(map.sign(i) > 0 ? lo[j] : -hi[j]);
    upper_[i] = static_cast<float>(map.sign(i) > 0 ? hi[j] : -lo[j]);
    velocity_[i] = static_cast<float>(vel[j]);
    effort_[i] = static_cast<float>(eff[j]);
  }
}

void SafetyGuard::rearm() noexcept {
  damping_ = false;
  trip_cause_ = SafetyCause::None;
  started_ = false;
  stale_state_ = stale_imu_ = 0;
  scale_ = 0.0;
}

void SafetyGuard::fire(SafetyCause cause) noexcept {
  const int k = static_cast<int>(cause);
  if (!fired_[k]) ++counts_[k];
  fired_[k] = true;
  last_cause_ = cause;
}

SafetyCause SafetyGuard::checkState(const RobotState& s, const ImuData& imu) noexcept {
  // Stamps.
  if (!started_) {
    started_ = true;
    start_stamp_ = s.stamp;
    last_state_stamp_ = s.stamp;
    last_imu_stamp_ = imu.stamp;
    stale_state_ = stale_imu_ = 0;
  } else {
    if (s.stamp > last_state_stamp_) {
      last_state_stamp_ = s.stamp;
      stale_state_ = 0;
    } else {
      ++stale_state_;
    }
    if (imu.stamp > last_imu_stamp_) {
      last_imu_stamp_ = imu.stamp;
      stale_imu_ = 0;
    } else {
      ++stale_imu_;
    }
  }
  if (!finite(s.q) || !finite(s.dq) || !finite(s.tau) || !finite(imu.quat) || !finite(imu.gyro) ||
      !finite(imu.acc))
    return SafetyCause::NonFiniteState;
  if (stale_state_ > cfg_.max_stale_cycles ||
      (cfg_.check_imu_stamp && stale_imu_ > cfg_.max_stale_cycles))
    return SafetyCause::StaleState;
  for (int i = 0; i < kNumMotors; ++i) {
    const double tol = cfg_.position_tolerance_rad;
    if (s.q[i] < lower_[i] - tol || s.q[i] > upper_[i] + tol ||
        std::abs(s.dq[i]) > cfg_.velocity_trip_factor * velocity_[i] ||
        std::abs(s.tau[i]) > cfg_.torque_trip_factor * effort_[i])
      return SafetyCause::OutOfRangeState;
  }
  double qn = 0.0;
  for (float x : imu.quat) qn += static_cast<double>(x) * x;
  if (std::abs(std::sqrt(qn) - 1.0) > cfg_.imu_quat_norm_tol) return SafetyCause::OutOfRangeState;
  double an = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(imu.gyro[k]) > cfg_.max_gyro_radps) return SafetyCause::OutOfRangeState;
    an += static_cast<double>(imu.acc[k]) * imu.acc[k];
  }
  if (std::sqrt(an) > cfg_.max_acc_mps2) return SafetyCause::OutOfRangeState;
  return SafetyCause::None;
}

void SafetyGuard::dampingCommand(const RobotState& state, RobotCmd& cmd) const noexcept {
  cmd.mode.fill(static_cast<std::uint8_t>(MotorMode::TorquePositionHybrid));
  for (int i = 0; i < kNumMotors; ++i) {
    cmd.q[i] = std::isfinite(state.q[i]) ? state.q[i] : 0.0f;
    cmd.dq[i] = 0.0f;
    cmd.tau[i] = 0.0f;
    cmd.Kp[i] = 0.0f;
    cmd.Kd[i] = static_cast<float>(cfg_.damping_kd);
  }
}

SafetyStatus SafetyGuard::apply(const RobotState& s, const ImuData& imu, RobotCmd& cmd) noexcept {
  fired_.fill(false);
  SafetyCause bad = checkState(s, imu);
  if (bad == SafetyCause::None &&
      !(finite(cmd.q) && finite(cmd.dq) && finite(cmd.tau) && finite(cmd.Kp) && finite(cmd.Kd)))
    bad = SafetyCause::NonFiniteCommand;
  if (!damping_ && bad != SafetyCause::None) {
    fire(bad);
    damping_ = true;
    trip_cause_ = bad;
  }
  if (damping_) {
    dampingCommand(s, cmd);
    scale_ = 0.0;
    return SafetyStatus::Damping;
  }

  for (int i = 0; i < kNumMotors; ++i) {
    cmd.mode[i] = static_cast<std::uint8_t>(MotorMode::TorquePositionHybrid);
    // Gains.
    const float kp = std::clamp(cmd.Kp[i], 0.0f, static_cast<float>(cfg_.max_kp));
    const float kd = std::clamp(cmd.Kd[i], 0.0f, static_cast<float>(cfg_.max_kd));
    if (kp != cmd.Kp[i] || kd != cmd.Kd[i]) fire(SafetyCause::GainClamp);
    cmd.Kp[i] = kp;
    cmd.Kd[i] = kd;
    // Targets.
    const float lo = lower_[i], hi = upper_[i];
    const float q_des = std::clamp(cmd.q[i], lo, hi);  // +-inf limits leave it as it is
    if (q_des != cmd.q[i]) fire(SafetyCause::JointLimitGuard);
    cmd.q[i] = q_des;
    const float vmax = static_cast<float>(cfg_.velocity_scale) * velocity_[i];
    const float dq_des = std::clamp(cmd.dq[i], -vmax, vmax);
    if (dq_des != cmd.dq[i]) fire(SafetyCause::VelocityGuard);
    cmd.dq[i] = dq_des;
    // Velocity guard: no feed-forward torque that accelerates an over-speed joint further.
    float tau = cmd.tau[i];
    if (std::abs(s.dq[i]) > vmax && tau * s.dq[i] > 0.0f) {
      tau = 0.0f;
      fire(SafetyCause::VelocityGuard);
    }
    // Joint-limit guard.
    const float m = static_cast<float>(cfg_.limit_margin_rad);
    const float k = static_cast<float>(cfg_.limit_spring_kp);
    if (std::isfinite(lo) && s.q[i] < lo + m) {
      if (tau < 0.0f) tau = 0.0f;
      tau += k * (lo + m - s.q[i]);
      fire(SafetyCause::JointLimitGuard);
    } else if (std::isfinite(hi) && s.q[i] > hi - m) {
      if (tau > 0.0f) tau = 0.0f;
      tau -= k * (s.q[i] - (hi - m));
      fire(SafetyCause::JointLimitGuard);
    }
    // Effort clamp.
    const float tmax = static_cast<float>(cfg_.effort_scale) * effort_[i];
    const float tc = std::clamp(tau, -tmax, tmax);
    if (tc != tau) fire(SafetyCause::TorqueClamp);
    cmd.tau[i] = tc;
  }

  // Soft start.
  scale_ = 1.0;
  if (cfg_.soft_start_s > 0.0) {
    const double t =
        s.stamp > start_stamp_ ? static_cast<double>(s.stamp - start_stamp_) * 1e-9 : 0.0;
    scale_ = std::clamp(t / cfg_.soft_start_s, 0.0, 1.0);
  }
  if (scale_ < 1.0) {
    const float f = static_cast<float>(scale_);
    for (int i = 0; i < kNumMotors; ++i) {
      cmd.tau[i] *= f;
      cmd.Kp[i] *= f;
      cmd.Kd[i] *= f;
    }
  }

  for (int c = 0; c < kNumSafetyCauses; ++c)
    if (fired_[c]) return SafetyStatus::Limited;
  return SafetyStatus::Pass;
}

}  // namespace pedi::hw::tron1
