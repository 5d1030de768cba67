#pragma once
// Reduced-order (TRB) parameters from a full-order model: which URDF links form the torso and
// which are lumped into each wheel (the rule of TrbParams::fromLumping, evaluated on the URDF's
// links at the zero configuration). The defaults below are Tron1's.

#include <array>
#include <string>
#include <vector>

#include "pedi/model/trb_params.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi::rbd {

/// Link names for the lumping rule; the defaults are Tron1's (index 0 = left leg).
struct TrbLinkNames {
  /// The torso frame B (the TRB body frame and the frame the lumping input is expressed in).
  std::string base = "base_Link";
  /// Links merged rigidly into the torso (base included).
  std::vector<std::string> torso = {"base_Link",  "limx_imu",    "abad_L_Link",
                                    "hip_L_Link", "abad_R_Link", "hip_R_Link"};
  /// Per leg: links whose mass is placed at the wheel centre.
  std::array<std::vector<std::string>, 2> wheel_bodies = {
      std::vector<std::string>{"knee_L_Link", "wheel_L_Link"},
      std::vector<std::string>{"knee_R_Link", "wheel_R_Link"}};
  /// Per leg: the wheel link (its origin is the wheel centre, its parent joint the axle).
  std::array<std::string, 2> wheel = {"wheel_L_Link", "wheel_R_Link"};
  /// Per leg: the hip-roll (abad) link; its origin is the abad axis point.
  std::array<std::string, 2> abad = {"abad_L_Link", "abad_R_Link"};
  /// Wheel radius [m]; <= 0 takes it from the left wheel link's cylinder collision shape.
  double wheel_radius_m = 0.0;
};

/// The lumping input at the model's zero configuration (base frame = world). Throws
/// std::invalid_argument naming a missing link, a link without inertial, or a wheel without
/// a cylinder collision shape when the radius is not given.
TrbLumpingInput trbLumpingInput(const RobotModel& robot, const TrbLinkNames& names = {});
/// The TRB parameters of a full-order robot: TrbParams::fromLumping(trbLumpingInput(robot,
/// names)). For the project's Tron1 URDF this reproduces TrbParams::tron1().
TrbParams trbParamsFromUrdf(const RobotModel& robot, const TrbLinkNames& names = {});

}  // namespace pedi::rbd
