// The stand-up sequence: the height offset it commands per phase, bad start offsets, and the
// crouch offset from the kinematics against the placement of the crouched and standing poses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pedi/control/stand_up.hpp"
#include "pedi/rbd/algorithms.hpp"

namespace pedi {
namespace {

TEST(StandUp, HoldsThenRisesLinearlyThenStands) {
  StandUp up;  // hold 0.5 s, rise 2 s
  EXPECT_EQ(up.phase(0.0), StandUpPhase::NotStarted);
  EXPECT_EQ(up.heightOffset(1.0), 0.0);
  ASSERT_TRUE(up.start(10.0, -0.2));
  EXPECT_EQ(up.phase(10.2), StandUpPhase::Hold);
  EXPECT_DOUBLE_EQ(up.heightOffset(10.0), -0.2);
  EXPECT_DOUBLE_EQ(up.heightOffset(10.5), -0.2);
  EXPECT_EQ(up.phase(11.0), StandUpPhase::Rise);
  EXPECT_NEAR(up.heightOffset(11.5), -0.1, 1e-12);
  EXPECT_EQ(up.phase(12.5), StandUpPhase::Standing);
  EXPECT_EQ(up.heightOffset(12.5), 0.0);
  EXPECT_EQ(up.heightOffset(100.0), 0.0);
}

TEST(StandUp, BadStartOffsetsAreRefusedSafely) {
  StandUp up;
  EXPECT_FALSE(up.start(0.0, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(up.heightOffset(0.1), 0.0) << "NaN: stand where it is";
  EXPECT_FALSE(up.start(0.0, -2.0));
  EXPECT_DOUBLE_EQ(up.heightOffset(0.1), up.config().min_offset_m);
  EXPECT_FALSE(up.start(0.0, 0.1));
  EXPECT_EQ(up.heightOffset(0.1), 0.0);
  EXPECT_TRUE(std::isfinite(up.heightOffset(std::numeric_limits<double>::quiet_NaN())));
  StandUpConfig bad;
  bad.rise_s = 0.0;
  EXPECT_THROW(StandUp{bad}, std::invalid_argument);
  bad = StandUpConfig{};
  bad.min_offset_m = 0.1;
  EXPECT_THROW(StandUp{bad}, std::invalid_argument);
}

TEST(StandUp, CrouchOffsetIsTheBaseHeightDifferenceOfTheTwoPoses) {
  const rbd::RobotModel robot =
      rbd::RobotModel::fromUrdfFile(std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf");
  // Independent reference: place each pose with the wheel's lowest point on z = 0 by its own
  // forward kinematics, and compare the base heights.
  auto placedBaseHeight = [&](double hip, double knee) {
    Eigen::VectorXd q = robot.neutralConfiguration();
    for (const rbd::Joint& j : robot.joints()) {
      const double side = j.name.find("_R_") != std::string::npos ? -1.0 : 1.0;
      if (j.name.rfind("hip", 0) == 0) q[j.idx_q] = hip * side;
      if (j.name.rfind("knee", 0) == 0) q[j.idx_q] = knee * side;
    }
    rbd::RobotData d(robot);
    rbd::forwardKinematics(robot, d, q, Eigen::VectorXd::Zero(robot.nv()));
    q[2] = 0.127 - rbd::framePlacement(robot, d, robot.frameId("wheel_L_Link")).p.z();
    return q;
  };
  const Eigen::VectorXd crouch = placedBaseHeight(0.4, 1.2), stand = placedBaseHeight(0.0, 0.0);
  const double offset = crouchHeightOffset(robot, crouch, "wheel_L_Link");
  EXPECT_NEAR(offset, crouch[2] - stand[2], 1e-12);
  EXPECT_LT(offset, -0.2);
  EXPECT_NEAR(crouchHeightOffset(robot, stand, "wheel_L_Link"), 0.0, 1e-12);
}

}  // namespace
}  // namespace pedi
