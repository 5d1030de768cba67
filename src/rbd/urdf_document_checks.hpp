#pragma once
// Checks of a URDF document before urdfdom reads it (internal to RobotModel's loader):
// urdfdom accepts a document that holds an unreadable number and uses 0 in its place, and
// its XML parser recurses once per nesting level, so what it is given must already be sane.
// Every check throws std::invalid_argument("URDF: ...") naming what is wrong and where.

#include <string>

namespace pedi::rbd::detail {

/// The text of a URDF file: refuses what is not a regular file or is over
/// urdf_limits::kMaxBytes (without reading more than that).
std::string readUrdfFile(const std::string& path);

/// Size, nesting depth and DOCTYPE of the raw text, then, on the parsed XML: one <robot>, link
/// and joint counts, no link with two parents and no cycle of joints, and every numeric
/// attribute that urdfdom reads (each number finite, written as a plain decimal and in range,
/// vectors with the right count), naming the link or joint, the element and the attribute.
void checkUrdfDocument(const std::string& xml);

}  // namespace pedi::rbd::detail
