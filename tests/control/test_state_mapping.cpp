// TrbStateMapping against independent computations: the three bodies' COM is the robot's COM
// (rbd::centerOfMass), the TRB rates are the time derivatives of the mapped positions (central
// differences along the configuration manifold), and the Euler helpers invert each other.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "control/control_test_util.hpp"
#include "pedi/control/trb_state_mapping.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"

namespace pedi {
namespace {

WbcState randomState(const rbd::RobotModel& robot, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  WbcState s = test::standingState(robot);
  const Eigen::Quaterniond quat(Eigen::AngleAxisd(3.0 * U(rng), Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(0.3 * U(rng), Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.3 * U(rng), Eigen::Vector3d::UnitX()));
  s.q.head<3>() += 0.2 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  s.q[3] = quat.w();
  s.q[4] = quat.x();
  s.q[5] = quat.y();
  s.q[6] = quat.z();
  for (int j = 7; j < robot.nq(); ++j) s.q[j] = 0.3 * U(rng);
  for (int i = 0; i < robot.nv(); ++i) s.v[i] = U(rng);
  return s;
}

TEST(TrbStateMapping, KeepsTheRobotsCentreOfMass) {
  const auto robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  const TrbParams p = rbd::trbParamsFromUrdf(robot);
  TrbStateMapping map(robot, p, WbcConfig::tron1());
  rbd::RobotData data(robot);
  std::mt19937 rng(3);
  Eigen::VectorXd x(trb::kNx);
  for (int trial = 0; trial < 50; ++trial) {
    const WbcState s = randomState(robot, rng);
    ASSERT_TRUE(map.map(s, x));
    rbd::forwardKinematics(robot, data, s.q, s.v);
    const Eigen::Vector3d com = rbd::centerOfMass(robot, data);
    const Eigen::Vector3d trb_com =
        (p.torso_mass_kg * x.segment<3>(trb::kTorsoPos) +
         p.wheel_mass_kg * (x.segment<3>(trb::wheelPos(0)) + x.segment<3>(trb::wheelPos(1)))) /
        p.totalMass();
    EXPECT_LT((trb_com - com).norm(), 1e-10);
    EXPECT_LT((map.centreOfMass() - com).norm(), 1e-10);
  }
}

TEST(TrbStateMapping, RatesAreTheDerivativesOfThePositions) {
  const auto robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  const TrbParams p = rbd::trbParamsFromUrdf(robot);
  TrbStateMapping map(robot, p, WbcConfig::tron1());
  std::mt19937 rng(5);
  Eigen::VectorXd x(trb::kNx), xp(trb::kNx), xm(trb::kNx);
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const WbcState s = randomState(robot, rng);
    WbcState sp = s, sm = s;
    robot.integrate(s.q, s.v, h, sp.q);
    robot.integrate(s.q, s.v, -h, sm.q);
    ASSERT_TRUE(map.map(s, x));
    ASSERT_TRUE(map.map(sp, xp));
    ASSERT_TRUE(map.map(sm, xm));
    const Eigen::VectorXd fd = (xp - xm) / (2.0 * h);
    // Torso position and Euler angles, wheel centres (the wheel angle is the joint angle, whose
    // rate is not the absolute spin rate, and is checked below).
    for (int i : {trb::kTorsoPos, trb::kTorsoEuler, trb::wheelPos(0), trb::wheelPos(1)}) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(x[trb::kVel + i + a], fd[i + a], 1e-6 * (1.0 + std::abs(fd[i + a])))
            << "index " << i + a << " trial " << trial;
      }
    }
  }
}

TEST(TrbStateMapping, SpinRateIsTheWheelJointRateWhenOnlyTheWheelTurns) {
  const auto robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  TrbStateMapping map(robot, rbd::trbParamsFromUrdf(robot), WbcConfig::tron1());
  WbcState s = test::standingState(robot);
  const int jl = robot.jointId("wheel_L_Joint"), jr = robot.jointId("wheel_R_Joint");
  s.v[robot.joints()[jl].idx_v] = 3.0;
  s.v[robot.joints()[jr].idx_v] = -2.0;
  Eigen::VectorXd x(trb::kNx);
  ASSERT_TRUE(map.map(s, x));
  EXPECT_NEAR(x[trb::kVel + trb::wheelAngle(0)], 3.0, 1e-12);
  EXPECT_NEAR(x[trb::kVel + trb::wheelAngle(1)], -2.0, 1e-12);
}

TEST(TrbStateMapping, YawIsUnwrappedAcrossPi) {
  const auto robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  TrbStateMapping map(robot, rbd::trbParamsFromUrdf(robot), WbcConfig::tron1());
  WbcState s = test::standingState(robot);
  Eigen::VectorXd x(trb::kNx);
  double prev = 0.0;
  for (int k = 0; k <= 40; ++k) {  // two full turns in 0.3 rad steps
    const double yaw = 0.3 * k;
    const Eigen::Quaterniond quat(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    s.q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    ASSERT_TRUE(map.map(s, x));
    EXPECT_NEAR(x[trb::kTorsoEuler + 2], yaw, 1e-9);
    if (k) {
      EXPECT_NEAR(x[trb::kTorsoEuler + 2] - prev, 0.3, 1e-9);
    }
    prev = x[trb::kTorsoEuler + 2];
  }
}

TEST(TrbStateMapping, RejectsBadStatesWithoutTouchingTheOutput) {
  const auto robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  TrbStateMapping map(robot, rbd::trbParamsFromUrdf(robot), WbcConfig::tron1());
  WbcState s = test::standingState(robot);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(trb::kNx, 7.0);
  s.v[4] = NAN;
  EXPECT_FALSE(map.map(s, x));
  WbcState short_state{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)};
  EXPECT_FALSE(map.map(short_state, x));
  EXPECT_TRUE((x.array() == 7.0).all());
}

TEST(TrbStateMapping, RefusesParametersOfAnotherRobot) {
  const auto robot = rbd::RobotModel::fromUrdfFile(test::controlUrdfPath());
  TrbParams p = rbd::trbParamsFromUrdf(robot);
  p.torso_mass_kg += 2.0;
  EXPECT_THROW(TrbStateMapping(robot, p, WbcConfig::tron1()), std::invalid_argument);
}

TEST(EulerZyx, RoundTripAndRates) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d rpy(3.0 * U(rng), 1.5 * U(rng), 3.0 * U(rng));
    const Eigen::Matrix3d R = rotationFromEulerZyx(rpy);
    EXPECT_LT((rotationFromEulerZyx(eulerZyxFromRotation(R)) - R).norm(), 1e-12);
    // omega_W from the rate map equals the one from R(t) by central differences.
    const Eigen::Vector3d rate(U(rng), U(rng), U(rng));
    const double h = 1e-6;
    const Eigen::Matrix3d dR =
        (rotationFromEulerZyx(rpy + h * rate) - rotationFromEulerZyx(rpy - h * rate)) / (2 * h);
    const Eigen::Matrix3d W = dR * R.transpose();
    const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((eulerRateToWorldOmega(rpy) * rate - omega).norm(), 1e-7);
  }
}

}  // namespace
}  // namespace pedi
