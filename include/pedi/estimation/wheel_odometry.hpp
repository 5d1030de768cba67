#pragma once
// The base velocity implied by a wheel that rolls without slipping (docs/estimation.md).
//
// The wheel's material point at the contact has zero velocity when it rolls:
//   0 = J_point v = v_B + J_rest [omega_B; qdot]
// (J_point from rbd::WheelContact; its columns for v_B are the identity, since v_B is in W), so
//   v_B = -J_rest [omega_B; qdot],
// which holds the leg's motion (J_leg qdot), the base rotation (omega x r) and the wheel's spin
// (phi_dot r_w along the rolling direction) in one Jacobian product.
//
//   pedi::WheelOdometry odo(robot, {"wheel_L_Link", "wheel_R_Link"}, 0.127);
//   odo.compute(q, v);                     // v's first three entries are not used
//   Eigen::Vector3d vb = odo.baseVelocity(0);
#include <Eigen/Core>
#include <array>
#include <string>

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi {

class WheelOdometry {
 public:
  /// Throws std::invalid_argument when a frame is missing or not on a revolute joint.
  WheelOdometry(const rbd::RobotModel& robot, const std::array<std::string, 2>& wheel_frames,
                double wheel_radius_m);

  /// Kinematics at (q, v), flat terrain normal +z. No allocation, no exceptions (sizes are
  /// asserted only).
  void compute(const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v);

  /// After compute(): the base velocity (W) for which wheel i's contact point does not slip.
  const Eigen::Vector3d& baseVelocity(int i) const { return base_velocity_[i]; }
  /// After compute(): contact point minus base origin (W).
  const Eigen::Vector3d& contactOffset(int i) const { return offset_[i]; }
  /// After compute(): wheel i's contact kinematics (J_point is 3 x nv; its columns from 3 on
  /// are J_rest).
  const rbd::WheelContact& contact(int i) const { return contact_[i]; }

 private:
  const rbd::RobotModel& robot_;
  rbd::RobotData data_;
  std::array<rbd::WheelContact, 2> contact_;
  std::array<Eigen::Vector3d, 2> base_velocity_, offset_;
};

}  // namespace pedi
