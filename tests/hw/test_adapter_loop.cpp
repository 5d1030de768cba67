// MuJoCo plays Tron1 through the adapter's SDK-shaped messages, as the robot would through the
// SDK: sense() -> RobotState + ImuData (SDK order, float, ns stamps) -> toEstimatorInput ->
// StateEstimator -> LocomotionController -> toRobotCmd -> SafetyGuard -> RobotCmd -> the drive
// law of the simulator (setCommand). Control at 1 kHz, the NMPC at its 100 Hz, physics at 4 kHz.
// The robot stands from its standing pose, and stands up from a crouch through the soft start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/control/stand_up.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/hw/tron1/conversions.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/mujoco_sim.hpp"
#include "pedi/sim/sdk_messages.hpp"

namespace pedi::hw::tron1 {
namespace {

TEST(Tron1AdapterLoop, MujocoRobotStandsTwoSecondsThroughTheSdkMessages) {
  const rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(sim::sceneFile("tron1.urdf"));
  const LocomotionConfig cfg = LocomotionConfig::tron1();
  sim::MujocoSim sim(sim::sceneFile("scene_flat.xml"), robot);
  sim.reset(sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m));
  LocomotionController ctrl(robot, rbd::trbParamsFromUrdf(robot), cfg);
  StateEstimator est(robot);
  const JointMap map(robot);
  SafetyConfig safety;
  safety.soft_start_s = 0.0;  // the controller holds the robot from its first tick here
  SafetyGuard guard(robot, map, safety);

  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  sim.trueState(q, v);
  est.reset(q.head<3>(), v.head<3>());
  const Eigen::Vector3d p0 = q.head<3>();
  WbcState state{q, v};

