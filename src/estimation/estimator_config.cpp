#include <cmath>
#include <stdexcept>
#include <string>

#include "common/config_checks.hpp"
#include "pedi/estimation/estimator_config.hpp"
#include "pedi/estimation/estimator_io.hpp"

namespace pedi {

namespace {
void require(bool ok, const char* what) { detail::require(ok, "StateEstimatorConfig", what); }
using detail::isNonNegative;
using detail::isPositive;
}  // namespace

void StateEstimatorConfig::validate() const {
  require(!base_frame.empty(), "base_frame must not be empty");
  require(!wheel_frames[0].empty() && !wheel_frames[1].empty(), "wheel_frames must not be empty");
  require(wheel_frames[0] != wheel_frames[1], "wheel_frames: the two wheels must differ");
  require(wheel_frames[0] != base_frame && wheel_frames[1] != base_frame,
          "wheel_frames: a wheel frame must not be the base frame");
  require(isPositive(wheel_radius_m), "wheel_radius_m must be positive");
  require(std::isfinite(ground_height_m), "ground_height_m must be finite");
  require(isPositive(rate_hz), "rate_hz must be positive");
  require(isPositive(max_dt_s), "max_dt_s must be positive");
  require(isNonNegative(orientation_std_rad), "orientation_std_rad must be >= 0");
  require(isNonNegative(gyro_std_radps), "gyro_std_radps must be >= 0");
  require(isNonNegative(accelerometer_std_mps2), "accelerometer_std_mps2 must be >= 0");
  require(isNonNegative(joint_velocity_std_radps), "joint_velocity_std_radps must be >= 0");
  require(isPositive(attitude_time_constant_s), "attitude_time_constant_s must be positive");
  require(isNonNegative(yaw_time_constant_s), "yaw_time_constant_s must be >= 0");
  require(isNonNegative(gyro_bias_time_constant_s), "gyro_bias_time_constant_s must be >= 0");
  require(isNonNegative(max_gyro_bias_radps), "max_gyro_bias_radps must be >= 0");
  require(isNonNegative(accelerometer_bias_walk_mps2_per_sqrt_s),
          "accelerometer_bias_walk_mps2_per_sqrt_s must be >= 0");
  require(isNonNegative(initial_accelerometer_bias_std_mps2),
          "initial_accelerometer_bias_std_mps2 must be >= 0");
  require(isPositive(acceleration_process_std_mps2),
          "acceleration_process_std_mps2 must be positive");
  require(isPositive(rolling_velocity_std_mps), "rolling_velocity_std_mps must be positive");
  require(isPositive(object_velocity_std_factor), "object_velocity_std_factor must be positive");
  require(isPositive(contact_height_std_m), "contact_height_std_m must be positive");
  require(isPositive(velocity_gate_chi2), "velocity_gate_chi2 must be positive");
  require(isNonNegative(trust_time_constant_s), "trust_time_constant_s must be >= 0");
  require(isPositive(initial_height_std_m), "initial_height_std_m must be positive");
  require(isPositive(initial_velocity_std_mps), "initial_velocity_std_mps must be positive");
}

const char* toString(EstimatorStatus status) {
  switch (status) {
    case EstimatorStatus::Ok:
      return "Ok";
    case EstimatorStatus::InvalidInput:
      return "InvalidInput";
  }
  return "unknown";
}

}  // namespace pedi
