#pragma once
// Inputs and outputs of one state-estimator step (docs/estimation.md).
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "pedi/wbc/wbc.hpp"

namespace pedi {

/// One IMU sample. The IMU frame is the base frame, at the base origin.
struct ImuMeasurement {
  Eigen::Vector4d quat_wxyz = Eigen::Vector4d(1, 0, 0, 0);  ///< W <- IMU (w, x, y, z)
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();     ///< angular velocity, IMU frame
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();       ///< specific force, IMU frame
};

struct EstimatorInput {
  double time_s = 0.0;
  ImuMeasurement imu;
  Eigen::VectorXd joint_q, joint_dq;  ///< encoders, RobotModel::joints() order
  /// Scheduled contact of each wheel ([0] left, [1] right): Swing wheels are not used.
  std::array<ContactMode, 2> modes{ContactMode::Ground, ContactMode::Ground};
  /// Velocity of the surface under a wheel in Object mode (W), e.g. the object observer's
  /// estimate: the wheel rolls on it, so its measurement is v_B = surface - J_rest [omega; qdot].
  /// Not used in the other modes.
  std::array<Eigen::Vector3d, 2> surface_velocity_W{Eigen::Vector3d::Zero(),
                                                    Eigen::Vector3d::Zero()};
};

enum class EstimatorStatus : std::uint8_t {
  Ok,            ///< the estimate was updated
  InvalidInput,  ///< wrong sizes, a non-finite value or time not advancing: estimate kept
};

const char* toString(EstimatorStatus status);

struct EstimatorOutput {
  EstimatorStatus status = EstimatorStatus::InvalidInput;
  /// q = [p_B, quat w,x,y,z, joints], v = [v_B in W, omega_B in B, joint rates] (rbd).
  WbcState state;
  /// Variances of the Kalman filter: base position (3) and velocity (3), W.
  Eigen::Matrix<double, 6, 1> variance = Eigen::Matrix<double, 6, 1>::Zero();
  /// IMU bias estimates (IMU frame): the gyro's (attitude filter) and the accelerometer's
  /// (Kalman filter, with its variances); zero where not estimated.
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerometer_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerometer_bias_variance = Eigen::Vector3d::Zero();
  /// Per wheel, in [0, 1]: 0 for a Swing wheel or one whose velocity innovation failed the gate
  /// (slipping, or on a moving surface), rising to 1 while it passes.
  std::array<double, 2> contact_trust{0.0, 0.0};
  /// Per wheel: normalised innovation squared of the velocity measurement (0 when not used).
  std::array<double, 2> velocity_nis{0.0, 0.0};
  /// Per wheel: the measurement was used this step.
  std::array<bool, 2> wheel_used{false, false};
  long steps = 0;            ///< successful updates since reset()
  long rejected_inputs = 0;  ///< InvalidInput steps since reset()
};

}  // namespace pedi
