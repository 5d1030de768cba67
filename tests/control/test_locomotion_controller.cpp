// LocomotionController without a simulator: ticks allocate nothing after warm-up (one-thread
// and planner-thread modes), bad states get statuses and fallbacks instead of exceptions, the
// schedule of a step is built from the command's times.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "common/alloc_counter.hpp"
#include "control/control_test_util.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"

namespace pedi {
namespace {

struct Fixture {
  rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  TrbParams params = rbd::trbParamsFromUrdf(robot);
  WbcState state = test::standingState(robot);
};

TEST(LocomotionController, OneThreadTicksDoNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  Fixture f;
  LocomotionController ctrl(f.robot, f.params);
  LocomotionCommand cmd;
  cmd.forward_speed_mps = 0.3;
  cmd.yaw_rate_radps = 0.5;
  ctrl.setCommand(cmd);
  // Warm-up: the first solve and tick may size internal buffers.
  ctrl.solveNmpc(0.0, f.state);
  ctrl.activatePlan();
  ctrl.computeTorques(0.0, f.state);
  test::AllocationCounter counter;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.01 * k;
    cmd.step.wheel = 0;  // a step in the horizon: swing stages, support shift
    cmd.step.lift_time_s = 0.3;
    cmd.step.touchdown_time_s = 0.7;
    cmd.step.lateral_offset_m = 0.05;
    ctrl.setCommand(cmd);
    ctrl.solveNmpc(t, f.state);
    ctrl.activatePlan();
    for (int i = 0; i < 8; ++i) ctrl.computeTorques(t + i * 0.00125, f.state);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(ctrl.stats().wbc_failures, 0);
  EXPECT_GT(ctrl.stats().nmpc_solves, 20);
}

TEST(LocomotionController, PlannerThreadTicksDoNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  Fixture f;
  LocomotionController ctrl(f.robot, f.params);
  ctrl.solveNmpc(0.0, f.state);  // warm-up in this thread
  ctrl.activatePlan();
  ctrl.computeTorques(0.0, f.state);
  ctrl.startPlannerThread();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  test::AllocationCounter counter;
  const long solves0 = ctrl.stats().nmpc_solves;
  for (int k = 0; k < 200; ++k) {
    if (k % 8 == 0) ctrl.postState(0.001 * k, f.state);
    ctrl.computeTorques(0.001 * k, f.state);
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ctrl.computeTorques(0.2, f.state);
  const std::size_t allocations = counter.count();
  ctrl.stopPlannerThread();
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(ctrl.stats().nmpc_solves, solves0) << "the planner thread solved nothing";
}

TEST(LocomotionController, BadStatesGetStatusesNotExceptions) {
  Fixture f;
  LocomotionController ctrl(f.robot, f.params);
  WbcState bad = f.state;
  bad.q[2] = NAN;
  EXPECT_NO_THROW(ctrl.solveNmpc(0.0, bad));
  EXPECT_EQ(ctrl.nmpc().solution().status, NmpcStatus::InvalidState);
  ctrl.activatePlan();  // nothing to activate
  EXPECT_FALSE(ctrl.activePlan().valid);
  const WbcCommand& c = ctrl.computeTorques(0.0, bad);
  EXPECT_EQ(c.status, WbcStatus::InvalidInput);
  EXPECT_TRUE(c.tau.allFinite());
  EXPECT_EQ(ctrl.stats().nmpc_failures, 1);
  EXPECT_EQ(ctrl.stats().wbc_failures, 1);
  // A good solve afterwards is used, and the bad state did not poison it.
  ctrl.solveNmpc(0.01, f.state);
  EXPECT_TRUE(ctrl.nmpc().solution().ok())
      << toString(ctrl.nmpc().solution().status) << ": " << ctrl.nmpc().solution().message;
  ctrl.activatePlan();
  EXPECT_EQ(ctrl.computeTorques(0.01, f.state).status, WbcStatus::Solved);
  EXPECT_TRUE(ctrl.activePlan().valid);  // the WBC side picked it up at that tick
}

TEST(LocomotionController, StepCommandBecomesASwingScheduleAndALiftedReference) {
  Fixture f;
  LocomotionController ctrl(f.robot, f.params);
  LocomotionCommand cmd;
  cmd.step.wheel = 1;
  cmd.step.lift_time_s = 0.1;
  cmd.step.touchdown_time_s = 0.3;
  cmd.step.lateral_offset_m = -0.05;
  cmd.step.lift_height_m = 0.06;
  ctrl.setCommand(cmd);
  ctrl.solveNmpc(0.0, f.state);
  const ContactSchedule& s = ctrl.nmpcSchedule();
  const double dt = ctrl.config().nmpc.dt;
  for (int k = 0; k < s.size(); ++k) {
    const double tk = k * dt;
    const bool swing = tk >= 0.1 - 1e-9 && tk < 0.3 - 1e-9;
    EXPECT_EQ(s[k].wheel[1], swing ? ContactMode::Swing : ContactMode::Ground) << k;
    EXPECT_EQ(s[k].wheel[0], ContactMode::Ground) << k;
  }
  // Mid-swing the right wheel's reference is lifted; after landing it is 5 cm further right.
  const NmpcReference& r = ctrl.nmpcReference();
  const int mid = static_cast<int>(std::lround(0.2 / dt)),
            after = static_cast<int>(std::lround(0.4 / dt));
  EXPECT_NEAR(r.x[mid][trb::wheelPos(1) + 2] - r.x[0][trb::wheelPos(1) + 2], 0.06, 0.01);
  EXPECT_NEAR(r.x[after][trb::wheelPos(1) + 2], r.x[0][trb::wheelPos(1) + 2], 1e-9);
  EXPECT_NEAR(r.x[after][trb::wheelPos(1) + 1] - r.x[0][trb::wheelPos(1) + 1], -0.05, 1e-6);
  // During the swing the three bodies' COM is planned over the stance (left) wheel.
  const double mt = f.params.torso_mass_kg, mw = f.params.wheel_mass_kg;
  const double com_y = (mt * r.x[mid][trb::kTorsoPos + 1] +
                        mw * (r.x[mid][trb::wheelPos(0) + 1] + r.x[mid][trb::wheelPos(1) + 1])) /
                       (mt + 2 * mw);
  EXPECT_GT(com_y, 0.5 * r.x[mid][trb::wheelPos(0) + 1]);
}

TEST(LocomotionController, RejectsBadConfigurations) {
  Fixture f;
  LocomotionConfig cfg = LocomotionConfig::tron1();
  cfg.nmpc_rate_hz = 0.0;
  EXPECT_THROW(LocomotionController(f.robot, f.params, cfg), std::invalid_argument);
  cfg = LocomotionConfig::tron1();
  cfg.initial_wheel_modes[0] = ContactMode::Swing;
  EXPECT_THROW(LocomotionController(f.robot, f.params, cfg), std::invalid_argument);
  cfg = LocomotionConfig::tron1();
  cfg.support_shift_time_s = -1.0;
  EXPECT_THROW(LocomotionController(f.robot, f.params, cfg), std::invalid_argument);
}

}  // namespace
}  // namespace pedi

namespace pedi {
namespace {

// The TRBO-1D mode: both wheels on a board along x_W, its position fed as motion capture would.
struct ObjectFixture : Fixture {
  ObjectFixture() {
    params.object_mass_kg = 4.0;
    params.wheel_on_object = {true, true};
    params.object_axis_W = Eigen::Vector3d::UnitX();
    cfg.nmpc.model = NmpcModel::Trbo1d;
    cfg.initial_wheel_modes = {ContactMode::Object, ContactMode::Object};
  }
  LocomotionConfig cfg = LocomotionConfig::tron1();
};

NmpcTrajectory constantTrajectory(const LocomotionController& ctrl, double t0, int K, double dt,
                                  double s_o) {
  NmpcTrajectory tr;
  Eigen::VectorXd x = ctrl.nmpc().stanceState(), u = ctrl.nmpc().stanceInput();
  x[trbo1d::kObjectPos] = s_o;
  for (int k = 0; k <= K; ++k) {
    tr.t.push_back(t0 + k * dt);
    tr.x.push_back(x);
  }
  StageMode m;
  m.wheel = {ContactMode::Object, ContactMode::Object};
  tr.u.assign(K, u);
  tr.modes.assign(K, m);
  tr.modes[K / 2].object = ObjectMode::Slip;
  return tr;
}

TEST(LocomotionControllerTrbo1d, ObjectStateComesFromThePoseStream) {
  ObjectFixture f;
  LocomotionController ctrl(f.robot, f.params, f.cfg);
  EXPECT_TRUE(ctrl.plansObject());
  ctrl.solveNmpc(0.0, f.state);  // no sample yet
  EXPECT_EQ(ctrl.nmpc().solution().status, NmpcStatus::InvalidState);
  ctrl.setObjectPose(0.000, Eigen::Vector3d(0.10, 0.3, 0.015));
  ctrl.setObjectPose(0.004, Eigen::Vector3d(0.10, 0.3, 0.015));
  ctrl.solveNmpc(0.01, f.state);
  ASSERT_TRUE(ctrl.nmpc().solution().ok()) << ctrl.nmpc().solution().message;
  EXPECT_DOUBLE_EQ(ctrl.lastTrbState()[trbo1d::kObjectPos], 0.10);
  EXPECT_DOUBLE_EQ(ctrl.lastTrbState()[trbo1d::kVel + trbo1d::kObjectPos], 0.0);
  for (int k = 0; k < ctrl.nmpcSchedule().size(); ++k)
    EXPECT_EQ(ctrl.nmpcSchedule()[k].wheel[0], ContactMode::Object);
}

TEST(LocomotionControllerTrbo1d, TrajectoryBecomesTheReferenceAndSchedule) {
  ObjectFixture f;
  LocomotionController ctrl(f.robot, f.params, f.cfg);
  const NmpcTrajectory tr = constantTrajectory(ctrl, 0.0, 30, 0.02, 0.25);
  ASSERT_TRUE(ctrl.setTrajectory(tr));
  ctrl.setObjectPose(0.0, Eigen::Vector3d(0.2, 0, 0));
  ctrl.setObjectPose(0.004, Eigen::Vector3d(0.2, 0, 0));
  ctrl.solveNmpc(0.05, f.state);
  const NmpcReference& ref = ctrl.nmpcReference();
  const double dt = ctrl.config().nmpc.dt;
  for (int j = 0; j < ctrl.nmpcSchedule().size(); ++j) {
    const double tj = 0.05 + j * dt;
    const int k = std::min(29, static_cast<int>(std::floor(tj / 0.02 + 1e-9)));
    EXPECT_EQ(ctrl.nmpcSchedule()[j].object, tr.modes[k].object) << j;
    EXPECT_NEAR(ref.x[j][trbo1d::kObjectPos], 0.25, 1e-12);
  }
  // Bad trajectories are refused: wrong state size, slip with no wheel on the object.
  NmpcTrajectory bad = tr;
  bad.x[3].resize(28);
  EXPECT_FALSE(ctrl.setTrajectory(bad));
  bad = tr;
  bad.modes[2].wheel = {ContactMode::Ground, ContactMode::Swing};
  bad.modes[2].object = ObjectMode::Slip;
  EXPECT_FALSE(ctrl.setTrajectory(bad));
  // The TRB controller refuses TRBO-1D states.
  LocomotionController trb(f.robot, f.params);
  EXPECT_FALSE(trb.setTrajectory(tr));
}

TEST(LocomotionControllerTrbo1d, TicksWithATrajectoryDoNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  ObjectFixture f;
  LocomotionController ctrl(f.robot, f.params, f.cfg);
  ASSERT_TRUE(ctrl.setTrajectory(constantTrajectory(ctrl, 0.0, 40, 0.02, 0.0)));
  ctrl.setObjectPose(0.0, Eigen::Vector3d::Zero());
  ctrl.setObjectPose(0.004, Eigen::Vector3d::Zero());
  ctrl.solveNmpc(0.0, f.state);
  ctrl.activatePlan();
  ctrl.computeTorques(0.0, f.state);
  test::AllocationCounter counter;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.01 * k;
    ctrl.setObjectPose(t, Eigen::Vector3d(0.001 * k, 0, 0));
    ctrl.solveNmpc(t, f.state);
    ctrl.activatePlan();
    for (int i = 0; i < 8; ++i) ctrl.computeTorques(t + i * 0.00125, f.state);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(ctrl.stats().wbc_failures, 0);
}

}  // namespace
}  // namespace pedi
