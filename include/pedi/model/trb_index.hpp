#pragma once
// Named offsets into the TRB state x = [q; qdot] (28) and input u (14); conventions in
// docs/model.md. Wheel index i: 0 = left leg (paper's 1), 1 = right leg (paper's 2).

namespace pedi::trb {

inline constexpr int kNq = 14;  ///< configuration size
inline constexpr int kNx = 28;  ///< state size [q; qdot]
inline constexpr int kNu = 14;  ///< input size

// Configuration offsets (valid in q, and in x for positions; add kVel for the rates).
inline constexpr int kTorsoPos = 0;    ///< p_t, torso COM in W [m] (3)
inline constexpr int kTorsoEuler = 3;  ///< Theta_t = [roll, pitch, yaw], ZYX Euler [rad] (3)
inline constexpr int wheelPos(int i) { return 6 + 4 * i; }    ///< p_wi, wheel centre in W [m] (3)
inline constexpr int wheelAngle(int i) { return 9 + 4 * i; }  ///< phi_wi, wheel spin angle [rad]
inline constexpr int kVel = kNq;                              ///< offset of qdot inside x

// Input offsets.
inline constexpr int legForce(int i) { return 4 * i; }  ///< f_i: leg force ON THE TORSO, W [N] (3)
inline constexpr int wheelTorque(int i) {
  return 3 + 4 * i;
}  ///< tau_i: motor torque on wheel about +a_i [Nm]
inline constexpr int grf(int i) {
  return 8 + 3 * i;
}  ///< lambda_i: contact force on wheel i, W [N] (3)

}  // namespace pedi::trb

namespace pedi::trbo1d {
// TRBO-1D: TRB state plus the object coordinate s_o along the slide axis e_o (paper eqs. 21-23).
inline constexpr int kNq = 15;
inline constexpr int kNx = 30;         ///< [q_trb(14), s_o, qdot_trb(14), sdot_o]
inline constexpr int kNu = 15;         ///< [u_trb(14), f_o]
inline constexpr int kObjectPos = 14;  ///< s_o [m]
inline constexpr int kVel = kNq;
inline constexpr int kObjectFriction = 14;  ///< f_o: ground friction on the object along e_o [N]
}  // namespace pedi::trbo1d

namespace pedi::sagittal {
// Sagittal planar TRBO (scooting): torso (x, z, pitch), one lumped wheel body (x, z, phi), object
// x_o.
inline constexpr int kNq = 7;
inline constexpr int kNx = 14;
inline constexpr int kNu = 6;  ///< [f_x, f_z, tau, lambda_x, lambda_z, f_o]
inline constexpr int kTorsoX = 0, kTorsoZ = 1, kPitch = 2, kWheelX = 3, kWheelZ = 4,
                     kWheelAngle = 5, kObjectX = 6;
inline constexpr int kVel = kNq;
inline constexpr int kForceX = 0, kForceZ = 1, kTorque = 2, kGrfX = 3, kGrfZ = 4,
                     kObjectFriction = 5;
}  // namespace pedi::sagittal

namespace pedi::frontal {
// Frontal planar TRBO (lateral sliding): torso (y, z, roll), wheels (y, z) each, object y_o.
inline constexpr int kNq = 8;
inline constexpr int kNx = 16;
inline constexpr int kNu = 9;  ///< [f_1(y,z), f_2(y,z), lambda_1(y,z), lambda_2(y,z), f_o]
inline constexpr int kTorsoY = 0, kTorsoZ = 1, kRoll = 2, kObjectY = 7;
inline constexpr int wheelY(int i) { return 3 + 2 * i; }
inline constexpr int wheelZ(int i) { return 4 + 2 * i; }
inline constexpr int kVel = kNq;
inline constexpr int legForce(int i) { return 2 * i; }  ///< (y, z)
inline constexpr int grf(int i) { return 4 + 2 * i; }   ///< (y, z)
inline constexpr int kObjectFriction = 8;
}  // namespace pedi::frontal
