#pragma once
// Hip-roll (abad) motor torque of one leg in the frontal TRBO model (pedi/generated/frontal.hpp).
// The leg is massless: it carries the leg force f_i from the wheel centre p_w to the abad joint
// p_a, so its motor balances the leg's moment about the joint axis (+x, both legs of Tron1):
//   tau_i = -((p_w - p_a) x f_i)_x = r_z f_y - r_y f_z,   r = p_w - p_a,
//   p_a = p_t + R_x(roll) (a_y, a_z)   (TrbParams::abad_point_B, y and z).
// Positive tau moves the wheel to +y for a hanging leg (abduction of the left leg).
#include "pedi/model/trb_params.hpp"

namespace pedi {

/// tau_i with its first and second derivatives in the variables it depends on,
/// v = [y_t, z_t, roll, y_w, z_w, f_y, f_z] (the torso, wheel i and leg force i of the frontal
/// model).
struct FrontalHipRollTorque {
  double tau_Nm = 0.0;
  double gradient[7] = {};
  /// The non-zero second derivatives: (roll, roll), (f_y, roll), (f_z, roll), (f_z, y_t),
  /// (f_z, y_w), (f_y, z_t), (f_y, z_w).
  double hessian[7] = {};
};
/// Index pairs (into v) of FrontalHipRollTorque::hessian.
inline constexpr int kHipRollHessianRow[7] = {2, 5, 6, 6, 6, 5, 5};
inline constexpr int kHipRollHessianCol[7] = {2, 2, 2, 0, 3, 1, 4};

/// x: frontal state (16), u: frontal input (9), leg: 0 left, 1 right.
FrontalHipRollTorque frontalHipRollTorque(const double* x, const double* u, const TrbParams& params,
                                          int leg);

}  // namespace pedi
