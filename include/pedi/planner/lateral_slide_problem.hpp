#pragma once
// The lateral-slide task for the robot-object motion planner (paper Sec. V-A, VI-B "lateral
// sliding"): the frontal TRBO model (pedi/generated/frontal.hpp) with one wheel on the object
// and the other on the ground, the hip roll doing the work; a pre-defined stick/slip schedule,
// commanded slide distances, limits and cost weights.
#include <Eigen/Core>
#include <vector>

#include "pedi/model/trb_params.hpp"
#include "pedi/planner/slide_phase.hpp"

namespace pedi {

/// Limits of the frontal model, per leg / wheel.
struct LateralSlideLimits {
  double leg_force_max = 400.0;       ///< |f_y|, |f_z| of each leg [N]
  double hip_roll_torque_max = 80.0;  ///< |tau_abad| (Tron1's abad effort limit) [Nm]
  double lambda_z_min = 10.0;         ///< each wheel keeps pressing (on object and ground) [N]
  double lambda_z_max = 500.0;        ///< each wheel [N]
  double mu_wheel_object = 1.0;       ///< paper Table I
  double mu_wheel_ground = 0.8;       ///< paper Table I
  double mu_object_ground = 0.3;      ///< paper Table I
  double roll_max = 0.3;              ///< |roll| [rad]
  double torso_height_min = 0.42;     ///< z_t - z_w of each wheel [m]
  double torso_height_max = 0.62;     ///< [m]
  double wheel_reach_out_m = 0.20;    ///< y_w - y_t beyond its stance value, outward [m]
  double wheel_reach_in_m = 0.08;     ///< ... inward (keeps the wheels apart) [m]
  double torso_speed_max = 0.5;       ///< |ydot_t| [m/s]
  double object_speed_max = 0.3;      ///< |ydot_o| while sliding [m/s]
};

struct LateralSlideWeights {
  double leg_force = 1e-5;     ///< h (f - f_static)^2 [1/(N^2 s)]
  double grf = 1e-5;           ///< h (lambda - lambda_static)^2
  double object_force = 1e-6;  ///< h f_o^2
  double input_rate = 1e-5;    ///< (u_{k+1} - u_k)^2 on every input [1/N^2]
  double roll_rate = 1e-2;     ///< h roll_dot^2
};

struct LateralSlideProblem {
  /// object_mass_kg is the object's mass; wheel_on_object must flag `object_wheel` only.
  TrbParams params = TrbParams::tron1();
  int object_wheel = 1;  ///< the pedipulating wheel: 0 left, 1 right; the other one is on ground
  /// Every phase has the wheel on the object (stepping on and off is the controller's job).
  std::vector<SlidePhase> phases;
  /// One per slip phase, in order: how far the object slides in that phase's direction [m] (> 0).
  std::vector<double> slide_distances_m;
  LateralSlideLimits limits;
  LateralSlideWeights weights;
  /// Initial frontal state [y_t, z_t, roll, y_w1, z_w1, y_w2, z_w2, y_o; rates]; the slide starts
  /// at rest and ends at rest with this torso height and roll.
  Eigen::Matrix<double, 16, 1> x_init = Eigen::Matrix<double, 16, 1>::Zero();

  int numIntervals() const;
  double duration() const;
  /// +1 or -1: the y direction pointing away from the robot on the object wheel's side.
  int awayDirection() const { return object_wheel == 0 ? 1 : -1; }

  /// Frontal state of Tron1 standing (zero roll, zero rates) with wheel `object_wheel` on an
  /// object of height `object_height_m` centred under it (y_o = y of that wheel) and the wheel
  /// moved `reach_out_m` outward from its stance (the torso stays centred between the wheels).
  static Eigen::Matrix<double, 16, 1> standingState(const TrbParams& p, int object_wheel,
                                                    double object_height_m,
                                                    double reach_out_m = 0.0);
  /// Push the object `push_m` away (slip), hold (stick), pull it `pull_m` back (slip); settle
  /// phases (stick) before and after. 1 kg, 0.02 m object under the right wheel (paper Table I,
  /// the under-desk retrieval); pull_m = 0 or push_m = 0 drops that slide and its hold.
  static LateralSlideProblem pushAndPull(double push_m = 0.10, double pull_m = 0.10,
                                         double slide_s = 0.8, double dt_s = 0.02);
};

}  // namespace pedi
