#pragma once
// Per-tick rigid-body algorithms on (RobotModel, RobotData). None of them allocates or throws;
// ids come from RobotModel::frameId / jointId (which do throw, at setup time). Sizes are checked
// with assert() only. Conventions: robot_model.hpp and docs/rbd.md.

#include <Eigen/Core>

#include "pedi/rbd/robot_model.hpp"

namespace pedi::rbd {

/// Body poses, spatial velocities, bias accelerations (vdot = 0, no gravity) and the motion
/// subspaces S. Must run before anything below.
void forwardKinematics(const RobotModel& model, RobotData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);
/// Joint-space mass matrix by the composite-rigid-body algorithm -> data.M (full, symmetric).
void crba(const RobotModel& model, RobotData& data);
/// Coriolis + centrifugal + gravity forces, RNEA with vdot = 0 -> data.nle. So that
/// M vdot + nle = S^T tau + sum J^T f.
void nonLinearEffects(const RobotModel& model, RobotData& data);
/// forwardKinematics + crba + nonLinearEffects.
void update(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
            const Eigen::Ref<const Eigen::VectorXd>& v);

/// Whole-robot centre of mass in W (after forwardKinematics). Its Jacobian needs no extra work:
/// with v's world-frame base linear velocity, J_com = M.topRows<3>() / totalMass() (after crba).
Eigen::Vector3d centerOfMass(const RobotModel& model, const RobotData& data);

/// Pose of a frame in W.
Placement framePlacement(const RobotModel& model, const RobotData& data, int frame);
/// [velocity of the frame origin in W; angular velocity in W].
Vector6d frameVelocity(const RobotModel& model, const RobotData& data, int frame);
/// World-aligned frame Jacobian (6 x nv, [linear; angular]); J is overwritten.
void frameJacobian(const RobotModel& model, const RobotData& data, int frame,
                   Eigen::Ref<Eigen::MatrixXd> J);
/// Jdot * v for the frame Jacobian above: [classical acceleration of the frame origin in W;
/// angular acceleration in W], both at vdot = 0 (no gravity).
Vector6d frameClassicalAcceleration(const RobotModel& model, const RobotData& data, int frame);

/// Translational Jacobian (3 x nv) of the point of body `body` that is at point_W right now.
void pointJacobian(const RobotModel& model, const RobotData& data, int body,
                   const Eigen::Vector3d& point_W, Eigen::Ref<Eigen::MatrixXd> J);
/// Jdot * v of that body-fixed point (its classical acceleration at vdot = 0).
Eigen::Vector3d pointClassicalAcceleration(const RobotModel& model, const RobotData& data, int body,
                                           const Eigen::Vector3d& point_W);

/// Rolling contact of a wheel of radius r on terrain with unit normal n (docs/model.md contact
/// frame): a = wheel axis in W, x = (a x n)/|a x n|, y = a, z = x x y, contact point
/// p_c = p_w - r z. J_point is the Jacobian of the wheel's material point at p_c (its velocity
/// is the slip velocity, zero when rolling), and jdotv_point = d/dt(J_point) v, which includes
/// the motion of p_c over the wheel as the axis tilts (d z / dt), so that rolling without slip
/// at all times means J_point vdot + jdotv_point = 0.
class WheelContact {
 public:
  /// wheel_frame: a frame on a body moved by a revolute/continuous joint (its axis is the wheel
  /// axis); the wheel centre is the frame origin. Throws std::invalid_argument otherwise.
  WheelContact(const RobotModel& model, const std::string& wheel_frame, double radius);
  /// Fills every field below. No allocation. If a is parallel to n the contact frame is
  /// undefined: `degenerate` is set and x is chosen perpendicular to a.
  void compute(const RobotModel& model, const RobotData& data, const Eigen::Vector3d& n_W);

  int frame = -1, body = -1;
  double radius = 0.0;
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitY();  ///< wheel axis in the body frame

  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitY();
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_contact =
      Eigen::Matrix3d::Identity();  ///< columns x, y, z of the contact frame
  Matrix3Xd J_centre, J_point;      ///< 3 x nv
  Eigen::Vector3d jdotv_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d jdotv_point = Eigen::Vector3d::Zero();
  bool degenerate = false;
};

}  // namespace pedi::rbd
