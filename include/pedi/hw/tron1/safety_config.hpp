#pragma once
// Settings of the Tron1 safety layer (safety_guard.hpp, docs/hardware.md).
#include <cstdint>

namespace pedi::hw::tron1 {

struct SafetyConfig {
  // ---- clamps (limits from the URDF: RobotModel::effortLimits() / velocityLimits()) -----------
  /// Fraction of the URDF effort limit the feed-forward torque is clamped to.
  double effort_scale = 1.0;
  /// Fraction of the URDF velocity limit: dq targets are clamped to it, and above it a
  /// feed-forward torque that accelerates the joint further is cut.
  double velocity_scale = 1.0;
  /// Kp and Kd are clamped to [0, max_kp] and [0, max_kd].
  double max_kp = 200.0;  ///< [N m/rad]
  double max_kd = 10.0;   ///< [N m s/rad]

  // ---- joint-limit guard (joints with finite position limits) ----------------------------------
  /// Width of the guard zone inside each position limit [rad]. In it, a feed-forward torque that
  /// pushes towards the limit is cut and a spring pushes back; q targets are clamped to the
  /// limits themselves.
  double limit_margin_rad = 0.05;
  /// Stiffness of the spring back, on the depth into the guard zone [N m/rad].
  double limit_spring_kp = 200.0;

  // ---- soft start ------------------------------------------------------------------------------
  /// After construction and rearm(), tau_ff, Kp and Kd are scaled by a ramp from 0 to 1 over
  /// this time [s] of state stamps (0: no ramp).
  double soft_start_s = 1.0;

  // ---- watchdog: switches to damping (latched until rearm()) -----------------------------------
  /// Damping on every motor: Kp 0, this Kd, tau 0 (the deployment's stop command: Kd 1.0).
  double damping_kd = 1.0;  ///< [N m s/rad]
  /// A state (or IMU) stamp that has not advanced for more than this many consecutive ticks trips.
  int max_stale_cycles = 2;
  bool check_imu_stamp = true;  ///< also watch the IMU's stamp
  /// Out of range: a joint this far beyond its position limit [rad], faster than this many times
  /// its velocity limit, an output torque above this many times its effort limit, an IMU
  /// quaternion whose norm is off by more than imu_quat_norm_tol, a gyro or accelerometer
  /// reading above the bounds.
  double position_tolerance_rad = 0.2;
  double velocity_trip_factor = 1.5;
  double torque_trip_factor = 1.5;
  double imu_quat_norm_tol = 0.1;
  double max_gyro_radps = 35.0;
  double max_acc_mps2 = 150.0;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

}  // namespace pedi::hw::tron1
