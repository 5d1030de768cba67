#pragma once
// The lateral-slide planner's output: time-indexed frontal robot-object states, contact forces
// and the hip-roll torques of both legs.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pedi/planner/planner_status.hpp"

namespace pedi {

struct LateralSlidePlan {
  PlannerStatus status = PlannerStatus::InvalidInput;
  std::string message;
  Eigen::VectorXd t;  ///< knot times, N+1 [s]
  Eigen::MatrixXd x;  ///< 16 x (N+1) frontal states (pedi::frontal indices)
  Eigen::MatrixXd u;  ///< 9 x N inputs per interval [f_1(y,z), f_2(y,z), lambda_1, lambda_2, f_o]
  Eigen::MatrixXd hip_roll_torque_Nm;  ///< 2 x N: abad motor torque [left, right] per interval
  std::vector<bool> slip;              ///< s_k per interval
  std::vector<int> slip_direction;     ///< d_k per interval (+1 / -1; meaningful while slipping)
  int object_wheel = 1;
  double displacement_m = 0.0;  ///< y_o(T) - y_o(0)
  double cost = 0.0;
  double max_violation = 0.0;  ///< largest constraint / bound violation of the returned plan
  int iterations = 0;
  double solve_time_s = 0.0;

  bool ok() const { return status == PlannerStatus::Solved; }
  int numIntervals() const { return static_cast<int>(u.cols()); }
};

}  // namespace pedi
