// The safety layer: each rule fires on its cause and not otherwise; the watchdog latches damping
// on stale, non-finite and out-of-range input until rearm(); the soft start ramps; no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/alloc_counter.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"

namespace pedi::hw::tron1 {
namespace {

constexpr std::uint64_t kTick = 2'000'000;  // 500 Hz [ns]

struct Rig {
  rbd::RobotModel robot =
      rbd::RobotModel::fromUrdfFile(std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf");
  JointMap map{robot};
  SafetyConfig cfg;
  RobotState state;
  ImuData imu;
  RobotCmd cmd;

  Rig() {
    cfg.soft_start_s = 0.0;
    state.stamp = imu.stamp = 1'000'000'000;
    imu.acc[2] = 9.81f;
  }
  /// A command within every limit: small torques, the deployment's PD gains.
  void nominalCommand() {
    for (int i = 0; i < kNumMotors; ++i) {
      cmd.mode[i] = 0;
      cmd.tau[i] = 1.0f;
      cmd.q[i] = 0.0f;
      cmd.dq[i] = 0.0f;
      cmd.Kp[i] = (i % 4 == 3) ? 0.0f : 42.0f;
      cmd.Kd[i] = (i % 4 == 3) ? 0.8f : 2.5f;
    }
  }
  void advance() {
    state.stamp += kTick;
    imu.stamp += kTick;
  }
};

void expectNoCause(const SafetyGuard& g) {
  for (int c = 1; c < kNumSafetyCauses; ++c)
    EXPECT_EQ(g.count(static_cast<SafetyCause>(c)), 0) << toString(static_cast<SafetyCause>(c));
  EXPECT_EQ(g.lastCause(), SafetyCause::None);
}

void expectDamping(const RobotCmd& cmd, double kd) {
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_EQ(cmd.Kp[i], 0.0f);
    EXPECT_FLOAT_EQ(cmd.Kd[i], static_cast<float>(kd));
    EXPECT_EQ(cmd.tau[i], 0.0f);
    EXPECT_EQ(cmd.dq[i], 0.0f);
  }
}

TEST(Tron1SafetyGuard, LimitsComeFromTheUrdfInSdkOrder) {
  Rig r;
  const SafetyGuard g(r.robot, r.map, r.cfg);
  EXPECT_FLOAT_EQ(g.effortLimits()[1], 80.0f);
  EXPECT_FLOAT_EQ(g.effortLimits()[3], 40.0f);
  EXPECT_FLOAT_EQ(g.velocityLimits()[7], 40.0f);
  EXPECT_FLOAT_EQ(g.upperLimits()[0], 1.39626f);
  EXPECT_FLOAT_EQ(g.lowerLimits()[4], -1.39626f);
  EXPECT_TRUE(std::isinf(g.upperLimits()[3]));
  // A flipped sign swaps and negates the limits.
  const JointMap flipped(r.robot, {-1, 1, 1, 1, 1, 1, 1, 1});
  const SafetyGuard gf(r.robot, flipped, r.cfg);
  EXPECT_FLOAT_EQ(gf.lowerLimits()[0], -1.39626f);
  EXPECT_FLOAT_EQ(gf.upperLimits()[0], 0.38397f);
}

TEST(Tron1SafetyGuard, NominalCommandPassesUnchanged) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  for (int k = 0; k < 10; ++k) {
    r.nominalCommand();
    const RobotCmd before = r.cmd;
    EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass);
    for (int i = 0; i < kNumMotors; ++i) {
      EXPECT_EQ(r.cmd.tau[i], before.tau[i]);
      EXPECT_EQ(r.cmd.Kp[i], before.Kp[i]);
      EXPECT_EQ(r.cmd.Kd[i], before.Kd[i]);
    }
    r.advance();
  }
  EXPECT_FALSE(g.damping());
  expectNoCause(g);
}

