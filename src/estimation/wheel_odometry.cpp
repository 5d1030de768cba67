#include "pedi/estimation/wheel_odometry.hpp"

namespace pedi {

WheelOdometry::WheelOdometry(const rbd::RobotModel& robot,
                             const std::array<std::string, 2>& wheel_frames, double wheel_radius_m)
    : robot_(robot),
      data_(robot),
      contact_{rbd::WheelContact(robot, wheel_frames[0], wheel_radius_m),
               rbd::WheelContact(robot, wheel_frames[1], wheel_radius_m)} {
  for (int i = 0; i < 2; ++i) base_velocity_[i].setZero(), offset_[i].setZero();
}

void WheelOdometry::compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v) {
  rbd::forwardKinematics(robot_, data_, q, v);
  const int n = robot_.nv() - 3;
  for (int i = 0; i < 2; ++i) {
    rbd::WheelContact& c = contact_[i];
    c.compute(robot_, data_, Eigen::Vector3d::UnitZ());
    // Contact point velocity J_point v = v_B + J_rest [omega_B; qdot] = 0 for rolling.
    base_velocity_[i].noalias() = c.J_point.rightCols(n) * v.tail(n);
    base_velocity_[i] = -base_velocity_[i];
    offset_[i] = c.point_W - q.head<3>();
  }
}

}  // namespace pedi
