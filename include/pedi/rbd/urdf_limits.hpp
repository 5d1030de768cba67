#pragma once
// What RobotModel::fromUrdfFile / fromUrdfString accept before any value is used: documents
// beyond these sizes are refused with a message that names the limit (docs/robustness.md).

#include <cstddef>

namespace pedi::rbd::urdf_limits {

/// Largest URDF text (a Tron1 URDF is about 20 KiB; meshes live in their own files).
inline constexpr std::size_t kMaxBytes = std::size_t{16} << 20;
/// Deepest element nesting (a URDF needs about 6; checked before the XML parser, which
/// recurses per level, sees the text).
inline constexpr int kMaxElementDepth = 64;
/// Most <link> (and, separately, <joint>) elements.
inline constexpr int kMaxLinks = 1024;
/// Largest |coordinate| of any <origin xyz>, and largest box / cylinder / sphere size.
inline constexpr double kMaxLength_m = 1e3;
/// Largest |angle| of any <origin rpy>.
inline constexpr double kMaxAngle_rad = 1e3;
/// Largest <mass value>.
inline constexpr double kMaxMass_kg = 1e6;
/// Largest |entry| of an <inertia>.
inline constexpr double kMaxInertia_kgm2 = 1e6;

}  // namespace pedi::rbd::urdf_limits
