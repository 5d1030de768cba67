#pragma once
// Shared set-up of the controller tests: the Tron1 model and states near standing.
#include <random>
#include <string>

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"

namespace pedi::test {

inline std::string controlUrdfPath() {
  return std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf";
}

/// Joints at 0, base upright with the wheels on the ground (z = 0), at rest.
inline WbcState standingState(const rbd::RobotModel& robot) {
  WbcState s{robot.neutralConfiguration(), Eigen::VectorXd::Zero(robot.nv())};
  rbd::RobotData data(robot);
  rbd::forwardKinematics(robot, data, s.q, s.v);
  s.q[2] = 0.127 - rbd::framePlacement(robot, data, robot.frameId("wheel_L_Link")).p.z();
  return s;
}

}  // namespace pedi::test
