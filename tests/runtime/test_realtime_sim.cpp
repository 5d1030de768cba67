// The whole controller side in wall-clock time (RealtimeRunner: estimator 1 kHz, WBC 800 Hz,
// NMPC on its thread) against the MuJoCo robot played by WallClockRobot on another thread,
// through the in-process link: the robot balances, the loops keep their deadlines, the
// per-tick path does not allocate, and a stop (or a signal) ends with the damping command.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include "common/alloc_counter.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/runtime/clock.hpp"
#include "pedi/runtime/realtime_runner.hpp"
#include "pedi/runtime/shutdown_signal.hpp"
#include "pedi/sim/mujoco_sim.hpp"
#include "pedi/sim/wall_clock_robot.hpp"
#include "pedi/transport/in_process_link.hpp"

namespace pedi::runtime {
namespace {

// Decided before the first run, for a loaded 2-core CI machine where the simulator, the
// control loop and the NMPC share the cores: at most this fraction of ticks may end after
// their next release.
constexpr double kMaxMissFraction = 0.2;

/// Robot, scene, controller, estimator, guard, link, simulated robot and runner.
struct RealtimeRig {
  rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(sim::sceneFile("tron1.urdf"));
  LocomotionConfig cfg = LocomotionConfig::tron1();
  std::unique_ptr<sim::MujocoSim> sim;
  std::unique_ptr<LocomotionController> ctrl;
  std::unique_ptr<StateEstimator> est;
  std::unique_ptr<hw::tron1::JointMap> map;
  std::unique_ptr<hw::tron1::SafetyGuard> guard;
  transport::InProcessLink link{0.02};
  std::unique_ptr<sim::WallClockRobot> robot_sim;
  std::unique_ptr<RealtimeRunner> runner;
  Eigen::Vector3d p0;

