// The scooting planner: feasibility of its plans, the scooting mechanism, status reporting.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "pedi/generated/sagittal.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/scooting_planner.hpp"

namespace {

using pedi::PlannerStatus;
using pedi::ScootingPlan;
using pedi::ScootingPlanner;
using pedi::ScootingProblem;
namespace sg = pedi::sagittal;

const ScootingPlan& cyclePlan() {
  static const ScootingPlan plan = ScootingPlanner().plan(ScootingProblem::scootingCycle());
  return plan;
}

TEST(ScootingPlanner, CycleSatisfiesDynamicsAndCoulombRows) {
  const ScootingProblem pr = ScootingProblem::scootingCycle();
  const ScootingPlan& plan = cyclePlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  ASSERT_EQ(plan.numIntervals(), pr.numIntervals());
  std::array<double, pedi::generated::kNumParams> p{};
  pr.params.toArray(p.data());
  const double mu = pr.limits.mu_object_ground, mog = pr.params.object_mass_kg * 9.81;
  const double tol = 1e-5;
  for (int k = 0; k < plan.numIntervals(); ++k) {
    // dynamics: the generated semi-implicit Euler step reproduces the next knot
    Eigen::Matrix<double, 14, 1> xn;
    const Eigen::Matrix<double, 14, 1> xk = plan.x.col(k);
    const Eigen::Matrix<double, 6, 1> uk = plan.u.col(k);
    pedi::generated::sagittal_step(xk.data(), uk.data(), p.data(), plan.t[k + 1] - plan.t[k],
                                   xn.data());
    EXPECT_LT((xn - plan.x.col(k + 1)).lpNorm<Eigen::Infinity>(), tol) << "interval " << k;
    const double N = uk[sg::kGrfZ] + mog, fo = uk[sg::kObjectFriction];
    const double vo = plan.x(sg::kVel + sg::kObjectX, k + 1);
    EXPECT_GE(N, 0.0);
    if (plan.slip[k]) {
      EXPECT_NEAR(fo, -mu * N, tol * N);
      EXPECT_GE(vo, -tol);
    } else {
      EXPECT_NEAR(vo, 0.0, tol);
      EXPECT_LE(std::abs(fo), mu * N + tol);
    }
    // wheel-object friction cone and rolling on the object
    EXPECT_LE(std::abs(uk[sg::kGrfX]), pr.limits.mu_wheel_object * uk[sg::kGrfZ] + tol);
    const Eigen::VectorXd x1 = plan.x.col(k + 1);
    EXPECT_NEAR(
        x1[sg::kVel + sg::kWheelX] - pr.params.wheel_radius_m * x1[sg::kVel + sg::kWheelAngle],
        x1[sg::kVel + sg::kObjectX], tol);
  }
  // a periodic cycle: at rest at both ends, same pose relative to the board
  EXPECT_LT(plan.x.col(plan.numIntervals()).tail<7>().lpNorm<Eigen::Infinity>(), tol);
  const Eigen::VectorXd a = plan.x.col(0), b = plan.x.col(plan.numIntervals());
  EXPECT_NEAR(b[sg::kTorsoX] - b[sg::kObjectX], a[sg::kTorsoX] - a[sg::kObjectX], tol);
  EXPECT_NEAR(b[sg::kTorsoZ], a[sg::kTorsoZ], tol);
}

TEST(ScootingPlanner, FourKgBoardMovesForwardWithLambdaZDroppingDuringBraking) {
  const ScootingPlan& plan = cyclePlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  EXPECT_GT(plan.displacement_m, 0.01);
  const double weight = pedi::TrbParams::tron1().totalMass() * 9.81;
  double lz_slip = 0.0, lx_slip = 0.0;
  int n_slip = 0;
  for (int k = 0; k < plan.numIntervals(); ++k)
    if (plan.slip[k]) {
      lz_slip += plan.u(sg::kGrfZ, k);
      lx_slip += plan.u(sg::kGrfX, k);
      ++n_slip;
    }
  ASSERT_GT(n_slip, 0);
  lz_slip /= n_slip;
  lx_slip /= n_slip;
  // braking: the wheel pushes the board forward (lambda_x on the wheel backward) ...
  EXPECT_LT(lx_slip, 0.0);
  // ... while the normal force drops below the robot's weight to lower the board's friction
  EXPECT_LT(lz_slip, 0.9 * weight);
}

TEST(ScootingPlanner, ExactHessianAndQuasiNewtonAgree) {
  pedi::ScootingPlannerOptions o;
  o.exact_hessian = false;
  o.max_iterations = 3000;
  const ScootingPlan qn = ScootingPlanner(o).plan(ScootingProblem::scootingCycle());
  ASSERT_EQ(qn.status, PlannerStatus::Solved) << qn.message;
  EXPECT_NEAR(qn.displacement_m, cyclePlan().displacement_m, 2e-3);
}

TEST(ScootingPlanner, FiveHundredKgBoardIsInfeasible) {
  ScootingProblem pr = ScootingProblem::scootingCycle();
  pr.params.object_mass_kg = 500.0;
  const ScootingPlan plan = ScootingPlanner().plan(pr);
  EXPECT_EQ(plan.status, PlannerStatus::Infeasible) << plan.message;
  EXPECT_NE(plan.message.find("infeasible"), std::string::npos) << plan.message;
}

TEST(ScootingPlanner, HeavyBoardWithinTheCertificateIsLeftToTheSolver) {
  // 100 kg passes the no-solve check ((1.0 - 0.3) 1000 N >= 0.3 100 g) but the robot's weight
  // cannot press hard enough for long enough: the solver has to report it.
  ScootingProblem pr = ScootingProblem::scootingCycle();
  pr.params.object_mass_kg = 100.0;
  pedi::ScootingPlannerOptions o;
  o.max_iterations = 200;
  const ScootingPlan plan = ScootingPlanner(o).plan(pr);
  EXPECT_NE(plan.status, PlannerStatus::Solved) << plan.message;
  EXPECT_NE(plan.status, PlannerStatus::InvalidInput) << plan.message;
}

TEST(ScootingPlanner, UnreachableTargetIsNotSolved) {
  ScootingProblem pr = ScootingProblem::scootingCycle();
  pr.target_displacement_m = 2.0;  // 2 m in one 1.2 s cycle
  pedi::ScootingPlannerOptions o;
  o.max_iterations = 150;
  const ScootingPlan plan = ScootingPlanner(o).plan(pr);
  EXPECT_NE(plan.status, PlannerStatus::Solved) << plan.message;
  EXPECT_NE(plan.status, PlannerStatus::InvalidInput) << plan.message;
}

TEST(ScootingPlanner, ReachableTargetIsMet) {
  ScootingProblem pr = ScootingProblem::scootingCycle();
  pr.target_displacement_m = 0.5 * cyclePlan().displacement_m;
  const ScootingPlan plan = ScootingPlanner().plan(pr);
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  EXPECT_NEAR(plan.displacement_m, pr.target_displacement_m, 1e-6);
}

TEST(ScootingPlanner, BadInputsAreInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ScootingProblem> bad(6, ScootingProblem::scootingCycle());
  bad[0].phases[1].duration_s = -0.1;
  bad[1].x_init[sg::kTorsoZ] = nan;
  bad[2].params.object_mass_kg = nan;
  bad[3].phases.clear();
  bad[4].phases[0].intervals = 0;
  bad[5].limits.mu_object_ground = nan;
  for (size_t i = 0; i < bad.size(); ++i) {
    const ScootingPlan plan = ScootingPlanner().plan(bad[i]);
    EXPECT_EQ(plan.status, PlannerStatus::InvalidInput) << "case " << i;
    EXPECT_NE(plan.message.find("invalid input"), std::string::npos) << plan.message;
  }
}

TEST(ScootingPlanner, BoardMovesOnlyInSlipPhasesAndLimitsHoldTo1e6) {
  // Checked on the plan's numbers alone, not through the transcription's rows.
  const ScootingProblem pr = ScootingProblem::scootingCycle();
  const ScootingPlan& plan = cyclePlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  const auto& L = pr.limits;
  const double tol = 1e-6;
  double slid = 0.0;
  for (int k = 0; k < plan.numIntervals(); ++k) {
    const Eigen::VectorXd a = plan.x.col(k), b = plan.x.col(k + 1);
    const double dx_o = b[sg::kObjectX] - a[sg::kObjectX];
    if (plan.slip[k]) {
      EXPECT_GE(dx_o, -tol) << k;  // forward slide (d = +1)
      EXPECT_LE(b[sg::kVel + sg::kObjectX], L.object_speed_max + tol) << k;
      slid += dx_o;
    } else {
      EXPECT_NEAR(dx_o, 0.0, tol) << "the board moved in stick interval " << k;
    }
    const Eigen::VectorXd u = plan.u.col(k);
    EXPECT_LE(std::abs(u[sg::kForceX]), L.leg_force_max + tol);
    EXPECT_LE(std::abs(u[sg::kForceZ]), L.leg_force_max + tol);
    EXPECT_LE(std::abs(u[sg::kTorque]), L.wheel_torque_max + tol);
    EXPECT_GE(u[sg::kGrfZ], L.lambda_z_min - tol);
    EXPECT_LE(u[sg::kGrfZ], L.lambda_z_max + tol);
    EXPECT_LE(std::abs(u[sg::kGrfX]), L.mu_wheel_object * u[sg::kGrfZ] + tol);
  }
  for (int k = 0; k <= plan.numIntervals(); ++k) {
    const Eigen::VectorXd x = plan.x.col(k);
    EXPECT_LE(std::abs(x[sg::kPitch]), L.pitch_max + tol);
    const double h = x[sg::kTorsoZ] - x[sg::kWheelZ];
    EXPECT_GE(h, L.torso_height_min - tol);
    EXPECT_LE(h, L.torso_height_max + tol);
    EXPECT_LE(std::abs(x[sg::kTorsoX] - x[sg::kWheelX]), L.torso_offset_max + tol);
    EXPECT_LE(std::abs(x[sg::kVel + sg::kTorsoX]), L.torso_speed_max + tol);
    EXPECT_NEAR(x[sg::kWheelZ], plan.x(sg::kWheelZ, 0), tol) << "wheel left the board, knot " << k;
  }
  EXPECT_NEAR(slid, plan.displacement_m, 1e-9);
  EXPECT_GT(slid, 0.01);
}

TEST(ScootingPlanner, DefectsAndCoulombRowsHoldTo1e6) {
  const ScootingProblem pr = ScootingProblem::scootingCycle();
  const ScootingPlan& plan = cyclePlan();
  ASSERT_EQ(plan.status, PlannerStatus::Solved) << plan.message;
  std::array<double, pedi::generated::kNumParams> p{};
  pr.params.toArray(p.data());
  const double mu = pr.limits.mu_object_ground, mog = pr.params.object_mass_kg * 9.81;
  double worst_defect = 0.0, worst_coulomb = 0.0;
  for (int k = 0; k < plan.numIntervals(); ++k) {
    Eigen::Matrix<double, 14, 1> xn;
    const Eigen::Matrix<double, 14, 1> xk = plan.x.col(k);
    const Eigen::Matrix<double, 6, 1> uk = plan.u.col(k);
    pedi::generated::sagittal_step(xk.data(), uk.data(), p.data(), plan.t[k + 1] - plan.t[k],
                                   xn.data());
    worst_defect = std::max(worst_defect, (xn - plan.x.col(k + 1)).lpNorm<Eigen::Infinity>());
    const double N = uk[sg::kGrfZ] + mog, fo = uk[sg::kObjectFriction];
    worst_coulomb =
        std::max(worst_coulomb, plan.slip[k] ? std::abs(fo + mu * N) : std::abs(fo) - mu * N);
  }
  EXPECT_LE(worst_defect, 1e-6);
  EXPECT_LE(worst_coulomb, 1e-6);
}

}  // namespace
