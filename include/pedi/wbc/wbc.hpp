#pragma once
// Whole-body controller (paper eq. 2, Sec. VI-A) on the full-order rigid-body model.
//
// Decision variables z = [qdd (nv), tau (nj), lambda (3 per wheel, world frame)]; one dense QP
//
//   min  sum_j |J_j qdd + Jdot_j v - a_j^des|^2_{W_j} + |lambda - lambda^des|^2_{W_f}
//        + w_tau |tau|^2 + w_qdd |qdd|^2
//   s.t. M(q) qdd + h(q, v) = S^T tau + sum_i J_c,i^T lambda_i        (full-order dynamics)
//        friction pyramid of each stance wheel in its terrain-aligned contact frame,
//        f_n,min <= n . lambda_i <= f_n,max,  |tau| <= torque limits of the URDF,
//        lambda_i = 0 for a swing wheel,
//
// (by default the dynamics are substituted, qdd = M^-1 (S^T tau + J_c^T lambda - h), and the QP
// is solved in (tau, lambda); WbcConfig::eliminate_dynamics = false keeps qdd and the equality
// rows; the minimiser is the same), with tasks: torso point linear acceleration and torso angular
// acceleration (PD on the reference plus its feed-forward), wheel-centre position/velocity (PD +
// feed-forward), and contact-point velocity damping for stance wheels. See docs/wbc.md.
//
// The solve() call allocates nothing and never throws. On invalid input, a failed QP or a QP
// solution that is not finite or breaks a limit by more than 1e-6 * max(1, limit) it returns a
// status and the fallback command: joint damping torques tau = -d qdot, clamped to the limits
// (zero for a joint whose velocity is not finite), lambda = 0, qdd = 0.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>

#include "pedi/model/contact_mode.hpp"
#include "pedi/qp/dense_qp.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace pedi {

namespace rbd {
class RobotModel;
}

enum class WbcStatus : std::uint8_t {
  Solved,        ///< QP solved; tau, lambda, qdd are the QP solution
  InvalidInput,  ///< wrong sizes or non-finite state/reference: fallback command
  QpFailed,      ///< the QP reported qp_status != Solved: fallback command
  /// The QP's solution is not finite or breaks a limit (torque limits, friction pyramid,
  /// normal-force range, zero force in swing): fallback command
  CommandOutOfLimits,
};

/// The enumerator's name ("Solved", "InvalidInput", "QpFailed", "CommandOutOfLimits").
const char* toString(WbcStatus status);

/// Reference for one wheel (world frame W).
struct WbcWheelReference {
  /// Ground / Object: a stance wheel (friction_ground / friction_object; an object's surface may
  /// move); Swing: lambda = 0.
  ContactMode mode = ContactMode::Ground;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< wheel centre
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< wheel centre
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< feed-forward
  bool track_position = true;  ///< false: no wheel-centre task for this wheel
  /// Desired contact force ON THE WHEEL from the surface (the NMPC's lambda_i), W.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// Unit normal of the surface under the wheel.
  Eigen::Vector3d terrain_normal = Eigen::Vector3d::UnitZ();
  /// Velocity and acceleration of the surface at the contact point (an object being slid).
  Eigen::Vector3d surface_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d surface_acceleration = Eigen::Vector3d::Zero();
};

/// The NMPC's desired torso and wheel state at the current time (all in W).
struct WbcReference {
  Eigen::Vector3d torso_position = Eigen::Vector3d::Zero();  ///< of WbcConfig::torso_point_in_base
  Eigen::Vector3d torso_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d torso_acceleration = Eigen::Vector3d::Zero();          ///< feed-forward
  Eigen::Matrix3d torso_rotation = Eigen::Matrix3d::Identity();          ///< W <- B
  Eigen::Vector3d torso_angular_velocity = Eigen::Vector3d::Zero();      ///< in W
  Eigen::Vector3d torso_angular_acceleration = Eigen::Vector3d::Zero();  ///< in W, feed-forward
  std::array<WbcWheelReference, 2> wheels;                               ///< [0] left, [1] right
};

/// The measured full-order state, in the rbd convention (rbd/robot_model.hpp):
/// q = [p_B (3), quaternion w,x,y,z (4), joints], v = [v_B in W (3), omega_B in B (3), joints].
struct WbcState {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
};

struct WbcCommand {
  WbcStatus status = WbcStatus::InvalidInput;
  QpStatus qp_status = QpStatus::InvalidInput;
  bool fallback = true;  ///< the damping fallback was commanded
  int qp_iterations = 0;
  Eigen::VectorXd tau;  ///< joint torques, RobotModel::joints() order [N m]
  Eigen::VectorXd qdd;  ///< generalised accelerations (nv)
  std::array<Eigen::Vector3d, 2> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// inf-norm of M qdd + h - S^T tau - sum J_c^T lambda at the returned values (Ok only).
  double dynamics_residual = 0.0;
};

class Wbc {
 public:
  /// Throws std::invalid_argument at setup when the config is invalid or the model lacks the
  /// configured frames (base or wheels) or has other than one dof per actuated joint. The
  /// controller keeps a reference to `model`, which must outlive it.
  Wbc(const rbd::RobotModel& model, const WbcConfig& config = WbcConfig::tron1());
  ~Wbc();
  Wbc(const Wbc&) = delete;
  Wbc& operator=(const Wbc&) = delete;

  /// One control tick: no allocation, no exceptions. The result stays valid until the next call.
  const WbcCommand& solve(const WbcState& state, const WbcReference& reference);
  const WbcCommand& command() const;

  const WbcConfig& config() const;
  int nv() const;
  int numJoints() const;
  /// The QP sizes (variables, equalities, inequality rows).
  int qpVariables() const;
  int qpEqualities() const;
  int qpInequalities() const;
  /// The QP data of the last solve (for inspection and tests).
  const DenseQpData& lastQp() const;
  /// Torque limits used by the QP (URDF effort limits times torque_limit_scale).
  const Eigen::VectorXd& torqueLimits() const;
  /// Contact-point Jacobian (3 x nv, W) and contact frame (columns: rolling direction,
  /// lateral, normal) of wheel i at the last solve.
  const Eigen::MatrixXd& contactJacobian(int wheel) const;
  const Eigen::Matrix3d& contactFrame(int wheel) const;
  /// Drop the QP warm start (e.g. after a long pause).
  void resetWarmStart();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedi
