#pragma once
// Layout of the runtime parameter array taken by every generated function.
// Placeholder until codegen/generate.py writes it.
namespace pedi::generated {
inline constexpr int kPTorsoMass = 0;
inline constexpr int kPWheelMass = 1;
inline constexpr int kPWheelSpinInertia = 2;
inline constexpr int kPWheelRadius = 3;
inline constexpr int kPGravity = 4;
inline constexpr int kPTorsoInertia = 5;     // xx, yy, zz, xy, xz, yz (torso frame, about COM)
inline constexpr int kPTorsoInertiaInv = 11; // same packing, of the inverse
inline constexpr int kPAbadPoint0 = 17;
inline constexpr int kPAbadPoint1 = 20;
inline constexpr int kPWheelOffset0 = 23;
inline constexpr int kPWheelOffset1 = 24;
inline constexpr int kPTerrainNormal = 25;
inline constexpr int kPObjectMass = 28;
inline constexpr int kPObjectAxis = 29;
inline constexpr int kPOnObject0 = 32;
inline constexpr int kPOnObject1 = 33;
inline constexpr int kNumParams = 34;
}  // namespace pedi::generated
