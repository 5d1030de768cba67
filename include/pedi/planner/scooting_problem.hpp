#pragma once
// The scooting task for the robot-object motion planner (paper Sec. V-A, VI-B): the sagittal
// TRBO model (pedi/generated/sagittal.hpp), a pre-defined stick/slip schedule of the
// object-ground contact, the wheel contact schedule, limits and cost weights.
#include <Eigen/Core>
#include <vector>

#include "pedi/model/trb_params.hpp"
#include "pedi/planner/slide_phase.hpp"

namespace pedi {

/// The scooting schedule's phases (`on_object`: the lumped wheel presses on the board).
using ScootingPhase = SlidePhase;

/// Limits of the sagittal model. Forces and torques are those of the lumped wheel body (both
/// legs / both wheels together).
struct ScootingLimits {
  double leg_force_max = 800.0;    ///< |f_x|, |f_z| (2 legs x 400 N) [N]
  double wheel_torque_max = 80.0;  ///< |tau| (2 wheels x 40 Nm) [Nm]
  double lambda_z_min = 20.0;      ///< minimum normal force while on the object [N]
  double lambda_z_max = 1000.0;    ///< (2 wheels x 500 N) [N]
  double mu_wheel_object = 1.0;    ///< paper Table I
  double mu_object_ground = 0.3;   ///< paper Table I
  double pitch_max = 0.4;          ///< |pitch| [rad]
  double torso_height_min = 0.45;  ///< z_t - z_w range [m] (leg length in the sagittal plane)
  double torso_height_max = 0.62;
  double torso_offset_max = 0.15;  ///< |x_t - x_w| [m]
  double torso_speed_max = 0.6;    ///< |xdot_t| (a moderate scooting gait, not a sprint) [m/s]
  double object_speed_max = 0.3;   ///< |xdot_o| while sliding [m/s]
};

struct ScootingWeights {
  double displacement = 100.0;  ///< -w (x_o(T) - x_o(0)) when no target is set [1/m]
  double leg_force = 1e-5;      ///< h (f - f_static)^2 [1/(N^2 s)]
  double wheel_torque = 1e-3;   ///< h tau^2
  double grf = 1e-5;            ///< h (lambda - lambda_static)^2
  double object_force = 1e-6;   ///< h f_o^2
  double input_rate = 1e-5;     ///< (u_{k+1} - u_k)^2 on every input [1/N^2]
  double pitch_rate = 1e-2;     ///< h pitch_dot^2
};

enum class ScootingBoundary {
  Rest,      ///< start at x_init, end at rest anywhere
  Periodic,  ///< start at x_init, end at rest in the same pose relative to the object (a cycle)
};

struct ScootingProblem {
  TrbParams params = TrbParams::tron1();  ///< object_mass_kg is the board's mass
  std::vector<ScootingPhase> phases;
  ScootingLimits limits;
  ScootingWeights weights;
  ScootingBoundary boundary = ScootingBoundary::Periodic;
  /// Initial sagittal state [x_t, z_t, pitch, x_w, z_w, phi, x_o; rates]; rates must be zero for
  /// Periodic. The wheel height z_w is kept while on the object.
  Eigen::Matrix<double, 14, 1> x_init = Eigen::Matrix<double, 14, 1>::Zero();
  /// Target object displacement [m]; <= 0 (default): maximise the displacement instead.
  double target_displacement_m = 0.0;

  int numIntervals() const;
  double duration() const;

  /// Sagittal state of Tron1 standing balanced with its wheels on a board of height
  /// `board_height_m` (torso COM above the wheel centre, zero rates, x_o = 0).
  static Eigen::Matrix<double, 14, 1> standingState(const TrbParams& p,
                                                    double board_height_m = 0.0);
  /// The scooting cycle: accelerate (stick), brake (slip, forward), settle (stick); 4 kg board.
  static ScootingProblem scootingCycle(double t_accelerate_s = 0.5, double t_brake_s = 0.2,
                                       double t_settle_s = 0.5, double dt_s = 0.02);
};

}  // namespace pedi
