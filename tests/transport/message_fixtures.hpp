#pragma once
// SDK-shaped messages with a distinct value in every field, for round-trip tests.
#include <gtest/gtest.h>

#include "pedi/hw/tron1/sdk_types.hpp"

namespace pedi::test {

inline hw::tron1::RobotState distinctState(std::uint64_t stamp, float base = 0.0f) {
  hw::tron1::RobotState s;
  s.stamp = stamp;
  for (int i = 0; i < hw::tron1::kNumMotors; ++i) {
    s.tau[i] = base + 0.5f + i;
    s.q[i] = base - 0.25f * i;
    s.dq[i] = base + 10.0f + 0.125f * i;
  }
  return s;
}
inline hw::tron1::ImuData distinctImu(std::uint64_t stamp, float base = 0.0f) {
  hw::tron1::ImuData imu;
  imu.stamp = stamp;
  for (int k = 0; k < 3; ++k) {
    imu.acc[k] = base + 9.0f + k;
    imu.gyro[k] = base - 0.1f * (k + 1);
  }
  for (int k = 0; k < 4; ++k) imu.quat[k] = base + 0.5f - 0.125f * k;
  return imu;
}
inline hw::tron1::RobotCmd distinctCmd(std::uint64_t stamp, float base = 0.0f) {
  hw::tron1::RobotCmd c;
  c.stamp = stamp;
  for (int i = 0; i < hw::tron1::kNumMotors; ++i) {
    c.mode[i] = static_cast<std::uint8_t>(i % 4);
    c.q[i] = base + 0.1f * i;
    c.dq[i] = base - 0.2f * i;
    c.tau[i] = base + 3.0f + i;
    c.Kp[i] = base + 40.0f + i;
    c.Kd[i] = base + 2.0f + 0.5f * i;
  }
  return c;
}

inline void expectSame(const hw::tron1::RobotState& a, const hw::tron1::RobotState& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  for (int i = 0; i < hw::tron1::kNumMotors; ++i) {
    EXPECT_EQ(a.tau[i], b.tau[i]) << i;
    EXPECT_EQ(a.q[i], b.q[i]) << i;
    EXPECT_EQ(a.dq[i], b.dq[i]) << i;
  }
}
inline void expectSame(const hw::tron1::ImuData& a, const hw::tron1::ImuData& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.acc[k], b.acc[k]) << k;
    EXPECT_EQ(a.gyro[k], b.gyro[k]) << k;
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(a.quat[k], b.quat[k]) << k;
}
inline void expectSame(const hw::tron1::RobotCmd& a, const hw::tron1::RobotCmd& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  for (int i = 0; i < hw::tron1::kNumMotors; ++i) {
    EXPECT_EQ(a.mode[i], b.mode[i]) << i;
    EXPECT_EQ(a.q[i], b.q[i]) << i;
    EXPECT_EQ(a.dq[i], b.dq[i]) << i;
    EXPECT_EQ(a.tau[i], b.tau[i]) << i;
    EXPECT_EQ(a.Kp[i], b.Kp[i]) << i;
    EXPECT_EQ(a.Kd[i], b.Kd[i]) << i;
  }
}

}  // namespace pedi::test