TEST(Tron1SafetyGuard, TorqueIsClampedToTheEffortLimit) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  r.nominalCommand();
  r.cmd.tau[1] = 100.0f;  // hip_L, 80 N m
  r.cmd.tau[3] = -55.0f;  // wheel_L, 40 N m
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Limited);
  EXPECT_FLOAT_EQ(r.cmd.tau[1], 80.0f);
  EXPECT_FLOAT_EQ(r.cmd.tau[3], -40.0f);
  EXPECT_FLOAT_EQ(r.cmd.tau[0], 1.0f);
  EXPECT_EQ(g.count(SafetyCause::TorqueClamp), 1);
  EXPECT_EQ(g.lastCause(), SafetyCause::TorqueClamp);
  EXPECT_EQ(g.count(SafetyCause::VelocityGuard), 0);
  EXPECT_EQ(g.count(SafetyCause::JointLimitGuard), 0);
  EXPECT_FALSE(g.damping());
}

TEST(Tron1SafetyGuard, VelocityGuardCutsAcceleratingTorqueAndClampsTargets) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  r.nominalCommand();
  r.state.dq[3] = 45.0f;  // wheel_L above 40 rad/s (below the 60 rad/s trip)
  r.cmd.tau[3] = 5.0f;    // accelerates further: cut
  r.state.dq[7] = 45.0f;
  r.cmd.tau[7] = -5.0f;  // brakes: kept
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Limited);
  EXPECT_EQ(r.cmd.tau[3], 0.0f);
  EXPECT_FLOAT_EQ(r.cmd.tau[7], -5.0f);
  EXPECT_EQ(g.count(SafetyCause::VelocityGuard), 1);
  r.advance();
  r.state.dq[3] = r.state.dq[7] = 0.0f;
  r.nominalCommand();
  r.cmd.dq[1] = 20.0f;  // hip_L target above 15 rad/s
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Limited);
  EXPECT_FLOAT_EQ(r.cmd.dq[1], 15.0f);
  EXPECT_EQ(g.count(SafetyCause::VelocityGuard), 2);
  EXPECT_EQ(g.count(SafetyCause::TorqueClamp), 0);
  EXPECT_FALSE(g.damping());
}

TEST(Tron1SafetyGuard, JointLimitGuardCutsAndSpringsBack) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  const float hi = g.upperLimits()[0];  // abad_L
  r.nominalCommand();
  r.state.q[0] = hi - 0.01f;  // 0.04 rad into the 0.05 rad zone
  r.cmd.tau[0] = 10.0f;       // towards the limit: cut, then the spring
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Limited);
  EXPECT_NEAR(r.cmd.tau[0], -200.0f * 0.04f, 1e-3);
  EXPECT_EQ(g.count(SafetyCause::JointLimitGuard), 1);
  r.advance();
  r.nominalCommand();
  r.cmd.tau[0] = -10.0f;  // away from it: kept, plus the spring
  g.apply(r.state, r.imu, r.cmd);
  EXPECT_NEAR(r.cmd.tau[0], -10.0f - 200.0f * 0.04f, 1e-3);
  // Lower limit of knee_R and a q target beyond the limit.
  r.advance();
  r.nominalCommand();
  r.state.q[0] = 0.0f;
  const float lo = g.lowerLimits()[6];
  r.state.q[6] = lo + 0.02f;
  r.cmd.tau[6] = -3.0f;
  r.cmd.q[2] = 2.0f;  // knee_L target above its 1.361 rad limit
  g.apply(r.state, r.imu, r.cmd);
  EXPECT_NEAR(r.cmd.tau[6], 200.0f * 0.03f, 1e-3);
  EXPECT_FLOAT_EQ(r.cmd.q[2], g.upperLimits()[2]);
  EXPECT_EQ(g.count(SafetyCause::JointLimitGuard), 3);
  EXPECT_EQ(g.count(SafetyCause::TorqueClamp), 0);
  EXPECT_FALSE(g.damping());
  // Outside the zone nothing fires.
  r.advance();
  r.state.q[6] = 0.0f;
  r.nominalCommand();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass);
  EXPECT_EQ(g.count(SafetyCause::JointLimitGuard), 3);
}

