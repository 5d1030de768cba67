// A scooting plan lifted to the TRBO-1D NMPC's reference: the lifted knots satisfy the 3D model's
// own semi-implicit Euler step (Trbo1dModel, independent of the planar model the planner used)
// to the planner's constraint tolerance, the wheels roll on the moving board in the 3D contact
// kinematics, the schedule is the plan's, and the inverse map returns the plan's states.
#include <gtest/gtest.h>

#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"
#include "pedi/planner/plan_lifting.hpp"
#include "pedi/planner/scooting_planner.hpp"

namespace pedi {
namespace {

// Tron1 made laterally symmetric with a product-free torso inertia: the planar model is then the
// 3D model's exact restriction (docs/model.md), so the lift must reproduce the 3D dynamics.
TrbParams planarCompatible(TrbParams p) {
  for (auto* v : {&p.abad_point_B, &p.wheel_centre_stance_B}) {
    (*v)[1] = (*v)[0];
    (*v)[1].y() = -(*v)[0].y();
  }
  p.wheel_lateral_offset_m[1] = -p.wheel_lateral_offset_m[0];
  const Eigen::Vector3d principal = p.torso_inertia_B.diagonal();
  p.torso_inertia_B = principal.asDiagonal();
  return p;
}

struct Lifted {
  ScootingProblem problem = ScootingProblem::scootingCycle();
  ScootingPlan plan;
  NmpcTrajectory ref;
  SagittalFrame frame;
};

Lifted liftCycle(double yaw) {
  Lifted l;
  l.problem.params = planarCompatible(l.problem.params);
  l.frame.yaw_rad = yaw;
  l.frame.origin_W = Eigen::Vector3d(0.4, -0.3, 0.0);
  l.problem.params.object_axis_W = l.frame.heading();
  l.problem.x_init = ScootingProblem::standingState(l.problem.params, 0.03);
  l.plan = ScootingPlanner().plan(l.problem);
  if (l.plan.ok()) {
    EXPECT_EQ(liftScootingPlan(l.plan, l.problem, l.frame, NmpcModel::Trbo1d, 2.0, l.ref), "");
  }
  return l;
}

TEST(PlanLifting, LiftedPlanSatisfiesTheTrbo1dDynamicsAndContacts) {
  const Lifted l = liftCycle(0.7);
  ASSERT_TRUE(l.plan.ok()) << l.plan.message;
  ASSERT_EQ(l.ref.check(trbo1d::kNx, trbo1d::kNu), std::string());
  const TrbParams& p = l.problem.params;
  Trbo1dModel model(p);
  const double tol = 1e-5;  // ten times the planner's constraint_tol, its own post-check
  const double mu_o = l.problem.limits.mu_object_ground, g = p.gravity_mps2;
  int slips = 0;
  for (int k = 0; k < l.ref.numIntervals(); ++k) {
    const Eigen::VectorXd& x = l.ref.x[k];
    const Eigen::VectorXd& u = l.ref.u[k];
    const double h = l.ref.t[k + 1] - l.ref.t[k];
    EXPECT_NEAR(l.ref.t[k], 2.0 + l.plan.t[k], 1e-12);
    const Trbo1dModel::State xn = model.step(x, u, h);
    EXPECT_LT((xn - l.ref.x[k + 1]).lpNorm<Eigen::Infinity>(), tol) << "interval " << k;
    // Contacts in 3D: each wheel's contact point moves with the board (rolling on it), its
    // force inside the wheel-board cone, and the board's Coulomb law with N from both wheels.
    const Eigen::VectorXd& x1 = l.ref.x[k + 1];
    const double v_o = x1[trbo1d::kVel + trbo1d::kObjectPos];
    double lz = 0.0, lx = 0.0;
    for (int i = 0; i < 2; ++i) {
      const WheelContactFrame c = model.contact(x1, i);
      EXPECT_LT((c.v_contact_world - v_o * p.object_axis_W).norm(), tol) << k << " wheel " << i;
      const Eigen::Vector3d lam = u.segment<3>(trb::grf(i));
      EXPECT_LE(std::abs(lam.dot(p.object_axis_W)), l.problem.limits.mu_wheel_object * lam.z());
      lz += lam.z();
      lx += lam.dot(p.object_axis_W);
    }
    const double N = lz + p.object_mass_kg * g, f_o = u[trbo1d::kObjectFriction];
    const StageMode& m = l.ref.modes[k];
    EXPECT_EQ(m.wheel[0], ContactMode::Object);
    EXPECT_EQ(m.wheel[1], ContactMode::Object);
    EXPECT_EQ(m.object == ObjectMode::Slip, static_cast<bool>(l.plan.slip[k]));
    if (m.object == ObjectMode::Slip) {
      ++slips;
      EXPECT_NEAR(f_o, -m.slide_direction * mu_o * N, tol * N);
    } else {
      EXPECT_LE(std::abs(f_o), mu_o * N + tol);
      EXPECT_NEAR(v_o, 0.0, tol);
    }
    // The board's own equation m_o a_o = f_o - e_o . lambda in the lifted numbers.
    const double a_o = (v_o - x[trbo1d::kVel + trbo1d::kObjectPos]) / h;
    EXPECT_NEAR(p.object_mass_kg * a_o, f_o - lx, 1e-4 * (1.0 + std::abs(f_o)));
  }
  EXPECT_GT(slips, 0);
}

TEST(PlanLifting, InverseMapReturnsThePlanAndTrbDropsTheObject) {
  const Lifted l = liftCycle(-2.0);
  ASSERT_TRUE(l.plan.ok()) << l.plan.message;
  for (int k = 0; k <= l.plan.numIntervals(); ++k) {
    const Eigen::Matrix<double, 14, 1> xs = sagittalStateOf(l.ref.x[k], l.frame);
    EXPECT_LT((xs - l.plan.x.col(k)).lpNorm<Eigen::Infinity>(), 1e-12) << k;
  }
  NmpcTrajectory trb;
  ASSERT_EQ(liftScootingPlan(l.plan, l.problem, l.frame, NmpcModel::Trb, 0.0, trb), "");
  ASSERT_EQ(trb.check(trb::kNx, trb::kNu), std::string());
  for (int k = 0; k <= l.plan.numIntervals(); ++k) {
    EXPECT_LT((trb.x[k].head<trb::kNq>() - l.ref.x[k].head<trb::kNq>()).norm(), 1e-12);
    EXPECT_LT((trb.x[k].tail<trb::kNq>() - l.ref.x[k].segment<trb::kNq>(trbo1d::kVel)).norm(),
              1e-12);
  }
  for (const StageMode& m : trb.modes) EXPECT_EQ(m.object, ObjectMode::Stick);
}

TEST(PlanLifting, RefusesWhatItCannotLift) {
  Lifted l = liftCycle(0.0);
  ASSERT_TRUE(l.plan.ok());
  NmpcTrajectory out;
  SagittalFrame turned = l.frame;
  turned.yaw_rad = 0.5;  // the heading is no longer the slide axis
  EXPECT_NE(liftScootingPlan(l.plan, l.problem, turned, NmpcModel::Trbo1d, 0.0, out), "");
  ScootingPlan failed = l.plan;
  failed.status = PlannerStatus::Infeasible;
  EXPECT_NE(liftScootingPlan(failed, l.problem, l.frame, NmpcModel::Trbo1d, 0.0, out), "");
  ScootingProblem other = l.problem;
  other.phases.pop_back();
  EXPECT_NE(liftScootingPlan(l.plan, other, l.frame, NmpcModel::Trbo1d, 0.0, out), "");
}

// A lateral slide on planarCompatible Tron1 with the stance pitch made zero (wheels straight
// below the torso COM): the frontal model is then the 3D model restricted to roll about the
// heading (a non-zero pitch would tilt the roll axis out of the frontal plane).
struct LiftedSlide {
  LateralSlideProblem problem = LateralSlideProblem::pushAndPull(0.08, 0.08, 0.6, 0.04);
  LateralSlidePlan plan;
  NmpcTrajectory ref;
  SagittalFrame frame;
};

LiftedSlide liftSlide(double yaw) {
  LiftedSlide l;
  TrbParams& p = l.problem.params;
  p = planarCompatible(p);
  for (int i = 0; i < 2; ++i) p.wheel_centre_stance_B[i].x() = 0.0;
  l.frame.yaw_rad = yaw;
  l.frame.origin_W = Eigen::Vector3d(-0.2, 0.5, 0.0);
  p.object_axis_W = l.frame.lateral();
  l.problem.x_init = LateralSlideProblem::standingState(p, l.problem.object_wheel, 0.02);
  l.plan = LateralSlidePlanner().plan(l.problem);
  if (l.plan.ok()) {
    EXPECT_EQ(liftLateralSlidePlan(l.plan, l.problem, l.frame, NmpcModel::Trbo1d, 1.0, l.ref), "");
  }
  return l;
}

TEST(PlanLifting, LiftedLateralSlideSatisfiesTheTrbo1dDynamicsAndContacts) {
  const LiftedSlide l = liftSlide(0.9);
  ASSERT_TRUE(l.plan.ok()) << l.plan.message;
  ASSERT_EQ(l.ref.check(trbo1d::kNx, trbo1d::kNu), std::string());
  const TrbParams& p = l.problem.params;
  Trbo1dModel model(p);
  const double tol = 1e-5;  // ten times the planner's constraint_tol, its own post-check
  const double mu_o = l.problem.limits.mu_object_ground, g = p.gravity_mps2;
  const int ow = l.problem.object_wheel;
  int slips = 0;
  for (int k = 0; k < l.ref.numIntervals(); ++k) {
    const Eigen::VectorXd& x = l.ref.x[k];
    const Eigen::VectorXd& u = l.ref.u[k];
    const double h = l.ref.t[k + 1] - l.ref.t[k];
    EXPECT_NEAR(l.ref.t[k], 1.0 + l.plan.t[k], 1e-12);
    const Trbo1dModel::State xn = model.step(x, u, h);
    EXPECT_LT((xn - l.ref.x[k + 1]).lpNorm<Eigen::Infinity>(), tol) << "interval " << k;
    // In 3D: the object wheel's contact point moves with the object, the other one stands.
    const Eigen::VectorXd& x1 = l.ref.x[k + 1];
    const double v_o = x1[trbo1d::kVel + trbo1d::kObjectPos];
    EXPECT_LT((model.contact(x1, ow).v_contact_world - v_o * p.object_axis_W).norm(), tol) << k;
    EXPECT_LT(model.contact(x1, 1 - ow).v_contact_world.norm(), tol) << k;
    const Eigen::Vector3d lam = u.segment<3>(trb::grf(ow));
    const double N = lam.z() + p.object_mass_kg * g, f_o = u[trbo1d::kObjectFriction];
    const StageMode& m = l.ref.modes[k];
    EXPECT_EQ(m.wheel[ow], ContactMode::Object);
    EXPECT_EQ(m.wheel[1 - ow], ContactMode::Ground);
    EXPECT_EQ(m.object == ObjectMode::Slip, static_cast<bool>(l.plan.slip[k]));
    if (m.object == ObjectMode::Slip) {
      ++slips;
      EXPECT_NEAR(f_o, -m.slide_direction * mu_o * N, tol * N);
    } else {
      EXPECT_LE(std::abs(f_o), mu_o * N + tol);
      EXPECT_NEAR(v_o, 0.0, tol);
    }
    const double a_o = (v_o - x[trbo1d::kVel + trbo1d::kObjectPos]) / h;
    EXPECT_NEAR(p.object_mass_kg * a_o, f_o - lam.dot(p.object_axis_W),
                1e-4 * (1.0 + std::abs(f_o)));
  }
  EXPECT_GT(slips, 0);
}

TEST(PlanLifting, LateralSlideInverseMapAndRefusals) {
  const LiftedSlide l = liftSlide(-0.4);
  ASSERT_TRUE(l.plan.ok()) << l.plan.message;
  for (int k = 0; k <= l.plan.numIntervals(); ++k)
    EXPECT_LT((frontalStateOf(l.ref.x[k], l.frame) - l.plan.x.col(k)).lpNorm<Eigen::Infinity>(),
              1e-12)
        << k;
  NmpcTrajectory out;
  SagittalFrame turned = l.frame;
  turned.yaw_rad += 0.5;  // the lateral axis is no longer the slide axis
  EXPECT_NE(liftLateralSlidePlan(l.plan, l.problem, turned, NmpcModel::Trbo1d, 0.0, out), "");
  EXPECT_EQ(liftLateralSlidePlan(l.plan, l.problem, turned, NmpcModel::Trb, 0.0, out), "");
  LateralSlidePlan failed = l.plan;
  failed.status = PlannerStatus::MaxIterations;
  EXPECT_NE(liftLateralSlidePlan(failed, l.problem, l.frame, NmpcModel::Trbo1d, 0.0, out), "");
}

TEST(PlanLifting, PlansALateralSlideFromAMeasuredState) {
  const LiftedSlide l = liftSlide(0.3);
  ASSERT_TRUE(l.plan.ok()) << l.plan.message;
  Eigen::VectorXd x = l.ref.x[0];
  x[trbo1d::kVel + trb::kTorsoPos + 1] = 0.05;  // measured rates: the plan starts at rest
  NmpcTrajectory out;
  const LateralSlidePlan plan = planLateralSlideFrom(x, l.problem, 3.0, out);
  ASSERT_TRUE(plan.ok()) << plan.message;
  ASSERT_EQ(out.check(trbo1d::kNx, trbo1d::kNu), std::string());
  EXPECT_NEAR(out.t[0], 3.0, 1e-12);
  // the first knot is the measured configuration (x is a lifted state, so its places along the
  // heading are the stance ones the lift uses), at rest
  EXPECT_LT((out.x[0].head<trbo1d::kNq>() - x.head<trbo1d::kNq>()).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT(out.x[0].tail<trbo1d::kNq>().lpNorm<Eigen::Infinity>(), 1e-12);
  Eigen::VectorXd bad = x;
  bad[trb::kTorsoPos] = NAN;
  EXPECT_EQ(planLateralSlideFrom(bad, l.problem, 0.0, out).status, PlannerStatus::InvalidInput);
}

}  // namespace
}  // namespace pedi