  const std::uint64_t epoch = 1'700'000'000'000'000'000ull;  // a wall-clock-like origin
  RobotState rs;
  ImuData imu;
  RobotCmd cmd;
  EstimatorInput in;
  sim::JointCommand jc = sim::JointCommand::zero(robot.numJoints());
  double min_z = 1e9, max_xy = 0.0;
  long damping_ticks = 0, limited_ticks = 0, estimator_rejects = 0;
  const int ticks = 2000, physics_per_tick = 4, ticks_per_nmpc = 10;
  for (int k = 0; k < ticks; ++k) {
    sim::senseAsSdk(sim, map, epoch, rs, imu);
    toEstimatorInput(map, rs, imu, epoch, in);
    for (int i = 0; i < 2; ++i) in.modes[i] = ctrl.wbcReference().wheels[i].mode;
    const EstimatorOutput& out = est.update(in);
    if (out.status == EstimatorStatus::Ok) {
      state.q = out.state.q;
      state.v = out.state.v;
    } else {
      ++estimator_rejects;
    }
    const double t = in.time_s;
    if (k % ticks_per_nmpc == 0) {
      ctrl.solveNmpc(t, state);
      ctrl.activatePlan();
    }
    const WbcCommand& c = ctrl.computeTorques(t, state);
    ASSERT_TRUE(toRobotCmd(map, c.tau, rs.stamp, cmd));
    const SafetyStatus s = guard.apply(rs, imu, cmd);
    damping_ticks += (s == SafetyStatus::Damping);
    limited_ticks += (s == SafetyStatus::Limited);
    sim::toJointCommand(map, cmd, jc);
    sim.setCommand(jc);
    for (int p = 0; p < physics_per_tick; ++p) sim.step();
    sim.trueState(q, v);
    min_z = std::min(min_z, q[2]);
    max_xy = std::max(max_xy, (q.head<2>() - p0.head<2>()).norm());
  }
  std::printf(
      "adapter loop: %.1f s, min base height %.3f m, max x-y excursion %.4f m, limited "
      "ticks %ld, NMPC failures %ld, WBC failures %ld\n",
      sim.time(), min_z, max_xy, limited_ticks, ctrl.stats().nmpc_failures,
      ctrl.stats().wbc_failures);
  EXPECT_NEAR(sim.time(), 2.0, 1e-6);
  EXPECT_GT(min_z, 0.8) << "sagged or fell";
  EXPECT_LT(max_xy, 0.05);
  EXPECT_EQ(damping_ticks, 0) << toString(guard.tripCause());
  EXPECT_FALSE(guard.damping());
  EXPECT_EQ(estimator_rejects, 0);
  EXPECT_EQ(ctrl.stats().wbc_failures, 0);
}

TEST(Tron1AdapterLoop, StandsUpFromACrouchThroughTheSoftStart) {
  // Power-on in a crouch (hip 0.4, knee 1.2 rad: the axles under the base), at rest and
  // unpowered. The SafetyGuard's soft start ramps the controller's torques in over 0.2 s while
  // StandUp holds the crouch height (0.5 s), then raises the torso to the stance over 2 s; the
  // robot then stands 1.5 s.
  const rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(sim::sceneFile("tron1.urdf"));
  const LocomotionConfig cfg = LocomotionConfig::tron1();
  const std::string& wheel = cfg.wbc.wheel_frames[0];
  const double r_w = cfg.wbc.wheel_radius_m;
  sim::MujocoSim sim(sim::sceneFile("scene_flat.xml"), robot);
  const Eigen::VectorXd q_stand = sim::standingConfiguration(robot, wheel, r_w);
  const Eigen::VectorXd q_crouch = sim::crouchedConfiguration(robot, 0.4, 1.2, wheel, r_w);
  sim.reset(q_crouch);
  LocomotionController ctrl(robot, rbd::trbParamsFromUrdf(robot), cfg);
  StateEstimator est(robot);
  const JointMap map(robot);
  SafetyConfig safety;
  safety.soft_start_s = 0.2;
  SafetyGuard guard(robot, map, safety);
  StandUp up;  // hold 0.5 s, rise 2 s
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  sim.trueState(q, v);
  est.reset(q.head<3>(), v.head<3>());
  WbcState state{q, v};
  const double crouch_offset = crouchHeightOffset(robot, q_crouch, wheel);
  ASSERT_TRUE(up.start(0.0, crouch_offset));
  const std::uint64_t epoch = 1'700'000'000'000'000'000ull;
  RobotState rs;
  ImuData imu;
  RobotCmd cmd;
  EstimatorInput in;
  sim::JointCommand jc = sim::JointCommand::zero(robot.numJoints());
  double min_z = 1e9, max_pitch = 0.0, max_scale_early = 0.0, z_end = 0.0;
  long damping_ticks = 0;
  for (int k = 0; k < 4000; ++k) {
    sim::senseAsSdk(sim, map, epoch, rs, imu);
    toEstimatorInput(map, rs, imu, epoch, in);
    for (int i = 0; i < 2; ++i) in.modes[i] = ctrl.wbcReference().wheels[i].mode;
    const EstimatorOutput& out = est.update(in);
    if (out.status == EstimatorStatus::Ok) state = out.state;
    const double t = in.time_s;
    LocomotionCommand c;
    c.torso_height_offset_m = up.heightOffset(t);
    ctrl.setCommand(c);
    if (k % 10 == 0) {
      ctrl.solveNmpc(t, state);
      ctrl.activatePlan();
    }
    ASSERT_TRUE(toRobotCmd(map, ctrl.computeTorques(t, state).tau, rs.stamp, cmd));
    damping_ticks += guard.apply(rs, imu, cmd) == SafetyStatus::Damping;
    if (t < 0.1) max_scale_early = std::max(max_scale_early, guard.softStartScale());
    sim::toJointCommand(map, cmd, jc);
    sim.setCommand(jc);
    for (int p = 0; p < 4; ++p) sim.step();
    sim.trueState(q, v);
    min_z = std::min(min_z, q[2]);
    max_pitch = std::max(max_pitch, std::abs(sim::torsoMotion(q, v).rpy.y()));
    z_end = q[2];
  }
  std::printf(
      "stand-up: crouch base height %.3f m (offset %.3f m), lowest %.3f m, end %.3f m (standing "
      "%.3f m), max |pitch| %.3f rad, damping ticks %ld, WBC failures %ld\n",
      q_crouch[2], crouch_offset, min_z, z_end, q_stand[2], max_pitch, damping_ticks,
      ctrl.stats().wbc_failures);
  EXPECT_EQ(up.phase(4.0), StandUpPhase::Standing);
  EXPECT_NEAR(crouch_offset, q_crouch[2] - q_stand[2], 1e-9);
  EXPECT_LT(max_scale_early, 0.51) << "the soft start did not ramp";
  EXPECT_GT(min_z, q_crouch[2] - 0.1) << "collapsed during the soft start";
  EXPECT_NEAR(z_end, q_stand[2], 0.03) << "did not reach the standing height";
  EXPECT_LT(max_pitch, 0.5) << "tipped";
  EXPECT_EQ(damping_ticks, 0) << toString(guard.tripCause());
  EXPECT_FALSE(guard.damping());
}

}  // namespace
}  // namespace pedi::hw::tron1
