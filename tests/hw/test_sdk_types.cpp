// The mirror structs against the limxsdk-lowlevel messages of docs/tron1.md sec. 7 (the SDK is
// not available here): field order, count, element types and sizes.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "pedi/hw/tron1/sdk_types.hpp"

namespace pedi::hw::tron1 {
namespace {

template <class T>
constexpr bool plainMessage = std::is_standard_layout_v<T>&& std::is_trivially_copyable_v<T>;
static_assert(plainMessage<ImuData> && plainMessage<RobotState> && plainMessage<RobotCmd>);

// ImuData {uint64 stamp; float acc[3]; float gyro[3]; float quat[4]}: no vectors in the SDK's
// either, so the byte layout is the same.
static_assert(std::is_same_v<decltype(ImuData::stamp), std::uint64_t>);
static_assert(std::is_same_v<decltype(ImuData::acc), float[3]>);
static_assert(std::is_same_v<decltype(ImuData::gyro), float[3]>);
static_assert(std::is_same_v<decltype(ImuData::quat), float[4]>);
static_assert(offsetof(ImuData, stamp) == 0 && offsetof(ImuData, acc) == 8 &&
              offsetof(ImuData, gyro) == 20 && offsetof(ImuData, quat) == 32);
static_assert(sizeof(ImuData) == 48);

// RobotState {stamp, tau, q, dq} (+ motor_names, the constant kMotorNames here).
static_assert(std::is_same_v<decltype(RobotState::stamp), std::uint64_t>);
static_assert(std::is_same_v<decltype(RobotState::tau), MotorArray>);
static_assert(std::is_same_v<decltype(RobotState::q), MotorArray>);
static_assert(std::is_same_v<decltype(RobotState::dq), MotorArray>);
static_assert(offsetof(RobotState, stamp) < offsetof(RobotState, tau) &&
              offsetof(RobotState, tau) < offsetof(RobotState, q) &&
              offsetof(RobotState, q) < offsetof(RobotState, dq));
static_assert(sizeof(RobotState) == 8 + 3 * kNumMotors * sizeof(float));

// RobotCmd {stamp, mode, q, dq, tau, Kp, Kd} (+ motor_names).
static_assert(std::is_same_v<decltype(RobotCmd::stamp), std::uint64_t>);
static_assert(std::is_same_v<decltype(RobotCmd::mode), std::array<std::uint8_t, kNumMotors>>);
static_assert(std::is_same_v<decltype(RobotCmd::q), MotorArray> &&
              std::is_same_v<decltype(RobotCmd::dq), MotorArray> &&
              std::is_same_v<decltype(RobotCmd::tau), MotorArray> &&
              std::is_same_v<decltype(RobotCmd::Kp), MotorArray> &&
              std::is_same_v<decltype(RobotCmd::Kd), MotorArray>);
static_assert(offsetof(RobotCmd, stamp) < offsetof(RobotCmd, mode) &&
              offsetof(RobotCmd, mode) < offsetof(RobotCmd, q) &&
              offsetof(RobotCmd, q) < offsetof(RobotCmd, dq) &&
              offsetof(RobotCmd, dq) < offsetof(RobotCmd, tau) &&
              offsetof(RobotCmd, tau) < offsetof(RobotCmd, Kp) &&
              offsetof(RobotCmd, Kp) < offsetof(RobotCmd, Kd));
static_assert(sizeof(RobotCmd) == 8 + kNumMotors + 5 * kNumMotors * sizeof(float));
static_assert(kNumMotors == 8);
static_assert(static_cast<int>(MotorMode::TorquePositionHybrid) == 0 &&
              static_cast<int>(MotorMode::Velocity) == 1 &&
              static_cast<int>(MotorMode::Position) == 2 &&
              static_cast<int>(MotorMode::Torque) == 3);

TEST(Tron1SdkTypes, DefaultsAreAnIdentityQuaternionAndZeros) {
  const ImuData imu;
  EXPECT_EQ(imu.stamp, 0u);
  EXPECT_FLOAT_EQ(imu.quat[0], 1.0f);
  EXPECT_FLOAT_EQ(imu.quat[1], 0.0f);
  const RobotCmd cmd;
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_EQ(cmd.mode[i], 0);
    EXPECT_EQ(cmd.tau[i], 0.0f);
    EXPECT_EQ(cmd.Kd[i], 0.0f);
  }
}

TEST(Tron1SdkTypes, MotorNamesAreTheSdkOrder) {
  const char* expected[] = {"abad_L_Joint", "hip_L_Joint", "knee_L_Joint", "wheel_L_Joint",
                            "abad_R_Joint", "hip_R_Joint", "knee_R_Joint", "wheel_R_Joint"};
  for (int i = 0; i < kNumMotors; ++i) EXPECT_STREQ(kMotorNames[i], expected[i]);
}

}  // namespace
}  // namespace pedi::hw::tron1
