// The locomotion controller with the TRBO-1D NMPC closed around the MuJoCo robot standing with
// both wheels on a 4 kg board (scene_scooting.xml), the board's pose streamed at 250 Hz. The
// bounds were set before the first run: standing on a free board must look like standing on
// the ground (no fall, the board kept still by the stick schedule), and the NMPC's object state
// must be the board's measured one, also when the stream carries the object observer's estimate.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "sim/closed_loop_rig.hpp"

namespace pedi {
namespace {

constexpr double kBoardHalfHeight = 0.015;  // scene_scooting.xml's board

double tilt(const Eigen::VectorXd& q) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized()).angle();
}

void boardRig(test::ClosedLoopRig& r, const Eigen::Vector3d& axis_W) {
  r.params.object_mass_kg = 4.0;
  r.params.wheel_on_object = {true, true};
  r.params.object_axis_W = axis_W;
  r.cfg.nmpc.model = NmpcModel::Trbo1d;
  r.cfg.nmpc.limits.object_top_height = 2.0 * kBoardHalfHeight;
  r.cfg.initial_wheel_modes = {ContactMode::Object, ContactMode::Object};
  r.loop_cfg.object_body = "object";
  r.stand_height_m = 2.0 * kBoardHalfHeight;
  r.place_objects = [](sim::MujocoSim& s) {
    s.setBodyPosition("object", Eigen::Vector3d(0.0, 0.0, kBoardHalfHeight));
  };
}

TEST(ObjectClosedLoop, StandsOnAFreeBoardWithTheTrbo1dNmpc) {
  for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    test::ClosedLoopRig r;
    boardRig(r, axis);
    r.start("scene_scooting.xml");
    const double z0 = r.q[2];
    const Eigen::Vector3d board0 = r.sim->bodyState("object").position_W;
    double drop = 0.0, worst_tilt = 0.0, worst_s_err = 0.0;
    r.run(3.0, [&](double t) {
      drop = std::max(drop, z0 - r.q[2]);
      worst_tilt = std::max(worst_tilt, tilt(r.q));
      if (t > 0.1 && r.ctrl->stats().nmpc_solves > 0)
        worst_s_err =
            std::max(worst_s_err, std::abs(r.ctrl->lastTrbState()[trbo1d::kObjectPos] -
                                           axis.dot(r.sim->bodyState("object").position_W)));
    });
    const Eigen::Vector3d board = r.sim->bodyState("object").position_W;
    EXPECT_LT(drop, 0.02) << "axis " << axis.transpose();
    EXPECT_LT(worst_tilt, 0.2);
    EXPECT_LT((board - board0).head<2>().norm(), 0.005) << "the board moved";
    EXPECT_LT(worst_s_err, 0.005) << "NMPC object state vs. the board";
    EXPECT_EQ(r.ctrl->stats().wbc_failures, 0);
    EXPECT_LT(r.ctrl->stats().nmpc_failures, r.ctrl->stats().nmpc_solves / 20);
    EXPECT_LT(r.v.head<3>().norm(), 0.05);
  }
}

TEST(ObjectClosedLoop, StandsOnTheBoardOnTheObjectObserverInsteadOfTheTruth) {
  // The same stand, the controller on the state estimate (tron1 sensor noise) and the stream
  // fed by the object observer (ClosedLoopConfig::observe_object) instead of the board's pose.
  // With both wheels on the board no wheel ties the base to the ground, so the observer runs on
  // its model alone (NoContact): the board held by its ground friction.
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  test::ClosedLoopRig r;
  boardRig(r, axis);
  r.sim_cfg.noise = sim::SensorNoise::tron1();
  r.loop_cfg.use_estimator = true;
  r.loop_cfg.object_state_body = "object";
  r.loop_cfg.observe_object = true;
  r.loop_cfg.object_observer.axis_W = axis;
  r.loop_cfg.object_observer.object_mass_kg = r.params.object_mass_kg;
  r.start("scene_scooting.xml");
  const double z0 = r.q[2];
  const Eigen::Vector3d board0 = r.sim->bodyState("object").position_W;
  double drop = 0.0, worst_s_err = 0.0;
  r.run(3.0, [&](double t) {
    drop = std::max(drop, z0 - r.q[2]);
    if (t > 0.1 && r.ctrl->stats().nmpc_solves > 0)
      worst_s_err =
          std::max(worst_s_err, std::abs(r.ctrl->lastTrbState()[trbo1d::kObjectPos] -
                                         axis.dot(r.sim->bodyState("object").position_W)));
  });
  ASSERT_NE(r.loop->objectObserver(), nullptr);
  EXPECT_TRUE(r.loop->objectState().observed);
  EXPECT_EQ(r.loop->objectState().status, ObjectObserverStatus::NoContact);
  EXPECT_LT(drop, 0.02);
  EXPECT_LT((r.sim->bodyState("object").position_W - board0).head<2>().norm(), 0.005);
  EXPECT_LT(worst_s_err, 0.005) << "NMPC object state (observed) vs. the board";
  EXPECT_EQ(r.ctrl->stats().wbc_failures, 0);
  EXPECT_LT(r.ctrl->stats().nmpc_failures, r.ctrl->stats().nmpc_solves / 20);
}

TEST(ObjectClosedLoop, WithoutTheObjectStreamTheNmpcReportsAnInvalidState) {
  test::ClosedLoopRig r;
  boardRig(r, Eigen::Vector3d::UnitX());
  r.loop_cfg.object_body.clear();
  r.start("scene_scooting.xml");
  r.run(0.2, [](double) {});
  EXPECT_EQ(r.ctrl->stats().last_nmpc_status, NmpcStatus::InvalidState);
  EXPECT_EQ(r.ctrl->stats().nmpc_failures, r.ctrl->stats().nmpc_solves);
  EXPECT_GT(r.ctrl->stats().no_plan_ticks, 0);
  EXPECT_GT(r.q[2], 0.7) << "the hold pose keeps it up";
}

}  // namespace
}  // namespace pedi
