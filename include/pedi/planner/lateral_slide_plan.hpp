#pragma once
// The lateral-slide planner's output: time-indexed frontal robot-object states, contact forces
// and the hip-roll torques of both legs.
#include <Eigen/Core>
#include <vector>

#include "pedi/planner/planar_plan.hpp"

namespace pedi {

/// x: 16 x (N+1) frontal states (pedi::frontal indices); u: 9 x N inputs per interval
/// [f_1(y,z), f_2(y,z), lambda_1, lambda_2, f_o]; displacement_m = y_o(T) - y_o(0).
struct LateralSlidePlan : PlanarPlan {
  Eigen::MatrixXd hip_roll_torque_Nm;  ///< 2 x N: abad motor torque [left, right] per interval
  std::vector<int> slip_direction;     ///< d_k per interval (+1 / -1; meaningful while slipping)
  int object_wheel = 1;
};

}  // namespace pedi
