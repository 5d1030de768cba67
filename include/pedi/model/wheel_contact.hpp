#pragma once
// Kinematics of one wheel's contact (paper Sec. IV-B, eq. 4-5).

#include <Eigen/Core>

namespace pedi {

/// Contact kinematics of wheel i, all in the world frame W.
struct WheelContactFrame {
  Eigen::Vector3d axis;             ///< a_i: unit wheel axis, perpendicular to the leg plane
  Eigen::Matrix3d R_world_contact;  ///< columns x (rolling direction), y = a, z (contact -> centre)
  Eigen::Vector3d p_contact_world;  ///< p_c = p_w - r_w z [m]
  Eigen::Vector3d v_contact_world;  ///< v_c = p_w_dot - r_w phi_dot x [m/s]
  double hip_roll_rad = 0.0;        ///< leg-plane rotation about +x_B (0 when a = +y_B)
};

}  // namespace pedi
