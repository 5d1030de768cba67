// The lateral-slide NLP: derivatives against central differences, the hip-roll torque against
// an independent 3D moment balance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "nlp_checks.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/frontal_hip_roll_torque.hpp"
#include "pedi/planner/lateral_slide_transcription.hpp"

namespace {

using pedi::LateralSlideProblem;
using pedi::LateralSlideTranscription;
namespace fr = pedi::frontal;

// 0.2 s slides at dt = 0.1: 16 intervals, every row type present.
LateralSlideProblem smallProblem() {
  return LateralSlideProblem::pushAndPull(0.02, 0.02, 0.2, 0.1);
}

TEST(LateralSlideTranscription, SizesAndPattern) {
  const LateralSlideProblem pr = smallProblem();
  const LateralSlideTranscription tr(pr);
  EXPECT_EQ(tr.N(), pr.numIntervals());
  EXPECT_EQ(tr.numVariables(), 25 * tr.N() + 16);
  // rows: 16 dynamics + 4 cones + 2 torques + Coulomb (2 stick / 1 slip) per interval,
  // 5 per knot, 1 per slip phase
  int coulomb = 0;
  for (bool s : tr.slip()) coulomb += s ? 1 : 2;
  EXPECT_EQ(tr.numConstraints(), 22 * tr.N() + coulomb + 5 * tr.N() + 2);
  EXPECT_EQ(pedi::test::patternErrors(tr), 0);
}

TEST(LateralSlideTranscription, ConstraintJacobianMatchesCentralDifferences) {
  const LateralSlideTranscription tr(smallProblem());
  // roll noise of 0.05 rad makes the torque rows' trigonometry count
  EXPECT_LT(pedi::test::jacobianError(tr, pedi::test::perturbedGuess(tr, 11, 0.05, 20.0)), 1e-6);
}

TEST(LateralSlideTranscription, CostGradientAndLagrangianHessianMatchFiniteDifferences) {
  const LateralSlideTranscription tr(smallProblem());
  const pedi::test::GradientHessianError e =
      pedi::test::gradientHessianError(tr, pedi::test::perturbedGuess(tr, 12, 0.05, 20.0), 13);
  EXPECT_LT(e.gradient, 1e-6);
  EXPECT_LT(e.hessian, 1e-5);
}

TEST(FrontalHipRollTorque, MatchesTheLegMomentAboutTheAbadAxisIn3D) {
  // Reference: the massless leg in 3D. The abad joint sits at p_t + R_x(roll) a (a with its x
  // component); the wheel pulls the leg with +f at p_w; the motor's torque about the joint axis
  // R_x e_x = e_x balances the leg's moment: tau = -((p_w - p_a) x f) . e_x.
  const pedi::TrbParams p = pedi::TrbParams::tron1();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    double x[16] = {}, u[9] = {};
    for (double& v : x) v = 0.3 * U(rng);
    for (double& v : u) v = 100.0 * U(rng);
    x[fr::kRoll] = 0.5 * U(rng);
    for (int leg = 0; leg < 2; ++leg) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(x[fr::kRoll], Eigen::Vector3d::UnitX()).matrix();
      const Eigen::Vector3d p_t(0.0, x[fr::kTorsoY], x[fr::kTorsoZ]);
      const Eigen::Vector3d p_a = p_t + R * p.abad_point_B[leg];
      const Eigen::Vector3d p_w(0.0, x[fr::wheelY(leg)], x[fr::wheelZ(leg)]);
      const Eigen::Vector3d f(0.0, u[fr::legForce(leg)], u[fr::legForce(leg) + 1]);
      const double ref = -(p_w - p_a).cross(f).dot(R * Eigen::Vector3d::UnitX());
      worst = std::max(worst, std::abs(pedi::frontalHipRollTorque(x, u, p, leg).tau_Nm - ref));
    }
  }
  EXPECT_LT(worst, 1e-10);
}

}  // namespace
