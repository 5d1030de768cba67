// The object observer on the MuJoCo robot: the right wheel steps onto the 4 kg board of
// scene_scooting and balances there while (1) an applied force pushes the board forth and back
// along x, (2) the wheel/board friction drops to 0.05 and an extra wheel torque spins the wheel
// on the board. The controller runs on the state estimator (ClosedLoopConfig::use_estimator),
// the runner's observe_object switch runs the observer; its estimate is compared with the
// board's true motion. Bounds were written before the first run.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

#include "pedi/estimation/object_observer.hpp"
#include "pedi/estimation/wheel_odometry.hpp"
#include "sim/closed_loop_rig.hpp"

namespace pedi {
namespace {

constexpr int kWheel = 1;  // the right wheel stands on the board

struct BoardRig : test::ClosedLoopRig {
  int board = -1, wheel_dof = -1, pair = -1;

  BoardRig() {
    sim_cfg.noise = sim::SensorNoise::tron1();
    cfg.nmpc.limits.object_top_height = 0.03;
    loop_cfg.use_estimator = true;
    loop_cfg.object_state_body = "object";
    loop_cfg.observe_object = true;
    loop_cfg.object_observer.axis_W = Eigen::Vector3d::UnitX();
    loop_cfg.object_observer.object_mass_kg = 4.0;
    loop_cfg.object_observer.friction_object_ground = 0.3;
    start("scene_scooting.xml");
    mjModel* m = sim->model();
    board = mj_name2id(m, mjOBJ_BODY, "object");
    wheel_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "wheel_R_Joint")];
    pair = mj_name2id(m, mjOBJ_PAIR, "wheel_R_object");
  }

  /// The right wheel steps 0.15 m out onto the board at 3.0-3.3 s; the controller holds it there.
  void command() {
    LocomotionCommand c;
    c.step.wheel = kWheel;
    c.step.lift_time_s = 3.0;
    c.step.touchdown_time_s = 3.3;
    c.step.lateral_offset_m = -0.15;
    c.step.landing_mode = ContactMode::Object;
    ctrl->setCommand(c);
  }
  void push(double force_N) { sim->data()->xfrc_applied[6 * board] = force_N; }
};

struct ObserverErrors {
  double rms_velocity_mps = 0.0, max_velocity_mps = 0.0, end_position_m = 0.0;
  double board_travel_m = 0.0, board_speed_max_mps = 0.0;
  long tracking = 0, lost = 0, samples = 0;
};

TEST(ObjectObserverSim, TracksTheBoardPushedUnderTheWheel) {
  BoardRig r;
  WheelOdometry odo(r.robot, r.cfg.wbc.wheel_frames, r.cfg.wbc.wheel_radius_m);
  const double x0 = r.sim->bodyState("object").position_W.x();
  ObserverErrors e;
  double se = 0.0, se_creep = 0.0, min_z = 1.0;
  long lost_before = -1;
  r.run(10.0, [&](double t) {
    r.command();
    // 5.5-9.5 s: a hand pulls the board along x through a spring-damper to a target that moves
    // 0.1 m forward and back, 0.1 (1 - cos(pi (t - 5.5) / 2)) / 2 (ground friction ~ 45 N).
    if (t >= 5.5 && t < 9.5) {
      const double w = M_PI / 2.0, x_des = x0 + 0.05 * (1.0 - std::cos(w * (t - 5.5)));
      const double v_des = 0.05 * w * std::sin(w * (t - 5.5));
      const sim::BodyState b = r.sim->bodyState("object");
      r.push(3000.0 * (x_des - b.position_W.x()) + 300.0 * (v_des - b.velocity_W.x()));
    } else {
      r.push(0.0);
    }
    min_z = std::min(min_z, r.q[2]);
    if (t < 5.0) return;
    if (lost_before < 0) lost_before = r.loop->objectObserver()->output().lost_track_events;
    const sim::BodyState b = r.sim->bodyState("object");
    const sim::ObjectAxisState& o = r.loop->objectState();
    const double ev = o.velocity_mps - b.velocity_W.x();
    se += ev * ev;
    // What the measurement can see: the true contact point's velocity against the board's.
    odo.compute(r.q, r.v);
    se_creep += std::pow((r.v.head<3>() - odo.baseVelocity(kWheel)).x() - b.velocity_W.x(), 2);
    e.max_velocity_mps = std::max(e.max_velocity_mps, std::abs(ev));
    e.end_position_m = o.position_m - b.position_W.x();
    e.board_travel_m = std::max(e.board_travel_m, std::abs(b.position_W.x() - x0));
    e.board_speed_max_mps = std::max(e.board_speed_max_mps, std::abs(b.velocity_W.x()));
    ++(o.status == ObjectObserverStatus::Tracking ? e.tracking : e.lost);
    ++e.samples;
  });
  e.rms_velocity_mps = std::sqrt(se / e.samples);
  const double rms_creep = std::sqrt(se_creep / e.samples);
  const long lost_events = r.loop->objectObserver()->output().lost_track_events - lost_before;
  std::printf(
      "object observer, board pushed 5.5-9.5 s: board travel %.3f m, speed up to %.3f m/s; "
      "velocity error RMS %.4f m/s (max %.3f), position error at 10 s %.4f m; steps tracking "
      "%ld, not %ld, lost-track events %ld; min base height %.3f m; true contact point vs "
      "board RMS %.4f m/s\n",
      e.board_travel_m, e.board_speed_max_mps, e.rms_velocity_mps, e.max_velocity_mps,
      e.end_position_m, e.tracking, e.lost, lost_events, min_z, rms_creep);
  RecordProperty("rms_contact_creep_mps", std::to_string(rms_creep));
  RecordProperty("rms_velocity_mps", std::to_string(e.rms_velocity_mps));
  RecordProperty("end_position_error_m", std::to_string(e.end_position_m));
  EXPECT_GT(min_z, 0.6) << "fell";
  EXPECT_GT(e.board_travel_m, 0.05) << "the board did not move: the test proves nothing";
  EXPECT_LT(e.rms_velocity_mps, 0.03);
  EXPECT_LT(std::abs(e.end_position_m), 0.05);
  EXPECT_EQ(lost_events, 0);
}

