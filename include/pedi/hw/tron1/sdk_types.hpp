#pragma once
// Plain mirrors of the limxsdk-lowlevel messages of Tron1 (docs/tron1.md sec. 7, docs/hardware.md),
// with fixed arrays of the 8 motors instead of the SDK's std::vector members, so that a control
// tick can fill them without allocating. Field order, element types and units follow the SDK's
// `datatypes.h`; the motor names (SDK `motor_names`) are the constant kMotorNames.
//
//   pedi::hw::tron1::RobotState state;   // copied from limxsdk::RobotState (SDK order)
//   pedi::hw::tron1::ImuData imu;        // copied from limxsdk::ImuData (quat w, x, y, z)
//   pedi::hw::tron1::RobotCmd cmd;       // copied into limxsdk::RobotCmd
#include <array>
#include <cstdint>

namespace pedi::hw::tron1 {

/// Motors of the wheel-foot Tron1 (WF): two legs of abad, hip, knee, wheel.
inline constexpr int kNumMotors = 8;

/// SDK motor order: 0 abad_L, 1 hip_L, 2 knee_L, 3 wheel_L, 4 abad_R, 5 hip_R, 6 knee_R,
/// 7 wheel_R (SDK pointfoot.h), named as the URDF joints.
inline constexpr std::array<const char*, kNumMotors> kMotorNames{
    "abad_L_Joint", "hip_L_Joint", "knee_L_Joint", "wheel_L_Joint",
    "abad_R_Joint", "hip_R_Joint", "knee_R_Joint", "wheel_R_Joint"};

/// RobotCmd.mode per motor (documented in the newer SDK's datatypes.h).
enum class MotorMode : std::uint8_t {
  TorquePositionHybrid = 0,  ///< tau = Kp (q - q_m) + Kd (dq - dq_m) + tau_ff (what Tron1 uses)
  Velocity = 1,
  Position = 2,
  Torque = 3,
};

using MotorArray = std::array<float, kNumMotors>;

/// limxsdk::ImuData: {stamp, acc[3], gyro[3], quat[4]}.
struct ImuData {
  std::uint64_t stamp = 0;                   ///< [ns]
  float acc[3] = {0.0f, 0.0f, 0.0f};         ///< specific force, IMU frame [m/s^2]
  float gyro[3] = {0.0f, 0.0f, 0.0f};        ///< angular velocity, IMU frame [rad/s]
  float quat[4] = {1.0f, 0.0f, 0.0f, 0.0f};  ///< W <- IMU, (w, x, y, z)
};

/// limxsdk::RobotState: {stamp, tau, q, dq, motor_names}, SDK motor order.
struct RobotState {
  std::uint64_t stamp = 0;  ///< [ns]
  MotorArray tau{};         ///< estimated output torque [N m]
  MotorArray q{};           ///< [rad]
  MotorArray dq{};          ///< [rad/s]
};

/// limxsdk::RobotCmd: {stamp, mode, q, dq, tau, Kp, Kd, motor_names}, SDK motor order. The
/// drive applies tau = Kp (q - q_m) + Kd (dq - dq_m) + tau, clamped to the motor range.
struct RobotCmd {
  std::uint64_t stamp = 0;                      ///< [ns]
  std::array<std::uint8_t, kNumMotors> mode{};  ///< MotorMode values
  MotorArray q{};                               ///< desired angle [rad]
  MotorArray dq{};                              ///< desired velocity [rad/s]
  MotorArray tau{};                             ///< feed-forward torque [N m]
  MotorArray Kp{};                              ///< [N m/rad]
  MotorArray Kd{};                              ///< [N m s/rad]
};

}  // namespace pedi::hw::tron1
