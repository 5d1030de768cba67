// Lateral sliding in MuJoCo (paper Sec. VI-B): the right wheel on the 1 kg object of
// scene_desk.xml (away from the desk), the left one on the ground; the lateral-slide planner's
// push-and-pull plan, lifted to the TRBO-1D NMPC's trajectory, tracked by the locomotion
// controller with the object's pose streamed at 250 Hz. The bounds were set before the first
// run: the object must travel the commanded distance away and back to within 2 cm (a quarter of
// it), the robot must stay up, and the WBC must not fail. The object observer runs alongside
// (ClosedLoopConfig::run_object_observer, the estimator on Tron1's sensor noise) without feeding
// the controllers; its bounds are loose (docs/lateral_sliding.md: it overestimates the slide):
// never LostTrack, velocity error below 0.05 m/s RMS, position error below the commanded
// distance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"
#include "pedi/planner/plan_lifting.hpp"
#include "sim/closed_loop_rig.hpp"

namespace pedi {
namespace {

constexpr double kObjectHalfHeight = 0.01;  // scene_desk.xml's object
constexpr double kDistance = 0.08;          // pushed away, then pulled back [m]
constexpr double kTolerance = 0.02;         // on both [m]

double tilt(const Eigen::VectorXd& q) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized()).angle();
}

void slideRig(test::ClosedLoopRig& r, const Eigen::Vector3d& object_W) {
  r.params.object_mass_kg = 1.0;
  r.params.wheel_on_object = {false, true};
  r.params.object_axis_W = Eigen::Vector3d::UnitY();
  r.cfg.nmpc.model = NmpcModel::Trbo1d;
  r.cfg.nmpc.limits.object_top_height = 2.0 * kObjectHalfHeight;
  r.cfg.initial_wheel_modes = {ContactMode::Ground, ContactMode::Object};
  r.loop_cfg.object_body = "object";
  r.loop_cfg.object_state_body = "object";
  r.loop_cfg.run_object_observer = true;
  r.loop_cfg.object_observer.axis_W = r.params.object_axis_W;
  r.loop_cfg.object_observer.object_mass_kg = r.params.object_mass_kg;
  r.sim_cfg.noise = sim::SensorNoise::tron1();
  r.stand_height_m = 2.0 * kObjectHalfHeight;
  r.place_objects = [object_W](sim::MujocoSim& s) { s.setBodyPosition("object", object_W); };
}

TEST(LateralSlideClosedLoop, PushesTheObjectAwayAndPullsItBack) {
  // Where the right wheel stands: put the object's centre under it, the robot on top.
  Eigen::Vector3d object_W;
  {
    test::ClosedLoopRig probe;
    probe.start("scene_desk.xml");
    object_W = probe.sim->sitePosition("wheel_R_centre");
    object_W.z() = kObjectHalfHeight;
  }
  test::ClosedLoopRig r;
  slideRig(r, object_W);
  r.start("scene_desk.xml");
  // Left wheel: 2 cm drop onto the ground; settle.
  r.run(1.5, [](double) {});
  ASSERT_GT(r.ctrl->stats().nmpc_solves, 0);
  const double z_settled = r.q[2];

  // Plan from the measured state (at rest), lift, hand over.
  LateralSlideProblem pr = LateralSlideProblem::pushAndPull(kDistance, kDistance, 0.8, 0.02);
  pr.params = r.params;
  NmpcTrajectory traj;
  const LateralSlidePlan plan =
      planLateralSlideFrom(r.ctrl->lastTrbState(), pr, r.sim->time(), traj);
  ASSERT_TRUE(plan.ok()) << plan.message;
  ASSERT_TRUE(r.ctrl->setTrajectory(traj));

  const double y0 = r.sim->bodyState("object").position_W.y();
  const double away = pr.awayDirection();
  double pushed = 0.0, drop = 0.0, worst_tilt = 0.0, se_v = 0.0, max_p = 0.0;
  long samples = 0, lost = 0;
  r.run(pr.duration() + 1.0, [&](double) {
    const sim::BodyState b = r.sim->bodyState("object");
    pushed = std::max(pushed, away * (b.position_W.y() - y0));
    const ObjectObserverOutput& o = r.loop->objectObserver()->output();
    se_v += std::pow(o.velocity_mps - b.velocity_W.y(), 2);
    max_p = std::max(max_p, std::abs(o.position_m - b.position_W.y()));
    lost += o.status == ObjectObserverStatus::LostTrack;
    ++samples;
    drop = std::max(drop, z_settled - r.q[2]);
    worst_tilt = std::max(worst_tilt, tilt(r.q));
  });
  const double back = away * (r.sim->bodyState("object").position_W.y() - y0);
  RecordProperty("pushed_m", std::to_string(pushed));
  RecordProperty("final_offset_m", std::to_string(back));
  EXPECT_NEAR(pushed, kDistance, kTolerance);
  EXPECT_NEAR(back, 0.0, kTolerance);
  EXPECT_LT(drop, 0.05);
  EXPECT_LT(worst_tilt, 0.3);
  EXPECT_EQ(r.ctrl->stats().wbc_failures, 0);
  EXPECT_LT(r.ctrl->stats().nmpc_failures, r.ctrl->stats().nmpc_solves / 20);

  const double rms_v = std::sqrt(se_v / samples);
  RecordProperty("observer_rms_velocity_error_mps", std::to_string(rms_v));
  RecordProperty("observer_max_position_error_m", std::to_string(max_p));
  EXPECT_FALSE(r.loop->objectState().observed) << "alongside: the controllers stay on the truth";
  EXPECT_EQ(lost, 0);
  EXPECT_LT(rms_v, 0.05);
  EXPECT_LT(max_p, kDistance);
}

}  // namespace
}  // namespace pedi