  RealtimeRig() {
    sim = std::make_unique<sim::MujocoSim>(sim::sceneFile("scene_flat.xml"), robot);
    sim->reset(sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m));
    ctrl = std::make_unique<LocomotionController>(robot, rbd::trbParamsFromUrdf(robot), cfg);
    est = std::make_unique<StateEstimator>(robot);
    q.resize(robot.nq());
    v.resize(robot.nv());
    sim->trueState(q, v);
    p0 = q.head<3>();
    est->reset(q.head<3>(), v.head<3>());
    map = std::make_unique<hw::tron1::JointMap>(robot);
    hw::tron1::SafetyConfig safety;
    safety.soft_start_s = 0.0;  // the controller holds the robot from its first tick
    // the state comes at 1 kHz on another thread: tolerate a few late ones before damping
    safety.max_stale_cycles = 20;
    guard = std::make_unique<hw::tron1::SafetyGuard>(robot, *map, safety);
    sim::WallClockRobotConfig rc;
    rc.policy = {75, -1};  // real time where permitted, like the robot's own computer
    robot_sim = std::make_unique<sim::WallClockRobot>(*sim, *map, link.robotEnd(), rc);
    RealtimeConfig rt;
    rt.handle_signals = true;
    rt.lock_memory = false;  // not the whole test process (the figures do not depend on it here)
    runner = std::make_unique<RealtimeRunner>(link.controllerEnd(), *map, *est, *ctrl, *guard, rt);
  }
  double height() {  // no allocation: sampled inside the counted run
    sim->trueState(q, v);
    return q[2];
  }
  double excursion() {
    sim->trueState(q, v);
    return (q.head<2>() - p0.head<2>()).norm();
  }
  Eigen::VectorXd q, v;
};

void expectDamping(const hw::tron1::RobotCmd& c, double kd) {
  for (int i = 0; i < hw::tron1::kNumMotors; ++i) {
    EXPECT_EQ(c.Kp[i], 0.0f) << i;
    EXPECT_FLOAT_EQ(c.Kd[i], static_cast<float>(kd)) << i;
    EXPECT_EQ(c.tau[i], 0.0f) << i;
    EXPECT_EQ(c.dq[i], 0.0f) << i;
  }
}

TEST(RealtimeRunner, BalancesFiveWallSecondsWithinTheMissBoundAndWithoutAllocating) {
  clearShutdownRequest();
  RealtimeRig rig;
  rig.robot_sim->start();
  rig.runner->start();
  std::printf("%s\n", rig.runner->policyMessage().c_str());
  ASSERT_TRUE(rig.runner->runFor(1.0));  // warm-up: first state, first plans
  test::AllocationCounter allocs;
  double min_z = rig.height();
  for (int i = 0; i < 8; ++i) {  // 4 s more, the height sampled between the 0.5 s pieces
    ASSERT_TRUE(rig.runner->runFor(0.5));
    min_z = std::min(min_z, rig.height());
  }
  const std::size_t n_alloc = allocs.count();
  rig.runner->shutdown();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  rig.robot_sim->stop();
  rig.runner->printReport(stdout);
  const RealtimeReport r = rig.runner->report();
  std::printf("sim: %.2f s simulated, %ld commands, deadline misses %ld of %ld\n", rig.sim->time(),
              rig.robot_sim->commandsReceived(), rig.robot_sim->schedule().deadlineMisses(),
              rig.robot_sim->schedule().ticks());

  EXPECT_GT(min_z, 0.8) << "sagged or fell";
  EXPECT_LT(rig.excursion(), 0.1);
  EXPECT_GT(rig.sim->time(), 2.5);  // the simulator ran (it falls behind when its ticks are late)
  EXPECT_EQ(r.damping_ticks, 0);
  EXPECT_EQ(r.estimator_rejects, 0);
  EXPECT_GT(r.nmpc_solves, 100);  // of ~500 at 100 Hz: the planner thread ran
  EXPECT_LT(static_cast<double>(r.estimator.deadline_misses) / r.estimator.ticks, kMaxMissFraction);
  EXPECT_LT(static_cast<double>(r.wbc.deadline_misses) / r.wbc.ticks, kMaxMissFraction);
  EXPECT_GT(r.estimator.ticks, 4000);  // of 5000 (skipped releases are not ticks)
  EXPECT_GT(r.wbc.ticks, 3200);        // of 4000
  if (test::allocationCountingAvailable()) {
    EXPECT_EQ(n_alloc, 0u);
  }
  // the damping command is the last one the robot received
  expectDamping(rig.robot_sim->lastCommand(), rig.guard->config().damping_kd);
}

TEST(RealtimeRunner, SigtermEndsTheRunAndDampingIsSentLast) {
  clearShutdownRequest();
  RealtimeRig rig;
  rig.robot_sim->start();
  rig.runner->start();
  std::thread killer([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    std::raise(SIGTERM);
  });
  const std::int64_t t0 = monotonicNowNs();
  const bool completed = rig.runner->runFor(10.0);
  const double ran_s = (monotonicNowNs() - t0) * 1e-9;
  killer.join();
  rig.runner->shutdown();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  rig.robot_sim->stop();
  EXPECT_FALSE(completed);
  EXPECT_EQ(shutdownSignal(), SIGTERM);
  EXPECT_LT(ran_s, 2.0);
  EXPECT_GT(rig.runner->report().commands_published, 300);
  expectDamping(rig.robot_sim->lastCommand(), rig.guard->config().damping_kd);
  expectDamping(rig.runner->lastCommand(), rig.guard->config().damping_kd);
  clearShutdownRequest();
  removeShutdownHandlers();
}

TEST(RealtimeRunner, WithoutAStateItSendsOnlyDamping) {
  clearShutdownRequest();
  RealtimeRig rig;  // the simulated robot is not started: no state ever arrives
  transport::InProcessLink& link = rig.link;
  rig.runner->start();
  ASSERT_TRUE(rig.runner->runFor(0.1));
  hw::tron1::RobotCmd c;
  EXPECT_EQ(link.robotEnd().receiveCommand(c), transport::ReceiveStatus::New);
  expectDamping(c, rig.guard->config().damping_kd);
  const RealtimeReport r = rig.runner->report();
  EXPECT_EQ(r.states_received, 0);
  EXPECT_EQ(r.no_state_ticks, r.wbc.ticks);
  EXPECT_EQ(rig.ctrl->stats().wbc_ticks, 0);
  rig.runner->shutdown();
  removeShutdownHandlers();
}

}  // namespace
}  // namespace pedi::runtime
