#pragma once
// Configuration of the TRB / TRBO-1D NMPC (paper Sec. V-B), with Tron1 defaults.
// Weights are in the paper's notation: the stage cost is ||x - x_des||^2_Q + ||u - u_des||^2_R
// with Q = diag(state weights), R = diag(input weights) (the OCP layer's 1/2 is compensated).
#include <Eigen/Core>
#include <string>

#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

namespace pedi {

enum class NmpcModel {
  Trb,    ///< three rigid bodies, x[28], u[14]
  Trbo1d  ///< TRB + 1-D object along TrbParams::object_axis_W, x[30], u[15]
};

/// How solve() initialises the solver from the previous solution.
enum class NmpcWarmStart {
  Shift,  ///< shift the previous primal-dual solution one stage (solve() called every dt)
  Keep,   ///< reuse the previous solution unshifted (solve() called faster than dt)
  Cold    ///< always cold start
};

struct NmpcWeights {
  // States (squared-norm weights, paper eq. 14).
  double torso_pos_xy = 20.0, torso_pos_z = 200.0;
  double torso_roll_pitch = 100.0, torso_yaw = 50.0;
  double wheel_pos_xy = 5.0, wheel_pos_z = 50.0;
  double wheel_angle = 0.0;  ///< the spin angle is irrelevant for the task
  double torso_vel_xy = 20.0, torso_vel_z = 10.0;
  double torso_rate_roll_pitch = 5.0, torso_rate_yaw = 20.0;
  double wheel_vel = 2.0, wheel_spin_rate = 0.01;
  double object_pos = 50.0, object_vel = 10.0;  ///< TRBO-1D only
  // Inputs.
  double leg_force = 1e-4, wheel_torque = 1e-2, grf = 1e-4, object_force = 1e-4;
  /// Optional full diagonals (size nx / nu); when non-empty they replace the scalars above.
  Eigen::VectorXd Q_diag, R_diag;
};

struct NmpcLimits {
  double leg_force_max = 400.0;            ///< |f_i| per world component [N]
  double wheel_torque_max = 40.0;          ///< |tau_i| [Nm]
  double lambda_z_max = 500.0;             ///< maximum normal contact force [N]
  double mu_wheel_ground = 0.8;            ///< paper Table I
  double mu_wheel_object = 1.0;            ///< paper Table I
  double mu_object_ground = 0.3;           ///< paper Table I (TRBO Coulomb law)
  bool friction_pyramid_inscribed = true;  ///< true: |l_x|,|l_y| <= mu/sqrt(2) l_z (inner)
  double swing_clearance = 0.02;           ///< contact point height in swing, world z [m]
  int swing_ramp_stages = 3;               ///< clearance ramps up/down over this many stages
  double ground_height = 0.0;              ///< touchdown height of a Ground wheel [m]
  double object_top_height = 0.0;          ///< touchdown height of an Object wheel [m]
};

struct NmpcConfig {
  /// The longest horizon validate() accepts (the solver's memory grows linearly in N; 1000
  /// stages are 20 s at the default dt).
  static constexpr int kMaxHorizon = 1000;

  NmpcModel model = NmpcModel::Trb;
  int horizon = 25;  ///< N, in [2, kMaxHorizon]
  double dt = 0.02;  ///< [s]
  NmpcWeights weights;
  NmpcLimits limits;
  // Terminal cost ||x - x_des||^2_S, S from the DARE at the nominal stance (docs/nmpc.md).
  double dare_discount = 0.99;  ///< gamma < 1: makes the uncontrollable unit modes stable
  double terminal_scale = 1.0;  ///< S multiplier
  // Solver.
  ocp::SolverBackend backend = ocp::SolverBackend::RiccatiIpm;
  NmpcWarmStart warm_start = NmpcWarmStart::Shift;
  int max_iterations = 50;
  double tol = 1e-6;
  double time_limit_s = 1e9;  ///< wall clock; the best iterate is returned with a status
  /// At an iteration / time limit the best iterate is used when its constraint violation is
  /// below this; otherwise the fallback is applied (status kept, fallback = true).
  double accept_primal_residual = 1e-4;
  ocp::RiccatiIpmOptions riccati;  ///< its max_iterations/tol/time limit are overwritten
  ocp::IpoptOcpOptions ipopt;      ///< same

  /// Starts from the defaults above and overrides the keys present (at the top level or under a
  /// `nmpc:` section; nested sections `weights`, `limits`, `riccati`, `ipopt`), then validates.
  /// Unknown keys, wrong types, unknown enum names or wrong vector lengths throw
  /// std::invalid_argument naming the key ("weights.Q_diag"). Keys: docs/nmpc.md.
  static NmpcConfig fromYamlString(const std::string& yaml);
  static NmpcConfig fromYamlFile(const std::string& path);
  /// Throws std::invalid_argument naming the offending key ("limits.mu_wheel_ground"): every
  /// enum a named enumerator, the horizon in [2, kMaxHorizon], every number finite and in its
  /// range (docs/nmpc.md, "Configuration"), and the back ends' options
  /// (RiccatiIpmOptions::check(), IpoptOcpOptions::check(), with max_iterations, tol and
  /// time_limit_s taken from this config).
  void validate() const;
};

}  // namespace pedi
