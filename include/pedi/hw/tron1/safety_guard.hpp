#pragma once
// The last stage before a RobotCmd goes to the robot (docs/hardware.md): clamps, a joint-limit
// guard, a soft start and a watchdog that switches to damping.
//
//   pedi::hw::tron1::SafetyGuard guard(robot, map);          // SafetyConfig{} defaults
//   // every tick, with the state and IMU the command was computed from:
//   guard.apply(state, imu, cmd);                             // cmd is edited in place
//   if (guard.damping()) { ... guard.tripCause() says why; guard.rearm() when it is safe ... }
//
// Per tick, in this order:
//   1. watchdog: a state (or IMU) stamp that has not advanced for more than max_stale_cycles
//      ticks, a non-finite or out-of-range state / IMU value, or a non-finite command, latches
//      damping (Kp 0, Kd damping_kd, tau 0 on every motor) until rearm();
//   2. Kp, Kd clamped to [0, max]; q targets to the position limits, dq targets to the velocity
//      limits;
//   3. velocity guard: above the velocity limit, feed-forward torque that accelerates further is
//      cut;
//   4. joint-limit guard: in the zone limit_margin_rad inside a position limit, feed-forward
//      torque towards the limit is cut and a spring limit_spring_kp * depth pushes back;
//   5. feed-forward torque clamped to the effort limit;
//   6. soft start: tau, Kp, Kd scaled by min(1, (stamp - first stamp) / soft_start_s).
// Each rule that changes the command counts one event of its cause for the tick.
//
// apply() neither allocates nor throws.
#include <array>
#include <cstdint>

#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/hw/tron1/safety_config.hpp"
#include "pedi/hw/tron1/sdk_types.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi::hw::tron1 {

enum class SafetyCause : std::uint8_t {
  None = 0,
  // latch damping
  StaleState,        ///< state or IMU stamp not advancing
  NonFiniteState,    ///< NaN / inf in the state or IMU
  OutOfRangeState,   ///< a reading beyond the SafetyConfig bounds
  NonFiniteCommand,  ///< NaN / inf in the command
  // edit the command, no latch
  TorqueClamp,
  VelocityGuard,    ///< dq target clamped, or torque cut above the velocity limit
  JointLimitGuard,  ///< q target clamped, or torque cut / spring in the guard zone
  GainClamp,
  Count,
};
inline constexpr int kNumSafetyCauses = static_cast<int>(SafetyCause::Count);
const char* toString(SafetyCause cause);
/// True for the causes that latch damping.
constexpr bool latchesDamping(SafetyCause c) {
  return c == SafetyCause::StaleState || c == SafetyCause::NonFiniteState ||
         c == SafetyCause::OutOfRangeState || c == SafetyCause::NonFiniteCommand;
}

enum class SafetyStatus : std::uint8_t {
  Pass,     ///< the command went through unchanged (but for the soft-start scale)
  Limited,  ///< a clamp or guard edited it
  Damping,  ///< the damping command replaced it
};

class SafetyGuard {
 public:
  /// Limits from the robot's URDF (joints() order), mapped to SDK order through `map`. Throws
  /// std::invalid_argument for an invalid configuration.
  SafetyGuard(const rbd::RobotModel& robot, const JointMap& map, const SafetyConfig& config = {});

  /// One tick: checks state and IMU, then edits cmd in place (SDK order). No allocation, no
  /// exceptions.
  SafetyStatus apply(const RobotState& state, const ImuData& imu, RobotCmd& cmd) noexcept;

  /// Leaves damping; the soft start and the stale counters start again at the next apply().
  /// Counters are kept.
  void rearm() noexcept;

  bool damping() const { return damping_; }
  /// The cause that latched damping (None while not damping).
  SafetyCause tripCause() const { return trip_cause_; }
  /// The last cause of any kind seen (None before the first).
  SafetyCause lastCause() const { return last_cause_; }
  /// Ticks on which `cause` fired, since construction.
  long count(SafetyCause cause) const { return counts_[static_cast<int>(cause)]; }
  /// The soft-start scale of the last apply().
  double softStartScale() const { return scale_; }
  const SafetyConfig& config() const { return cfg_; }

  /// Limits in SDK order (model limits mapped through the signs).
  const MotorArray& lowerLimits() const { return lower_; }
  const MotorArray& upperLimits() const { return upper_; }
  const MotorArray& effortLimits() const { return effort_; }
  const MotorArray& velocityLimits() const { return velocity_; }

  /// Fills cmd with the damping command (Kp 0, Kd damping_kd, tau 0, q = the state's q where
  /// finite, dq 0), stamp kept.
  void dampingCommand(const RobotState& state, RobotCmd& cmd) const noexcept;

 private:
  SafetyCause checkState(const RobotState& state, const ImuData& imu) noexcept;
  void fire(SafetyCause cause) noexcept;

  SafetyConfig cfg_;
  MotorArray lower_{}, upper_{}, effort_{}, velocity_{};
  std::array<long, kNumSafetyCauses> counts_{};
  std::array<bool, kNumSafetyCauses> fired_{};  ///< this tick
  bool damping_ = false;
  SafetyCause trip_cause_ = SafetyCause::None, last_cause_ = SafetyCause::None;
  bool started_ = false;  ///< a first stamp has been seen since construction / rearm()
  std::uint64_t start_stamp_ = 0, last_state_stamp_ = 0, last_imu_stamp_ = 0;
  int stale_state_ = 0, stale_imu_ = 0;
  double scale_ = 0.0;
};

}  // namespace pedi::hw::tron1