TEST(Tron1SafetyGuard, GainsAreClamped) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  r.nominalCommand();
  r.cmd.Kp[1] = 500.0f;
  r.cmd.Kd[2] = -1.0f;
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Limited);
  EXPECT_FLOAT_EQ(r.cmd.Kp[1], 200.0f);
  EXPECT_EQ(r.cmd.Kd[2], 0.0f);
  EXPECT_EQ(g.count(SafetyCause::GainClamp), 1);
}

TEST(Tron1SafetyGuard, WatchdogDampsAfterThreeStaleCyclesUntilRearmed) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  r.nominalCommand();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass);  // fresh
  for (int k = 1; k <= 2; ++k) {                                  // two stale ticks: tolerated
    r.nominalCommand();
    EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass) << k;
  }
  r.nominalCommand();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping);  // the third
  EXPECT_TRUE(g.damping());
  EXPECT_EQ(g.tripCause(), SafetyCause::StaleState);
  EXPECT_EQ(g.count(SafetyCause::StaleState), 1);
  expectDamping(r.cmd, 1.0);
  // Latched: fresh data does not clear it.
  r.advance();
  r.nominalCommand();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping);
  expectDamping(r.cmd, 1.0);
  EXPECT_EQ(g.count(SafetyCause::StaleState), 1);
  g.rearm();
  EXPECT_FALSE(g.damping());
  EXPECT_EQ(g.tripCause(), SafetyCause::None);
  r.advance();
  r.nominalCommand();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass);
  EXPECT_EQ(g.lastCause(), SafetyCause::StaleState);  // the last one seen
}

TEST(Tron1SafetyGuard, StaleImuTripsToo) {
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  for (int k = 0; k < 3; ++k) {
    r.nominalCommand();
    EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass);
    r.state.stamp += kTick;  // the IMU's stamp stays
  }
  r.nominalCommand();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping);
  EXPECT_EQ(g.tripCause(), SafetyCause::StaleState);
}

TEST(Tron1SafetyGuard, NonFiniteStateImuOrCommandDamps) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int which = 0; which < 4; ++which) {
    Rig r;
    SafetyGuard g(r.robot, r.map, r.cfg);
    r.nominalCommand();
    ASSERT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Pass);
    r.advance();
    r.nominalCommand();
    if (which == 0) r.state.dq[5] = nan;
    if (which == 1) r.imu.quat[2] = nan;
    if (which == 2) r.imu.acc[0] = std::numeric_limits<float>::infinity();
    if (which == 3) r.cmd.tau[4] = nan;
    EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping) << which;
    expectDamping(r.cmd, 1.0);
    for (int i = 0; i < kNumMotors; ++i) EXPECT_TRUE(std::isfinite(r.cmd.q[i]));
    const SafetyCause expected =
        which == 3 ? SafetyCause::NonFiniteCommand : SafetyCause::NonFiniteState;
    EXPECT_EQ(g.tripCause(), expected) << which;
    EXPECT_EQ(g.count(expected), 1);
    EXPECT_EQ(g.count(SafetyCause::StaleState), 0);
  }
}

TEST(Tron1SafetyGuard, OutOfRangeStateDamps) {
  for (int which = 0; which < 5; ++which) {
    Rig r;
    SafetyGuard g(r.robot, r.map, r.cfg);
    r.nominalCommand();
    if (which == 0) r.state.q[1] = g.upperLimits()[1] + 0.3f;  // 0.2 rad tolerance
    if (which == 1) r.state.dq[2] = 25.0f;                     // 1.5 x 15 rad/s
    if (which == 2) r.state.tau[3] = 70.0f;                    // 1.5 x 40 N m
    if (which == 3) r.imu.quat[0] = 0.0f;                      // |quat| = 0
    if (which == 4) r.imu.gyro[2] = 50.0f;
    EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping) << which;
    EXPECT_EQ(g.tripCause(), SafetyCause::OutOfRangeState);
    expectDamping(r.cmd, 1.0);
  }
  // Just inside the bounds: no trip.
  Rig r;
  SafetyGuard g(r.robot, r.map, r.cfg);
  r.nominalCommand();
  r.state.q[1] = g.upperLimits()[1] + 0.1f;
  r.state.dq[2] = 20.0f;
  r.imu.gyro[2] = 30.0f;
  EXPECT_NE(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping);
  EXPECT_EQ(g.count(SafetyCause::OutOfRangeState), 0);
}