TEST(ObjectObserverSim, ReportsLossOfTrackWhenTheWheelSlipsOnTheBoard) {
  BoardRig r;
  WheelOdometry odo(r.robot, r.cfg.wbc.wheel_frames, r.cfg.wbc.wheel_radius_m);
  double worst_slip = 0.0, lost_at = -1.0, slip_at = -1.0, max_err_lost = 0.0, min_z = 1.0;
  r.run(8.0, [&](double t) {
    r.command();
    mjModel* m = r.sim->model();
    const bool slippery = t >= 5.5 && t < 7.0;
    m->pair_friction[5 * r.pair] = m->pair_friction[5 * r.pair + 1] = slippery ? 0.05 : 1.0;
    // 6.0-6.3 s: 8 N m more on the right wheel than the controller commands.
    r.sim->data()->qfrc_applied[r.wheel_dof] = t >= 6.0 && t < 6.3 ? 8.0 : 0.0;
    min_z = std::min(min_z, r.q[2]);
    if (t < 5.5) return;
    // The true slip: the wheel's contact point relative to the board.
    odo.compute(r.q, r.v);
    const sim::BodyState b = r.sim->bodyState("object");
    const double slip = (r.v.head<3>() - odo.baseVelocity(kWheel) - b.velocity_W).x();
    worst_slip = std::max(worst_slip, std::abs(slip));
    if (slip_at < 0.0 && std::abs(slip) > 0.1) slip_at = t;
    const sim::ObjectAxisState& o = r.loop->objectState();
    if (o.status == ObjectObserverStatus::LostTrack) {
      if (lost_at < 0.0) lost_at = t;
      max_err_lost = std::max(max_err_lost, std::abs(o.velocity_mps - b.velocity_W.x()));
    }
  });
  std::printf(
      "object observer, wheel slipping on the board (friction 0.05, +8 N m at 6.0-6.3 s): slip "
      "up to %.3f m/s, over 0.1 m/s from %.4f s, LostTrack from %.4f s; velocity error while "
      "lost up to %.4f m/s; min base height %.3f m\n",
      worst_slip, slip_at, lost_at, max_err_lost, min_z);
  RecordProperty("lost_after_s", std::to_string(lost_at - slip_at));
  EXPECT_GT(min_z, 0.6) << "fell";
  ASSERT_GT(worst_slip, 0.2) << "the wheel did not slip: the test proves nothing";
  ASSERT_GT(lost_at, 0.0) << "loss of track not reported";
  EXPECT_GE(lost_at, 6.0) << "reported before the slip";
  EXPECT_LT(lost_at - slip_at, 0.05);
  EXPECT_LT(max_err_lost, 0.05);
}

TEST(ObjectObserverSim, RunnerReportsTheTruthOrNeedsTheEstimatorToObserve) {
  test::ClosedLoopRig r;
  r.loop_cfg.object_state_body = "object";
  r.start("scene_scooting.xml");
  r.run(0.1, [](double) {});
  const sim::ObjectAxisState& o = r.loop->objectState();
  EXPECT_FALSE(o.observed);
  EXPECT_NEAR(o.position_m, r.sim->bodyState("object").position_W.x(), 1e-6);  // one tick old
  EXPECT_EQ(r.loop->objectObserver(), nullptr);
  // Alongside: the observer runs on its own estimator, the controllers and objectState() on
  // the truth.
  r.loop_cfg.run_object_observer = true;
  r.start("scene_scooting.xml");
  r.run(0.1, [](double) {});
  ASSERT_NE(r.loop->objectObserver(), nullptr);
  ASSERT_NE(r.loop->estimator(), nullptr);
  EXPECT_GT(r.loop->estimator()->output().steps, 0);
  EXPECT_FALSE(r.loop->objectState().observed);
  EXPECT_NEAR(r.loop->objectState().position_m, r.sim->bodyState("object").position_W.x(), 1e-6);
  r.loop_cfg.run_object_observer = false;
  r.loop_cfg.observe_object = true;  // without use_estimator
  EXPECT_THROW(r.start("scene_scooting.xml"), std::invalid_argument);
  r.loop_cfg.use_estimator = true;
  r.loop_cfg.object_state_body = "no_such_body";
  EXPECT_THROW(r.start("scene_scooting.xml"), std::invalid_argument);
}

}  // namespace
}  // namespace pedi
