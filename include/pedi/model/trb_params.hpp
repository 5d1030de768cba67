#pragma once
// Physical parameters of the three-rigid-bodies (TRB) model and the rule that lumps a
// full-order robot into it. See docs/model.md ("Lumping the legs") for what the rule costs.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace pedi {

/// One rigid body of the full-order robot at the stance configuration, in base-link coordinates.
struct BodyInertial {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d com_base = Eigen::Vector3d::Zero();          ///< COM in base_Link frame [m]
  Eigen::Matrix3d inertia_com_base = Eigen::Matrix3d::Zero();  ///< about COM, base axes [kg m^2]
};

/// What the lumping rule needs from a full-order robot (filled from the docs/tron1.md tables or
/// from a URDF).
struct TrbLumpingInput {
  std::vector<BodyInertial> torso_bodies;  ///< merged rigidly into the TRB torso
  std::array<std::vector<BodyInertial>, 2>
      wheel_bodies;                                  ///< per leg: merged into the wheel point mass
  std::array<Eigen::Vector3d, 2> wheel_centre_base;  ///< wheel axle centre at stance [m]
  std::array<Eigen::Vector3d, 2> abad_point_base;    ///< a point on the hip-roll axis [m]
  std::array<double, 2>
      wheel_lateral_offset_m{};          ///< delta_i: wheel centre offset along the leg axis
  double wheel_spin_inertia_kgm2 = 0.0;  ///< wheel link about its axle
  double wheel_radius_m = 0.0;
};

/// TRB / TRBO parameters. Every generated function takes them as a runtime array (toArray()),
/// so another robot works by filling this struct (TrbParams::fromLumping, or
/// rbd::trbParamsFromUrdf in pedi/rbd/trb_from_urdf.hpp for a robot with a URDF).
struct TrbParams {
  double torso_mass_kg = 0.0;
  Eigen::Matrix3d torso_inertia_B = Eigen::Matrix3d::Identity();  ///< about torso COM, B axes
  double wheel_mass_kg = 0.0;            ///< each wheel body (lumped leg mass included)
  double wheel_spin_inertia_kgm2 = 0.0;  ///< I_w about the axle
  double wheel_radius_m = 0.0;
  double gravity_mps2 = 9.81;
  /// Point on the hip-roll (abad) axis, torso frame, relative to the torso COM [m]; [0] left.
  std::array<Eigen::Vector3d, 2> abad_point_B{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// delta_i: lateral offset of the wheel centre along the hip/knee/wheel axes (+left) [m].
  std::array<double, 2> wheel_lateral_offset_m{0.0, 0.0};
  /// Wheel centres at the stance configuration, torso frame, relative to the torso COM [m].
  std::array<Eigen::Vector3d, 2> wheel_centre_stance_B{Eigen::Vector3d::Zero(),
                                                       Eigen::Vector3d::Zero()};
  /// Where the torso COM sits in the robot's base_Link frame (maps TRB <-> full-order states).
  Eigen::Vector3d torso_com_in_base = Eigen::Vector3d::Zero();
  Eigen::Vector3d terrain_normal_W =
      Eigen::Vector3d::UnitZ();  ///< unit normal of the contact surface

  // Object (TRBO models).
  double object_mass_kg = 2.0;
  Eigen::Vector3d object_axis_W =
      Eigen::Vector3d::UnitY();                      ///< TRBO-1D slide axis e_o (unit, horizontal)
  std::array<bool, 2> wheel_on_object{false, true};  ///< which wheels press on the object

  /// Tron1 wheel-foot (WF_TRON1A), lumped from the published link table (docs/model.md).
  static TrbParams tron1();
  /// The Tron1 body table at q = 0 that tron1() lumps (also what a URDF of Tron1 must reproduce).
  static TrbLumpingInput tron1LumpingInput();
  /// Lumping rule: torso bodies merged rigidly (parallel-axis theorem); wheel bodies' masses
  /// placed at the wheel centre; the wheel's spin inertia about the axle kept.
  static TrbParams fromLumping(const TrbLumpingInput& in);

  /// Throws std::invalid_argument naming the offending field: masses, spin inertia, radius and
  /// gravity finite and > 0; torso_inertia_B symmetric positive definite and physical (triangle
  /// inequality); abad points, lateral offsets, stance wheel centres and torso_com_in_base
  /// finite; terrain_normal_W and object_axis_W unit vectors.
  void validate() const;

  /// Total mass of the three bodies [kg].
  double totalMass() const { return torso_mass_kg + 2.0 * wheel_mass_kg; }

  /// Fills the generated parameter array (size generated::kNumParams, layout in param_layout.hpp).
  void toArray(double* p) const;
};

}  // namespace pedi
