#include "pedi/hw/tron1/safety_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pedi::hw::tron1 {
namespace {

void positive(double v, const char* name) {
  if (!(std::isfinite(v) && v > 0.0))
    throw std::invalid_argument(std::string("hw::tron1::SafetyConfig: ") + name +
                                " must be finite and > 0");
}
void nonNegative(double v, const char* name) {
  if (!(std::isfinite(v) && v >= 0.0))
    throw std::invalid_argument(std::string("hw::tron1::SafetyConfig: ") + name +
                                " must be finite and >= 0");
}

}  // namespace

void SafetyConfig::validate() const {
  positive(effort_scale, "effort_scale");
  positive(velocity_scale, "velocity_scale");
  nonNegative(max_kp, "max_kp");
  nonNegative(max_kd, "max_kd");
  nonNegative(limit_margin_rad, "limit_margin_rad");
  nonNegative(limit_spring_kp, "limit_spring_kp");
  nonNegative(soft_start_s, "soft_start_s");
  nonNegative(damping_kd, "damping_kd");
  if (max_stale_cycles < 0)
    throw std::invalid_argument("hw::tron1::SafetyConfig: max_stale_cycles must be >= 0");
  nonNegative(position_tolerance_rad, "position_tolerance_rad");
  positive(velocity_trip_factor, "velocity_trip_factor");
  positive(torque_trip_factor, "torque_trip_factor");
  positive(imu_quat_norm_tol, "imu_quat_norm_tol");
  positive(max_gyro_radps, "max_gyro_radps");
  positive(max_acc_mps2, "max_acc_mps2");
}

}  // namespace pedi::hw::tron1
