#pragma once
// Gains, weights and limits of the whole-body controller (docs/wbc.md), with Tron1 defaults
// and a YAML loader. Every vector gain is per world axis (x, y, z).

#include <Eigen/Core>
#include <array>
#include <string>

namespace pedi {

struct WbcConfig {
  static constexpr int kMaxQpIterations = 1000000;  ///< qp_max_iterations' upper bound

  // ---- model hookup -------------------------------------------------------------------------
  std::string base_frame = "base_Link";  ///< the torso (floating base) frame of the URDF
  /// Wheel frames (origin = wheel centre, moved by the wheel axle joint); [0] left, [1] right.
  std::array<std::string, 2> wheel_frames{"wheel_L_Link", "wheel_R_Link"};
  double wheel_radius_m = 0.127;
  /// The torso point whose position the controller tracks, in the base frame. A
  /// default-constructed config has the base origin; WbcConfig::tron1() (and the YAML loaders)
  /// set the TRB torso COM (base + IMU + abad + hip links lumped,
  /// TrbParams::tron1().torso_com_in_base), so that the NMPC's TRB torso position can be passed
  /// unchanged.
  Eigen::Vector3d torso_point_in_base{0.0, 0.0, 0.0};

  // ---- task gains (PD on the reference + its feed-forward acceleration) ----------------------
  Eigen::Vector3d kp_torso_position{100.0, 100.0, 100.0};  ///< 1/s^2
  Eigen::Vector3d kd_torso_position{20.0, 20.0, 20.0};     ///< 1/s
  Eigen::Vector3d kp_torso_orientation{150.0, 150.0, 150.0};
  Eigen::Vector3d kd_torso_orientation{25.0, 25.0, 25.0};
  Eigen::Vector3d kp_wheel_position{150.0, 150.0, 150.0};  ///< wheel centre
  Eigen::Vector3d kd_wheel_position{25.0, 25.0, 25.0};
  Eigen::Vector3d kd_contact_velocity{20.0, 20.0, 20.0};  ///< contact-point velocity damping

  // ---- task weights (the cost is sum_j |J_j qdd + Jdot_j v - a_j|^2_W + ...) -----------------
  Eigen::Vector3d w_torso_position{100.0, 100.0, 100.0};
  Eigen::Vector3d w_torso_orientation{100.0, 100.0, 100.0};
  Eigen::Vector3d w_wheel_position{10.0, 10.0, 10.0};        ///< stance wheels
  Eigen::Vector3d w_wheel_position_swing{50.0, 50.0, 50.0};  ///< swing wheels
  Eigen::Vector3d w_contact_velocity{300.0, 300.0, 300.0};
  Eigen::Vector3d w_force{1e-2, 1e-2, 1e-2};  ///< GRF tracking |lambda - lambda_des|^2 (1/N^2)
  double w_torque = 1e-4;                     ///< torque regularisation |tau|^2 (1/(N m)^2)
  double w_joint_acceleration = 1e-6;         ///< |qdd|^2, keeps the QP strictly convex

  // ---- limits --------------------------------------------------------------------------------
  double friction_ground = 0.8;  ///< wheel/ground, paper Table I
  double friction_object = 1.0;  ///< wheel/object, paper Table I
  /// true: the pyramid is inscribed in the cone (|f_t| <= mu/sqrt(2) f_n per axis); false: it
  /// circumscribes it (|f_t| <= mu f_n per axis).
  bool friction_pyramid_inscribed = true;
  double normal_force_min_N = 0.0;
  double normal_force_max_N = 600.0;
  /// Fraction of the URDF effort limits the QP may use (1 = the URDF values).
  double torque_limit_scale = 1.0;

  // ---- solver and fallback -------------------------------------------------------------------
  /// true (default): substitute qdd = M^-1 (S^T tau + J_c^T lambda - h) and solve the QP in
  /// (tau, lambda) only, 14 variables and no equalities for Tron1 (the same minimiser, about 10x
  /// faster); qdd is then recovered from the dynamics. false: the QP in (qdd, tau, lambda) with
  /// the dynamics as equality constraints (28 variables, 14 equalities for Tron1).
  bool eliminate_dynamics = true;
  int qp_max_iterations = 200;
  bool qp_warm_start = true;
  /// Fallback when the QP fails or the input is invalid: tau = -d * qdot_joint, clamped to the
  /// torque limits (d in N m s/rad; docs/tron1.md sec. 6.2: the Tron1 stop command is Kd = 1.0).
  double fallback_joint_damping = 1.0;

  /// Tron1 defaults (the member initialisers, with the torso point of TrbParams::tron1()).
  static WbcConfig tron1();
  /// Starts from tron1() and overrides the keys present. Unknown keys, wrong types or wrong
  /// vector lengths throw std::invalid_argument naming the key. See docs/wbc.md for the keys.
  static WbcConfig fromYamlString(const std::string& yaml);
  static WbcConfig fromYamlFile(const std::string& path);
  /// Throws std::invalid_argument naming the key when a value is out of range: every number
  /// finite; gains, weights, normal_force_min_N and fallback_joint_damping >= 0; w_torque,
  /// w_joint_acceleration, wheel_radius_m, friction, normal_force_max_N (>= the minimum) and
  /// torque_limit_scale > 0; qp_max_iterations in [1, kMaxQpIterations]; frame names non-empty,
  /// the two wheel frames distinct and neither the base frame.
  void validate() const;
};

}  // namespace pedi
