// libFuzzer target: RobotModel::fromUrdfString on arbitrary bytes. Refusing with
// std::invalid_argument is the only allowed failure; any other exception, crash, leak or
// sanitizer report is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "pedi/rbd/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const pedi::rbd::RobotModel model = pedi::rbd::RobotModel::fromUrdfString(xml);
    if (!(model.totalMass() > 0.0) || !std::isfinite(model.totalMass())) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
