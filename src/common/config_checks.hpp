#pragma once
// Checks shared by the configs' validate(): a failed one throws std::invalid_argument naming the
// config and the field.
#include <cmath>
#include <stdexcept>
#include <string>

namespace pedi::detail {

inline bool isPositive(double x) { return std::isfinite(x) && x > 0.0; }
inline bool isNonNegative(double x) { return std::isfinite(x) && x >= 0.0; }

/// Throws std::invalid_argument("<config>: <what>") unless ok.
inline void require(bool ok, const char* config, const char* what) {
  if (!ok) throw std::invalid_argument(std::string(config) + ": " + what);
}

}  // namespace pedi::detail
