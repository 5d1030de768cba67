// The SDK <-> joints() order map: by name, identity on the project URDF, round trips under a
// permutation and signs, errors on a missing joint.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi::hw::tron1 {
namespace {

const std::string kUrdf = std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf";

TEST(Tron1JointMap, ProjectUrdfIsTheSdkOrderWithUnitSigns) {
  const rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(kUrdf);
  const JointMap map(robot);
  EXPECT_TRUE(map.isIdentity());
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_EQ(robot.joints()[map.modelIndex(i)].name, kMotorNames[i]);
    EXPECT_EQ(map.modelIndex(i), i);
    EXPECT_EQ(map.sign(i), 1);
  }
}

TEST(Tron1JointMap, ProjectUrdfAxesAreTheUpstreamOnes) {
  // The SDK drives the upstream URDF's joints (docs/tron1.md sec. 1.1): abad +x, hip +y left /
  // -y right, knee -y left / +y right, wheel +y. Unit signs rely on these.
  const rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(kUrdf);
  const Eigen::Vector3d axes[kNumMotors] = {{1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 1, 0},
                                            {1, 0, 0}, {0, -1, 0}, {0, 1, 0},  {0, 1, 0}};
  for (int i = 0; i < kNumMotors; ++i)
    EXPECT_TRUE(robot.joints()[robot.jointId(kMotorNames[i])].axis.isApprox(axes[i]))
        << kMotorNames[i];
}

TEST(Tron1JointMap, PermutedModelRoundTrips) {
  // The IsaacLab policy order (docs/tron1.md sec. 6.1) as a model order, with two signs flipped.
  const std::vector<std::string> names = {"abad_L_Joint",  "abad_R_Joint", "hip_L_Joint",
                                          "hip_R_Joint",   "knee_L_Joint", "knee_R_Joint",
                                          "wheel_L_Joint", "wheel_R_Joint"};
  const JointMap map(names, {1, 1, -1, 1, 1, -1, 1, 1});
  EXPECT_FALSE(map.isIdentity());
  const int expected[kNumMotors] = {0, 2, 4, 6, 1, 3, 5, 7};
  for (int i = 0; i < kNumMotors; ++i) {
    EXPECT_EQ(map.modelIndex(i), expected[i]);
    EXPECT_EQ(map.sdkIndex(map.modelIndex(i)), i);
  }
  MotorArray sdk{0.5f, -1.0f, 2.0f, 3.0f, -0.25f, 0.75f, -2.0f, 4.0f};
  Eigen::VectorXd model(kNumMotors);
  map.toModel(sdk, model);
  EXPECT_DOUBLE_EQ(model[0], 0.5);    // abad_L
  EXPECT_DOUBLE_EQ(model[1], -0.25);  // abad_R
  EXPECT_DOUBLE_EQ(model[4], -2.0);   // knee_L, sign -1
  EXPECT_DOUBLE_EQ(model[5], -2.0);   // knee_R, sign -1
  MotorArray back{};
  map.toSdk(model, back);
  for (int i = 0; i < kNumMotors; ++i) EXPECT_FLOAT_EQ(back[i], sdk[i]);
  map.toSdkUnsigned(model, back);  // gains: reordered, no sign
  EXPECT_FLOAT_EQ(back[2], -2.0f);
  EXPECT_FLOAT_EQ(back[1], -1.0f);
}

TEST(Tron1JointMap, MissingJointThrows) {
  std::vector<std::string> names(kMotorNames.begin(), kMotorNames.end());
  names[6] = "knee_R";
  try {
    const JointMap map(names);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("knee_R_Joint"), std::string::npos) << e.what();
  }
  names.pop_back();
  EXPECT_THROW(JointMap{names}, std::invalid_argument);
}

TEST(Tron1JointMap, BadSignThrows) {
  const std::vector<std::string> names(kMotorNames.begin(), kMotorNames.end());
  EXPECT_THROW(JointMap(names, {1, 1, 1, 0, 1, 1, 1, 1}), std::invalid_argument);
}

TEST(Tron1JointMap, RenamedUrdfJointThrows) {
  std::string xml;
  {
    FILE* f = std::fopen(kUrdf.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) xml.append(buf, n);
    std::fclose(f);
  }
  for (size_t p = xml.find("hip_R_Joint"); p != std::string::npos; p = xml.find("hip_R_Joint"))
    xml.replace(p, 11, "hip_R_joint");
  const rbd::RobotModel robot = rbd::RobotModel::fromUrdfString(xml);
  EXPECT_THROW(JointMap{robot}, std::invalid_argument);
}

}  // namespace
}  // namespace pedi::hw::tron1
