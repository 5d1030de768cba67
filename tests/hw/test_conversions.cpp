// Controller output -> RobotCmd and RobotState + ImuData -> EstimatorInput.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/alloc_counter.hpp"
#include "pedi/hw/tron1/conversions.hpp"

namespace pedi::hw::tron1 {
namespace {

const std::vector<std::string> kPolicyOrder = {"abad_L_Joint",  "abad_R_Joint", "hip_L_Joint",
                                               "hip_R_Joint",   "knee_L_Joint", "knee_R_Joint",
                                               "wheel_L_Joint", "wheel_R_Joint"};

Eigen::VectorXd ramp(double a) {
  Eigen::VectorXd v(kNumMotors);
  for (int j = 0; j < kNumMotors; ++j) v[j] = a * (j + 1);
  return v;
}

TEST(Tron1Conversions, TorqueOnlyCommandIdentityMap) {
  const JointMap map(std::vector<std::string>(kMotorNames.begin(), kMotorNames.end()));
  RobotCmd cmd;
  cmd.Kp.fill(5.0f);
  ASSERT_TRUE(toRobotCmd(map, ramp(1.5), 42u, cmd));
  EXPECT_EQ(cmd.stamp, 42u);
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_FLOAT_EQ(cmd.tau[i], 1.5f * (i + 1));
    EXPECT_EQ(cmd.mode[i], static_cast<int>(MotorMode::TorquePositionHybrid));
    EXPECT_EQ(cmd.q[i], 0.0f);
    EXPECT_EQ(cmd.dq[i], 0.0f);
    EXPECT_EQ(cmd.Kp[i], 0.0f);
    EXPECT_EQ(cmd.Kd[i], 0.0f);
  }
}

TEST(Tron1Conversions, TargetsArePermutedAndGainsKeepTheirSign) {
  const JointMap map(kPolicyOrder, {1, -1, 1, 1, 1, 1, 1, 1});  // hip_L flipped
  JointTargets t;
  t.tau_ff = ramp(1.0);
  t.q_des = ramp(0.1);
  t.kp = ramp(10.0);
  t.kd = Eigen::VectorXd::Constant(kNumMotors, 2.5);
  RobotCmd cmd;
  ASSERT_TRUE(toRobotCmd(map, t, 7u, cmd));
  // SDK motor 1 (hip_L) is model joint 2, sign -1.
  EXPECT_FLOAT_EQ(cmd.tau[1], -3.0f);
  EXPECT_FLOAT_EQ(cmd.q[1], -0.3f);
  EXPECT_FLOAT_EQ(cmd.Kp[1], 30.0f);
  // SDK motor 4 (abad_R) is model joint 1.
  EXPECT_FLOAT_EQ(cmd.tau[4], 2.0f);
  EXPECT_FLOAT_EQ(cmd.Kp[4], 20.0f);
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_FLOAT_EQ(cmd.Kd[i], 2.5f);
    EXPECT_EQ(cmd.dq[i], 0.0f);  // not given
  }
}

TEST(Tron1Conversions, WrongSizesAreRejectedAndLeaveTheCommand) {
  const JointMap map(kPolicyOrder);
  RobotCmd cmd;
  cmd.tau.fill(9.0f);
  EXPECT_FALSE(toRobotCmd(map, Eigen::VectorXd::Zero(7), 1u, cmd));
  JointTargets t;
  t.tau_ff = ramp(1.0);
  t.kp = Eigen::VectorXd::Zero(3);
  EXPECT_FALSE(toRobotCmd(map, t, 1u, cmd));
  EXPECT_EQ(cmd.tau[0], 9.0f);
  EXPECT_EQ(cmd.stamp, 0u);
}

TEST(Tron1Conversions, StateAndImuToEstimatorInput) {
  const JointMap map(kPolicyOrder);
  RobotState s;
  s.stamp = 1'700'000'000'123'456'789ull;
  for (int i = 0; i < kNumMotors; ++i) {
    s.q[i] = 0.1f * i;
    s.dq[i] = -0.5f * i;
  }
  ImuData imu;
  imu.stamp = s.stamp;
  const float qn[4] = {0.9f, 0.1f, -0.3f, 0.2f};  // w, x, y, z
  for (int k = 0; k < 4; ++k) imu.quat[k] = qn[k];
  imu.gyro[0] = 0.1f, imu.gyro[1] = -0.2f, imu.gyro[2] = 0.3f;
  imu.acc[0] = 0.5f, imu.acc[1] = -0.4f, imu.acc[2] = 9.81f;
  EstimatorInput in;
  toEstimatorInput(map, s, imu, s.stamp - 2'500'000'000ull, in);
  EXPECT_DOUBLE_EQ(in.time_s, 2.5);
  ASSERT_EQ(in.joint_q.size(), kNumMotors);
  // model joint 1 = abad_R = SDK motor 4
  EXPECT_FLOAT_EQ(static_cast<float>(in.joint_q[1]), 0.4f);
  EXPECT_FLOAT_EQ(static_cast<float>(in.joint_dq[1]), -2.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(in.joint_q[7]), 0.7f);
  for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(static_cast<float>(in.imu.quat_wxyz[k]), qn[k]);
  EXPECT_FLOAT_EQ(static_cast<float>(in.imu.gyro_radps[1]), -0.2f);
  EXPECT_FLOAT_EQ(static_cast<float>(in.imu.acc_mps2[2]), 9.81f);
  // A stamp before the origin gives a negative time, not a wrapped one.
  toEstimatorInput(map, s, imu, s.stamp + 1'000'000ull, in);
  EXPECT_DOUBLE_EQ(in.time_s, -1e-3);
}

TEST(Tron1Conversions, NoAllocationOnceSized) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  const JointMap map(kPolicyOrder);
  RobotState s;
  ImuData imu;
  EstimatorInput in;
  RobotCmd cmd;
  JointTargets t;
  t.tau_ff = ramp(1.0);
  t.q_des = ramp(0.1);
  t.dq_des = ramp(0.0);
  t.kp = ramp(1.0);
  t.kd = ramp(1.0);
  toEstimatorInput(map, s, imu, 0u, in);  // sizes the joint vectors
  test::AllocationCounter c;
  for (int k = 0; k < 100; ++k) {
    s.stamp += 1'000'000;
    toEstimatorInput(map, s, imu, 0u, in);
    toRobotCmd(map, t, s.stamp, cmd);
    toRobotCmd(map, t.tau_ff, s.stamp, cmd);
  }
  EXPECT_EQ(c.count(), 0u);
}

}  // namespace
}  // namespace pedi::hw::tron1