TEST(Tron1SafetyGuard, DampingGainIsConfigurable) {
  Rig r;
  r.cfg.damping_kd = 4.0;
  SafetyGuard g(r.robot, r.map, r.cfg);
  r.nominalCommand();
  r.state.q[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(g.apply(r.state, r.imu, r.cmd), SafetyStatus::Damping);
  expectDamping(r.cmd, 4.0);
  EXPECT_EQ(r.cmd.q[0], 0.0f);  // the non-finite reading is not copied
}

TEST(Tron1SafetyGuard, SoftStartRampsTorqueAndGainsAndRestartsOnRearm) {
  Rig r;
  r.cfg.soft_start_s = 1.0;
  SafetyGuard g(r.robot, r.map, r.cfg);
  const std::uint64_t t0 = r.state.stamp;
  const double times[] = {0.0, 0.25, 0.5, 1.0, 1.5};
  const double scales[] = {0.0, 0.25, 0.5, 1.0, 1.0};
  for (int k = 0; k < 5; ++k) {
    r.state.stamp = r.imu.stamp = t0 + static_cast<std::uint64_t>(times[k] * 1e9);
    r.nominalCommand();
    g.apply(r.state, r.imu, r.cmd);
    EXPECT_NEAR(g.softStartScale(), scales[k], 1e-9) << times[k];
    EXPECT_NEAR(r.cmd.tau[0], scales[k] * 1.0, 1e-6);
    EXPECT_NEAR(r.cmd.Kp[1], scales[k] * 42.0, 1e-4);
    EXPECT_NEAR(r.cmd.Kd[3], scales[k] * 0.8, 1e-6);
  }
  expectNoCause(g);  // the ramp is not a trip
  g.rearm();
  r.state.stamp = r.imu.stamp = r.state.stamp + 100 * kTick;
  r.nominalCommand();
  g.apply(r.state, r.imu, r.cmd);
  EXPECT_EQ(g.softStartScale(), 0.0);
  EXPECT_EQ(r.cmd.tau[0], 0.0f);
}

TEST(Tron1SafetyGuard, ApplyDoesNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  Rig r;
  r.cfg.soft_start_s = 0.5;
  SafetyGuard g(r.robot, r.map, r.cfg);
  test::AllocationCounter c;
  for (int k = 0; k < 400; ++k) {
    r.nominalCommand();
    r.cmd.tau[1] = (k % 2) ? 100.0f : 1.0f;
    r.state.q[0] = (k % 3) ? 0.0f : 1.38f;
    r.state.dq[0] = (k == 250) ? std::numeric_limits<float>::quiet_NaN() : 0.0f;  // trips
    g.apply(r.state, r.imu, r.cmd);
    if (k != 200) r.advance();  // k 200..203 stale: trips
    if (k == 300) g.rearm();
  }
  EXPECT_EQ(c.count(), 0u);
  EXPECT_EQ(g.count(SafetyCause::StaleState), 0);  // one frozen tick only
  EXPECT_EQ(g.count(SafetyCause::NonFiniteState), 1);
  EXPECT_FALSE(g.damping());  // rearmed at 300
}

TEST(Tron1SafetyConfig, ValidateRejectsBadFields) {
  SafetyConfig c;
  EXPECT_NO_THROW(c.validate());
  c.soft_start_s = -1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = SafetyConfig{};
  c.max_stale_cycles = -1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = SafetyConfig{};
  c.effort_scale = std::nan("");
  EXPECT_THROW(c.validate(), std::invalid_argument);
  Rig r;
  r.cfg.limit_margin_rad = -0.1;
  EXPECT_THROW(SafetyGuard(r.robot, r.map, r.cfg), std::invalid_argument);
}

}  // namespace
}  // namespace pedi::hw::tron1
