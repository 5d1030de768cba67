#pragma once
// State estimator at 1 kHz: IMU + joint encoders -> the full-order state the controllers use
// (docs/estimation.md).
//
//   pedi::StateEstimator est(robot);                  // StateEstimatorConfig{} (Tron1)
//   est.reset(p0);                                    // odometry origin
//   // every tick:
//   pedi::EstimatorInput in;  in.time_s = t;  in.imu = ...;  in.joint_q = ...;  in.joint_dq = ...;
//   in.modes = {mode_left, mode_right};               // the contact schedule
//   const pedi::EstimatorOutput& out = est.update(in);
//   ctrl.computeTorques(t, out.state);
//
// Orientation: the gyro, less its bias estimate, integrated and pulled towards the IMU's
// orientation (a complementary filter whose integral state is the gyro bias); angular velocity:
// the gyro less its bias. Base position and velocity and the accelerometer bias: a linear Kalman
// filter predicted with the accelerometer (less its bias, rotated to W, gravity removed) and
// corrected, per wheel in
// contact, by the base velocity its rolling implies (WheelOdometry) and by its contact height;
// a chi-square gate on each wheel's velocity innovation rejects a slipping wheel. Joints: the
// encoders. x-y position is dead reckoning and drifts; yaw is the IMU's (or the gyro's) heading.
//
// update() never throws and never allocates; bad input returns InvalidInput and keeps the last
// estimate.
#include <Eigen/Core>

#include "pedi/estimation/estimator_config.hpp"
#include "pedi/estimation/estimator_io.hpp"
#include "pedi/estimation/wheel_odometry.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi {

class StateEstimator {
 public:
  /// Throws std::invalid_argument for an invalid configuration or missing frames. `robot` must
  /// outlive the estimator.
  explicit StateEstimator(const rbd::RobotModel& robot, const StateEstimatorConfig& config = {});

  /// Starts again from base position p0 and velocity v0 (W); the height is then taken from the
  /// first contact measurements (its initial variance is large), the orientation from the first
  /// IMU sample.
  void reset(const Eigen::Vector3d& position_W = Eigen::Vector3d::Zero(),
             const Eigen::Vector3d& velocity_W = Eigen::Vector3d::Zero());

  /// One step. No allocation, no exceptions.
  const EstimatorOutput& update(const EstimatorInput& input);

  const EstimatorOutput& output() const { return out_; }
  const StateEstimatorConfig& config() const { return cfg_; }
  /// The kinematics of the last step (wheel contact points, implied base velocities).
  const WheelOdometry& odometry() const { return odo_; }

 private:
  bool valid(const EstimatorInput& in) const;

  const rbd::RobotModel& robot_;
  StateEstimatorConfig cfg_;
  WheelOdometry odo_;
  EstimatorOutput out_;
  Eigen::VectorXd q_, v_;          ///< kinematics input (estimate + sensors)
  Eigen::Matrix<double, 9, 1> x_;  ///< [p_B; v_B (W); accelerometer bias (IMU frame)]
  Eigen::Matrix<double, 9, 9> P_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();  ///< IMU frame
  Eigen::Vector4d quat_ = Eigen::Vector4d(1, 0, 0, 0);   ///< w, x, y, z
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jrest_;       ///< workspace 3 x (nv - 3)
  double t_last_ = 0.0;
  bool started_ = false;  ///< a first valid sample has set the orientation and time
};

}  // namespace pedi
