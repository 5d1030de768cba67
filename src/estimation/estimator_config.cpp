#include <cmath>
#include <stdexcept>
#include <string>

#include "pedi/estimation/estimator_config.hpp"
#include "pedi/estimation/estimator_io.hpp"

namespace pedi {

namespace {
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("StateEstimatorConfig: ") + what);
}
bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool nonNegative(double x) { return std::isfinite(x) && x >= 0.0; }
}  // namespace

void StateEstimatorConfig::validate() const {
  require(!base_frame.empty(), "base_frame must not be empty");
  require(!wheel_frames[0].empty() && !wheel_frames[1].empty(), "wheel_frames must not be empty");
  require(wheel_frames[0] != wheel_frames[1], "wheel_frames: the two wheels must differ");
  require(wheel_frames[0] != base_frame && wheel_frames[1] != base_frame,
          "wheel_frames: a wheel frame must not be the base frame");
  require(positive(wheel_radius_m), "wheel_radius_m must be positive");
  require(std::isfinite(ground_height_m), "ground_height_m must be finite");
  require(positive(rate_hz), "rate_hz must be positive");
  require(positive(max_dt_s), "max_dt_s must be positive");
  require(nonNegative(orientation_std_rad), "orientation_std_rad must be >= 0");
  require(nonNegative(gyro_std_radps), "gyro_std_radps must be >= 0");
  require(nonNegative(accelerometer_std_mps2), "accelerometer_std_mps2 must be >= 0");
  require(nonNegative(joint_velocity_std_radps), "joint_velocity_std_radps must be >= 0");
  require(positive(attitude_time_constant_s), "attitude_time_constant_s must be positive");
  require(nonNegative(yaw_time_constant_s), "yaw_time_constant_s must be >= 0");
  require(nonNegative(gyro_bias_time_constant_s), "gyro_bias_time_constant_s must be >= 0");
  require(nonNegative(max_gyro_bias_radps), "max_gyro_bias_radps must be >= 0");
  require(nonNegative(accelerometer_bias_walk_mps2_per_sqrt_s),
          "accelerometer_bias_walk_mps2_per_sqrt_s must be >= 0");
  require(nonNegative(initial_accelerometer_bias_std_mps2),
          "initial_accelerometer_bias_std_mps2 must be >= 0");
  require(positive(acceleration_process_std_mps2),
          "acceleration_process_std_mps2 must be positive");
  require(positive(rolling_velocity_std_mps), "rolling_velocity_std_mps must be positive");
  require(positive(object_velocity_std_factor), "object_velocity_std_factor must be positive");
  require(positive(contact_height_std_m), "contact_height_std_m must be positive");
  require(positive(velocity_gate_chi2), "velocity_gate_chi2 must be positive");
  require(nonNegative(trust_time_constant_s), "trust_time_constant_s must be >= 0");
  require(positive(initial_height_std_m), "initial_height_std_m must be positive");
  require(positive(initial_velocity_std_mps), "initial_velocity_std_mps must be positive");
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
