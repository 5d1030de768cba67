#pragma once
// What a wheel does during an interval: the mode of the NMPC's contact schedule
// (nmpc/contact_schedule.hpp) and of the whole-body controller's wheel references (wbc/wbc.hpp).
#include <cstdint>

namespace pedi {

enum class ContactMode : std::uint8_t {
  Ground,  ///< rolling on the ground: contact acceleration 0, friction with the ground
  Object,  ///< rolling on an object's top: moves with the object, friction with the object
  Swing    ///< in the air: no contact force, contact point above the ground
};

}  // namespace pedi
