// The locomotion controller (TRB NMPC + WBC) closed around the MuJoCo robot. The bounds were
// written down before the tests first ran: they are what "balances, drives, steps and takes a
// push" has to mean for Tron1, not the figures one run happened to give.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "sim/closed_loop_rig.hpp"

namespace pedi {
namespace {

using Rig = test::ClosedLoopRig;

double tilt(const Eigen::VectorXd& q) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized()).angle();
}

TEST(ClosedLoop, StandsTenSecondsFromAPerturbedStart) {
  Rig r;
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(r.robot.nv());
  v0[0] = 0.3;   // forward, m/s
  v0[3] = 0.3;   // roll rate, rad/s
  v0[4] = -0.3;  // pitch rate
  r.start("scene_flat.xml", v0);
  const double z0 = r.sim->sitePosition("imu").z();
  double drop = 0.0, worst_tilt = 0.0;
  r.run(10.0, [&](double) {
    drop = std::max(drop, z0 - r.q[2]);
    worst_tilt = std::max(worst_tilt, tilt(r.q));
  });
  RecordProperty("height_drop_m", std::to_string(drop));
  EXPECT_LT(drop, 0.02);
  EXPECT_LT(worst_tilt, 0.2);
  EXPECT_LT(r.v.head<3>().norm(), 0.05) << "not at rest after 10 s";
  EXPECT_EQ(r.ctrl->stats().wbc_failures, 0);
}

TEST(ClosedLoop, TracksForwardSpeedAndYawRate) {
  Rig r;
  r.start();
  const double v_cmd = 0.5, w_cmd = 1.0;
  double se_v = 0.0, se_w = 0.0;
  long n = 0;
  r.run(5.0, [&](double t) {
    const double ramp = std::clamp((t - 0.5) / 0.5, 0.0, 1.0);
    LocomotionCommand c;
    c.forward_speed_mps = v_cmd * ramp;
    c.yaw_rate_radps = w_cmd * ramp;
    r.ctrl->setCommand(c);
    if (t < 2.0) return;  // 1 s after the ramp
    const sim::TorsoMotion m = sim::torsoMotion(r.q, r.v);
    se_v += std::pow(m.forward_speed_mps - v_cmd, 2);
    se_w += std::pow(m.omega_W.z() - w_cmd, 2);
    ++n;
  });
  const double rmse_v = std::sqrt(se_v / n), rmse_w = std::sqrt(se_w / n);
  RecordProperty("rmse_forward_mps", std::to_string(rmse_v));
  RecordProperty("rmse_yaw_radps", std::to_string(rmse_w));
  EXPECT_LT(rmse_v, 0.1);
  EXPECT_LT(rmse_w, 0.15);
  EXPECT_GT(r.q[2], 0.8);
}

TEST(ClosedLoop, LateralStepLandsAndReturnsToTwoWheelStance) {
  Rig r;
  r.start();
  const double offset = 0.08;
  const double track0 =
      (r.sim->sitePosition("wheel_L_centre") - r.sim->sitePosition("wheel_R_centre")).y();
  double min_left_z_swing = 1.0, max_left_z = 0.0, z_before = 0.0, drop = 0.0;
  r.run(5.5, [&](double t) {
    LocomotionCommand c;
    c.step.wheel = 0;
    c.step.lift_time_s = 2.0;
    c.step.touchdown_time_s = 2.3;
    c.step.lateral_offset_m = offset;
    r.ctrl->setCommand(c);
    const double zl = r.sim->sitePosition("wheel_L_centre").z();
    if (t < 1.9) z_before = r.q[2];
    if (t > 1.9) drop = std::max(drop, z_before - r.q[2]);
    if (t > 2.12 && t < 2.18) min_left_z_swing = std::min(min_left_z_swing, zl);
    max_left_z = std::max(max_left_z, zl);
  });
  const double track =
      (r.sim->sitePosition("wheel_L_centre") - r.sim->sitePosition("wheel_R_centre")).y();
  EXPECT_GT(min_left_z_swing, 0.127 + 0.02) << "the left wheel did not lift mid-swing";
  EXPECT_NEAR(track - track0, offset, 0.04);
  EXPECT_LT(drop, 0.05);
  EXPECT_GT(r.sim->normalContactForce("wheel_L_collision"), 0.25 * r.weight());
  EXPECT_GT(r.sim->normalContactForce("wheel_R_collision"), 0.25 * r.weight());
  EXPECT_GT(r.q[2], 0.8);
}

void expectSurvives(const Eigen::Vector3d& impulse_Ns) {
  Rig r;
  r.start();
  bool pushed = false;
  double worst_tilt = 0.0;
  r.run(4.0, [&](double t) {
    if (!pushed && t >= 1.0) {
      r.sim->applyTorsoImpulse(impulse_Ns, 0.1);
      pushed = true;
    }
    worst_tilt = std::max(worst_tilt, tilt(r.q));
  });
  EXPECT_LT(worst_tilt, 0.3);
  EXPECT_GT(r.q[2], 0.8);
  EXPECT_GT(r.sim->normalContactForce("wheel_L_collision"), 0.2 * r.weight());
  EXPECT_GT(r.sim->normalContactForce("wheel_R_collision"), 0.2 * r.weight());
}

TEST(ClosedLoop, SurvivesAForwardImpulseOf15Ns) { expectSurvives(Eigen::Vector3d(15.0, 0.0, 0.0)); }
TEST(ClosedLoop, SurvivesALateralImpulseOf8Ns) { expectSurvives(Eigen::Vector3d(0.0, 8.0, 0.0)); }

TEST(ClosedLoop, TwoRunsWithOneSeedAreBitwiseEqual) {
  Eigen::VectorXd qa, qb;
  for (int run = 0; run < 2; ++run) {
    Rig r;
    r.sim_cfg.noise = sim::SensorNoise::tron1();
    r.sim_cfg.seed = 42;
    r.start();
    double checksum = 0.0;
    r.run(1.5, [&](double t) {
      LocomotionCommand c;
      c.forward_speed_mps = t > 0.5 ? 0.4 : 0.0;
      r.ctrl->setCommand(c);
      checksum += r.sim->sense().imu.gyro_radps.sum();
    });
    Eigen::VectorXd snapshot(r.robot.nq() + r.robot.nv() + 1);
    snapshot << r.q, r.v, checksum;
    (run ? qb : qa) = snapshot;
  }
  ASSERT_EQ(qa.size(), qb.size());
  EXPECT_EQ(std::memcmp(qa.data(), qb.data(), sizeof(double) * qa.size()), 0)
      << "max difference " << (qa - qb).cwiseAbs().maxCoeff();
}

TEST(ClosedLoop, ForcedNmpcFailureKeepsTheRobotUpForOneSecond) {
  Rig r;
  r.cfg.nmpc.max_iterations = 1;  // no solve converges: every NMPC call falls back
  r.start();
  double z_start = -1.0, worst_tilt = 0.0;
  r.run(1.0, [&](double) {
    if (z_start < 0.0) z_start = r.q[2];
    worst_tilt = std::max(worst_tilt, tilt(r.q));
  });
  const LocomotionStats& st = r.ctrl->stats();
  EXPECT_EQ(st.nmpc_failures, st.nmpc_solves) << "the failure was not forced";
  EXPECT_GT(st.no_plan_ticks, 700);
  EXPECT_LT(z_start - r.q[2], 0.05);
  EXPECT_LT(worst_tilt, 0.3);
}

}  // namespace
}  // namespace pedi
