// The lateral-slide planner: its plans checked row by row by code independent of the solver and
// of the transcription (the generated step, a 3D moment balance for the hip roll), the object
// moving only while slipping, the commanded distances, limits, and status reporting.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>

#include "pedi/generated/frontal.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"

namespace {

using pedi::LateralSlidePlan;
using pedi::LateralSlidePlanner;
using pedi::LateralSlideProblem;
using pedi::PlannerStatus;
namespace fr = pedi::frontal;

constexpr double kTol = 1e-6;  // the planner's constraint_tol

// Push 0.1 m away and pull 0.1 m back; 0.8 s slides at dt = 0.04 s (70 intervals).
LateralSlideProblem pushPull() { return LateralSlideProblem::pushAndPull(0.10, 0.10, 0.8, 0.04); }

const LateralSlidePlan& pushPullPlan() {
  static const LateralSlidePlan plan = LateralSlidePlanner().plan(pushPull());
  return plan;
}

// -((p_w - p_a) x f) . e_x of the massless leg in 3D (as in test_lateral_slide_transcription).
double hipRollTorque3d(const LateralSlidePlan& plan, const pedi::TrbParams& p, int k, int leg) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(plan.x(fr::kRoll, k), Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Vector3d p_a = Eigen::Vector3d(0.0, plan.x(fr::kTorsoY, k), plan.x(fr::kTorsoZ, k)) +
                              R * p.abad_point_B[leg];
  const Eigen::Vector3d p_w(0.0, plan.x(fr::wheelY(leg), k), plan.x(fr::wheelZ(leg), k));
  const Eigen::Vector3d f(0.0, plan.u(fr::legForce(leg), k), plan.u(fr::legForce(leg) + 1, k));
  return -(p_w - p_a).cross(f).dot(R * Eigen::Vector3d::UnitX());
}

// Every row of the task, independently of the transcription, to kTol.
void expectPlanSatisfiesTheTask(const LateralSlideProblem& pr, const LateralSlidePlan& plan) {
  ASSERT_EQ(plan.numIntervals(), pr.numIntervals());
  std::array<double, pedi::generated::kNumParams> p{};
  pr.params.toArray(p.data());
  const pedi::LateralSlideLimits& L = pr.limits;
  const int ow = pr.object_wheel, gw = 1 - ow;
  const double mog = pr.params.object_mass_kg * pr.params.gravity_mps2;
  for (int k = 0; k < plan.numIntervals(); ++k) {
    // dynamics: the generated semi-implicit Euler step reproduces the next knot
    Eigen::Matrix<double, 16, 1> xn;
    const Eigen::Matrix<double, 16, 1> xk = plan.x.col(k);
    const Eigen::Matrix<double, 9, 1> uk = plan.u.col(k);
    pedi::generated::frontal_step(xk.data(), uk.data(), p.data(), plan.t[k + 1] - plan.t[k],
                                  xn.data());
    EXPECT_LT((xn - plan.x.col(k + 1)).lpNorm<Eigen::Infinity>(), kTol) << "interval " << k;
    // Coulomb law with N = lambda_z + m_o g of the object wheel
    const double N = uk[fr::grf(ow) + 1] + mog, fo = uk[fr::kObjectFriction];
    const double vo = plan.x(fr::kVel + fr::kObjectY, k + 1);
    const double d = plan.slip_direction[k];
    if (plan.slip[k]) {
      EXPECT_NEAR(fo, -d * L.mu_object_ground * N, kTol) << k;
      EXPECT_GE(d * vo, -kTol) << k;
    } else {
      EXPECT_NEAR(vo, 0.0, kTol) << k;
      EXPECT_LE(std::abs(fo), L.mu_object_ground * N + kTol) << k;
    }
    for (int i = 0; i < 2; ++i) {
      // friction cones and normal-force bounds
      const double mu = i == ow ? L.mu_wheel_object : L.mu_wheel_ground;
      const double lz = uk[fr::grf(i) + 1];
      EXPECT_LE(std::abs(uk[fr::grf(i)]), mu * lz + kTol) << k;
      EXPECT_GE(lz, L.lambda_z_min - kTol);
      EXPECT_LE(lz, L.lambda_z_max + kTol);
      // input limits: leg forces and the hip-roll torque (3D moment balance)
      EXPECT_LE(std::abs(uk[fr::legForce(i)]), L.leg_force_max + kTol);
      EXPECT_LE(std::abs(uk[fr::legForce(i) + 1]), L.leg_force_max + kTol);
      const double tau = hipRollTorque3d(plan, pr.params, k, i);
      EXPECT_LE(std::abs(tau), L.hip_roll_torque_max + kTol) << k;
      EXPECT_NEAR(plan.hip_roll_torque_Nm(i, k), tau, 1e-9);
    }
    const Eigen::VectorXd x1 = plan.x.col(k + 1);
    // the object wheel moves with the object, the ground wheel stays put
    EXPECT_NEAR(x1[fr::kVel + fr::wheelY(ow)], x1[fr::kVel + fr::kObjectY], kTol);
    EXPECT_NEAR(x1[fr::wheelY(gw)], pr.x_init[fr::wheelY(gw)], kTol);
    EXPECT_NEAR(x1[fr::wheelZ(gw)], pr.x_init[fr::wheelZ(gw)], kTol);
    EXPECT_NEAR(x1[fr::wheelZ(ow)], pr.x_init[fr::wheelZ(ow)], kTol);
    EXPECT_LE(std::abs(x1[fr::kRoll]), L.roll_max + kTol);
  }
  // at rest at the end
  EXPECT_LT(plan.x.col(plan.numIntervals()).tail<8>().lpNorm<Eigen::Infinity>(), kTol);
}

TEST(LateralSlidePlanner, PushAndPullSatisfiesDynamicsCoulombConesAndLimits) {
  const LateralSlidePlan& plan = pushPullPlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  expectPlanSatisfiesTheTask(pushPull(), plan);
  EXPECT_LE(plan.max_violation, 10 * kTol);
}

TEST(LateralSlidePlanner, ObjectMovesOnlyWhileSlippingAndByTheCommandedDistances) {
  const LateralSlideProblem pr = pushPull();
  const LateralSlidePlan& plan = pushPullPlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  double stick_motion = 0.0;
  std::vector<double> slid;  // per slip phase, along its direction
  for (int k = 0; k < plan.numIntervals(); ++k) {
    const double dy = plan.x(fr::kObjectY, k + 1) - plan.x(fr::kObjectY, k);
    if (!plan.slip[k]) {
      stick_motion = std::max(stick_motion, std::abs(dy));
      continue;
    }
    if (k == 0 || !plan.slip[k - 1]) slid.push_back(0.0);
    slid.back() += plan.slip_direction[k] * dy;
  }
  EXPECT_LT(stick_motion, kTol);
  ASSERT_EQ(slid.size(), 2u);
  EXPECT_NEAR(slid[0], 0.10, kTol);  // away from the robot (-y for the right wheel) ...
  EXPECT_NEAR(slid[1], 0.10, kTol);  // ... and back
  EXPECT_EQ(plan.slip_direction[pr.phases[0].intervals], pr.awayDirection());
  EXPECT_NEAR(plan.displacement_m, 0.0, kTol);
}

TEST(LateralSlidePlanner, TheWheelPushesTheObjectThroughItsFrictionWhileSliding) {
  // While the object slides in direction d, the wheel pushes it along d: the force on the
  // object, -lambda_y, has the sign of d on average (it also decelerates it at the end).
  const LateralSlidePlan& plan = pushPullPlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  const int ow = plan.object_wheel;
  double push = 0.0;
  int n = 0;
  for (int k = 0; k < plan.numIntervals(); ++k)
    if (plan.slip[k]) {
      push += -plan.slip_direction[k] * plan.u(fr::grf(ow), k);
      ++n;
    }
  ASSERT_GT(n, 0);
  EXPECT_GT(push / n, 0.5 * 0.3 * 9.81);  // at least half the friction of the bare 1 kg object
}

TEST(LateralSlidePlanner, ABindingHipRollTorqueLimitHolds) {
  LateralSlideProblem pr = pushPull();
  double free_max = 0.0;
  for (int k = 0; k < pushPullPlan().numIntervals(); ++k)
    free_max = std::max(free_max, pushPullPlan().hip_roll_torque_Nm.col(k).cwiseAbs().maxCoeff());
  ASSERT_GT(free_max, 10.0);
  pr.limits.hip_roll_torque_max = 0.6 * free_max;
  const LateralSlidePlan plan = LateralSlidePlanner().plan(pr);
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  expectPlanSatisfiesTheTask(pr, plan);
  double tau_max = 0.0;
  for (int k = 0; k < plan.numIntervals(); ++k)
    tau_max = std::max(tau_max, plan.hip_roll_torque_Nm.col(k).cwiseAbs().maxCoeff());
  EXPECT_GT(tau_max, pr.limits.hip_roll_torque_max - 1e-3);  // active
}

TEST(LateralSlidePlanner, PullOnlyFromAReachedOutWheelRetrievesTheObject) {
  const LateralSlideProblem pr = LateralSlideProblem::pushAndPull(0.0, 0.15, 0.8, 0.04);
  const LateralSlidePlan plan = LateralSlidePlanner().plan(pr);
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  expectPlanSatisfiesTheTask(pr, plan);
  EXPECT_NEAR(plan.displacement_m, -pr.awayDirection() * 0.15, kTol);  // towards the robot
}

TEST(LateralSlidePlanner, ExactHessianAndQuasiNewtonAgree) {
  const LateralSlideProblem pr = LateralSlideProblem::pushAndPull(0.05, 0.05, 0.4, 0.1);
  const LateralSlidePlan exact = LateralSlidePlanner().plan(pr);
  pedi::PlannerOptions o;
  o.exact_hessian = false;
  o.max_iterations = 3000;
  const LateralSlidePlan qn = LateralSlidePlanner(o).plan(pr);
  ASSERT_EQ(exact.status, PlannerStatus::Solved) << exact.message;
  ASSERT_EQ(qn.status, PlannerStatus::Solved) << qn.message;
  EXPECT_NEAR(qn.cost, exact.cost, 1e-4 * std::abs(exact.cost) + 1e-6);
  EXPECT_LT((qn.x - exact.x).lpNorm<Eigen::Infinity>(), 1e-3);
}

TEST(LateralSlidePlanner, WarmStartFromItsOwnPlanSolves) {
  const LateralSlidePlan warm = LateralSlidePlanner().plan(pushPull(), &pushPullPlan());
  ASSERT_EQ(warm.status, PlannerStatus::Solved) << warm.message;
  EXPECT_NEAR(warm.cost, pushPullPlan().cost, 1e-6 * std::abs(pushPullPlan().cost) + 1e-8);
}

TEST(LateralSlidePlanner, OutOfReachDistanceIsInfeasibleWithoutASolve) {
  const LateralSlidePlan plan =
      LateralSlidePlanner().plan(LateralSlideProblem::pushAndPull(0.6, 0.1, 0.8, 0.04));
  EXPECT_EQ(plan.status, PlannerStatus::Infeasible) << plan.message;
  EXPECT_NE(plan.message.find("reach"), std::string::npos) << plan.message;
  EXPECT_EQ(plan.iterations, 0);
}

TEST(LateralSlidePlanner, ObjectTooHeavyToStartSlidingIsInfeasible) {
  // (mu_wo - mu_o) lambda_z,max = 0.7 x 500 N = 350 N < mu_o m_o g = 0.3 x 200 x 9.81 N
  LateralSlideProblem pr = pushPull();
  pr.params.object_mass_kg = 200.0;
  const LateralSlidePlan plan = LateralSlidePlanner().plan(pr);
  EXPECT_EQ(plan.status, PlannerStatus::Infeasible) << plan.message;
  EXPECT_NE(plan.message.find("cannot start sliding"), std::string::npos) << plan.message;
}

TEST(LateralSlidePlanner, TorqueLimitBelowStandingIsNotSolved) {
  // 0.5 Nm cannot hold the legs' share of the weight at their lateral offset: the certificate
  // does not catch it, the solver has to report it.
  LateralSlideProblem pr = LateralSlideProblem::pushAndPull(0.05, 0.05, 0.4, 0.1);
  pr.limits.hip_roll_torque_max = 0.5;
  pedi::PlannerOptions o;
  o.max_iterations = 150;
  const LateralSlidePlan plan = LateralSlidePlanner(o).plan(pr);
  EXPECT_NE(plan.status, PlannerStatus::Solved) << plan.message;
  EXPECT_NE(plan.status, PlannerStatus::InvalidInput) << plan.message;
}

TEST(LateralSlidePlanner, BadInputsAreInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<LateralSlideProblem> bad(8, pushPull());
  bad[0].phases[1].duration_s = -0.1;
  bad[1].x_init[fr::kTorsoZ] = nan;
  bad[2].params.object_mass_kg = nan;
  bad[3].slide_distances_m.pop_back();
  bad[4].slide_distances_m[0] = -0.1;
  bad[5].params.wheel_on_object = {true, true};
  bad[6].phases[2].on_object = false;
  bad[7].limits.hip_roll_torque_max = nan;
  for (size_t i = 0; i < bad.size(); ++i) {
    const LateralSlidePlan plan = LateralSlidePlanner().plan(bad[i]);
    EXPECT_EQ(plan.status, PlannerStatus::InvalidInput) << "case " << i;
    EXPECT_NE(plan.message.find("invalid input"), std::string::npos) << plan.message;
  }
}

}  // namespace
