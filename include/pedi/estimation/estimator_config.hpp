#pragma once
// Settings of the state estimator (docs/estimation.md). Defaults are Tron1's: its frames, the
// wheel radius, and noise figures matching the simulated sensors (sim::SensorNoise::tron1()).
#include <array>
#include <string>

namespace pedi {

struct StateEstimatorConfig {
  std::string base_frame = "base_Link";  ///< the floating base; the IMU sits at its origin
  std::array<std::string, 2> wheel_frames{"wheel_L_Link", "wheel_R_Link"};  ///< [0] left, [1] right
  double wheel_radius_m = 0.127;
  double ground_height_m = 0.0;  ///< height of the ground under a wheel in ContactMode::Ground

  /// Nominal rate [Hz]; the step is the input time difference, limited to max_dt_s.
  double rate_hz = 1000.0;
  double max_dt_s = 0.01;

  // ---- sensor noise (standard deviations per sample at the rate above) ----------------------
  /// IMU orientation, per axis (variance 0.0012 in the LimX Gazebo model of Tron1) [rad].
  double orientation_std_rad = 0.034641016151377546;
  /// Gyro (variance 0.0004) [rad/s].
  double gyro_std_radps = 0.02;
  /// Accelerometer (variance 0.01) [m/s^2].
  double accelerometer_std_mps2 = 0.1;
  /// Encoder velocity [rad/s].
  double joint_velocity_std_radps = 0.01;

  // ---- attitude filter -------------------------------------------------------------------------
  /// The orientation is the gyro's integral pulled towards the IMU's orientation with this time
  /// constant [s] for roll and pitch (white orientation noise is averaged over it).
  double attitude_time_constant_s = 0.5;
  /// Same for yaw; 0 integrates the gyro alone (yaw then drifts with the gyro's bias and noise
  /// instead of following the IMU's own heading).
  double yaw_time_constant_s = 0.5;

  // ---- IMU bias states -------------------------------------------------------------------------
  /// Gyro bias (IMU frame): the attitude filter's integral state. It integrates the correction
  /// the filter applies, over this time constant [s]; with the attitude time constant tau the
  /// error dynamics are s^2 + s / tau + 1 / (tau tau_b) (slow pole about 1 / tau_b for tau_b >>
  /// tau). 0 estimates no gyro bias. Yaw's bias is estimated only with yaw_time_constant_s > 0.
  double gyro_bias_time_constant_s = 10.0;
  /// The gyro bias estimate is held within +- this per axis [rad/s].
  double max_gyro_bias_radps = 0.1;
  /// Accelerometer bias (IMU frame): three more states of the Kalman filter, a random walk of
  /// this density [m/s^2 / sqrt(s)]. With initial_accelerometer_bias_std_mps2 = 0 the bias is
  /// not estimated (it stays 0).
  double accelerometer_bias_walk_mps2_per_sqrt_s = 3e-3;
  double initial_accelerometer_bias_std_mps2 = 0.1;

  // ---- position / velocity Kalman filter -------------------------------------------------------
  /// Process noise of the acceleration [m/s^2] (the accelerometer's noise plus what the model
  /// leaves out: attitude error times gravity, vibration), white per step: each step adds
  /// (std dt)^2 to the velocity variance and (std dt^2 / 2)^2 to the position variance.
  double acceleration_process_std_mps2 = 0.5;
  /// Model error of a wheel's rolling velocity measurement [m/s] (contact patch, tyre, small
  /// slip), added to what the gyro and encoder noise give through the leg's Jacobian.
  double rolling_velocity_std_mps = 0.02;
  /// Extra factor on that error on an object (its surface may move a little).
  double object_velocity_std_factor = 2.0;
  /// Contact height measurement [m] (ground flatness, tyre compression).
  double contact_height_std_m = 0.005;
  /// Chi-square gate on a wheel's 3-d velocity innovation (16.27: 3 dof, p = 0.999).
  double velocity_gate_chi2 = 16.27;
  /// Contact trust follows accept (1) / reject (0) with this time constant [s].
  double trust_time_constant_s = 0.02;

  /// Initial standard deviations (reset()).
  double initial_height_std_m = 0.5;
  double initial_velocity_std_mps = 0.5;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

}  // namespace pedi
