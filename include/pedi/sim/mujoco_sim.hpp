#pragma once
// MuJoCo plays the Tron1 robot (target pedipulation::sim, MuJoCo 2.2.2). See docs/simulation.md.
//
//   pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot);
//   sim.reset(q0);                                  // rbd convention (robot_model.hpp)
//   sim.setCommand(cmd);                            // zero-order hold
//   for (int i = 0; i < steps; ++i) sim.step();     // drive law + one physics step
//   const pedi::sim::SensorReading& r = sim.sense(); // encoders + IMU, with the configured noise
//
// Joint vectors are in RobotModel::joints() order; the map onto the scene's joints and motors
// is by name, so the URDF and the scene may list them differently.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pedi/rbd/robot_model.hpp"

struct mjModel_;
struct mjData_;

namespace pedi::sim {

/// Absolute path of a scene in the project's models/tron1/ folder.
std::string sceneFile(const std::string& name);

/// The robot standing on flat ground at height `ground_z`: joints at 0 (Tron1's default pose),
/// base upright at the origin with the lowest wheel point `clearance_m` above the ground.
Eigen::VectorXd standingConfiguration(const rbd::RobotModel& robot, const std::string& wheel_frame,
                                      double wheel_radius_m, double clearance_m = 0.001);
/// The same with Tron1's legs bent: joints named hip_* at hip_rad and knee_* at knee_rad (the
/// right leg's, *_R_*, mirrored), the base upright and lowered until the wheel touches. Hip 0.4,
/// knee 1.2 rad is a crouch with the axles under the base.
Eigen::VectorXd crouchedConfiguration(const rbd::RobotModel& robot, double hip_rad, double knee_rad,
                                      const std::string& wheel_frame, double wheel_radius_m,
                                      double clearance_m = 0.001);

/// Torso motion read from a full state (rbd convention): what the examples report.
struct TorsoMotion {
  Eigen::Vector3d position_W, rpy, velocity_W, omega_W;
  double forward_speed_mps = 0.0;  ///< velocity along the heading (yaw) direction
};
TorsoMotion torsoMotion(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

/// Joint command of one control tick (the Tron1 low-level drive law, docs/simulation.md):
/// tau = kp (q_des - q) + kd (dq_des - dq) + tau_ff, clamped to the motor range.
struct JointCommand {
  Eigen::VectorXd tau_ff;  ///< [N m]
  Eigen::VectorXd q_des, dq_des;
  Eigen::VectorXd kp, kd;  ///< [N m / rad], [N m s / rad]

  /// Zero torque, zero gains, for n joints.
  static JointCommand zero(int n);
};

/// Gaussian white noise (standard deviations) and biases of the sensors. A bias starts at its
/// initial value at reset() and then walks: each sense() adds walk * sqrt(elapsed time) * N(0, 1)
/// per axis, from the same seeded generator as the white noise (MujocoSim::imuBias()).
struct SensorNoise {
  double joint_position_std_rad = 0.0;
  double joint_velocity_std_radps = 0.0;
  double orientation_std_rad = 0.0;  ///< per axis, a small rotation applied to the true quaternion
  double gyro_std_radps = 0.0;
  double accelerometer_std_mps2 = 0.0;
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();          ///< initial value
  Eigen::Vector3d accelerometer_bias_mps2 = Eigen::Vector3d::Zero();  ///< initial value
  double gyro_bias_walk_radps_per_sqrt_s = 0.0;
  double accelerometer_bias_walk_mps2_per_sqrt_s = 0.0;

  /// The noise of the LimX Gazebo simulation's IMU (variances 0.0012 orientation, 0.0004 gyro,
  /// 0.01 accelerometer) and encoder noise of 1e-3 rad, 1e-2 rad/s; no bias (that model has none).
  static SensorNoise tron1();
  /// tron1() plus MEMS-IMU biases (Tron1's are not published; docs/estimation.md): gyro
  /// (0.01, -0.008, 0.006) rad/s, accelerometer (0.15, -0.1, 0.12) m/s^2, walking at
  /// 1e-3 rad/s/sqrt(s) and 3e-3 m/s^2/sqrt(s).
  static SensorNoise tron1WithImuBias();
};

struct MujocoSimConfig {
  double physics_dt_s = 0.00025;  ///< divides the 1 kHz, 800 Hz and 100 Hz controller periods
  SensorNoise noise;              ///< zero by default
  std::uint32_t seed = 1;         ///< of the sensor noise
  std::string imu_site = "imu";
  std::string torso_body = "base_Link";
};

struct ImuReading {
  Eigen::Vector4d quat_wxyz = Eigen::Vector4d(1, 0, 0, 0);  ///< W <- IMU frame
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();     ///< angular velocity, IMU frame
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();       ///< specific force, IMU frame
};

struct SensorReading {
  double time_s = 0.0;
  Eigen::VectorXd q, dq;  ///< joint encoders (joints() order)
  Eigen::VectorXd tau;    ///< torque applied over the last step (after the clamp)
  ImuReading imu;
};

/// A free-floating body of the scene other than the robot (an object to slide).
struct BodyState {
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Vector4d quat_wxyz = Eigen::Vector4d(1, 0, 0, 0);
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();
};

class MujocoSim {
 public:
  /// Loads the scene. Throws std::runtime_error when MuJoCo rejects the file and
  /// std::invalid_argument when a joint of `robot` has no joint or motor in the scene.
  MujocoSim(const std::string& scene_xml, const rbd::RobotModel& robot,
            const MujocoSimConfig& config = {});
  ~MujocoSim();
  MujocoSim(const MujocoSim&) = delete;
  MujocoSim& operator=(const MujocoSim&) = delete;

  /// Puts the robot at (q, v) in the rbd convention (other bodies stay where they are) and
  /// clears the command; time restarts at 0 and the noise generator at the seed.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  void reset(const Eigen::VectorXd& q);

  /// Held until the next call. Sizes must match numJoints() (empty gain vectors mean zero).
  void setCommand(const JointCommand& command);
  /// Applies the drive law and advances the physics by physics_dt. No allocation.
  void step();

  /// A force on the torso's COM (world frame) for `duration_s` from now: impulse_Ns / duration.
  void applyTorsoImpulse(const Eigen::Vector3d& impulse_Ns, double duration_s);

  double time() const;
  double physicsDt() const { return cfg_.physics_dt_s; }
  int numJoints() const { return static_cast<int>(qadr_.size()); }
  /// Motor range of each joint [N m] (the scene's ctrlrange).
  const Eigen::VectorXd& torqueLimits() const { return tau_max_; }

  /// True state in the rbd convention (base of the free joint, joints() order).
  void trueState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const;
  /// Encoders and IMU at the current time, with the configured noise. No allocation.
  const SensorReading& sense();
  /// The IMU biases of the last sense() (the truth an estimator's bias states are checked
  /// against).
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  const Eigen::Vector3d& accelerometerBias() const { return acc_bias_; }
  /// Pose and linear velocity of a body with a free joint (e.g. "object"). Throws if absent.
  BodyState bodyState(const std::string& body) const;
  /// Places a free body (position, identity orientation, at rest).
  void setBodyPosition(const std::string& body, const Eigen::Vector3d& position_W);
  /// Sum of the normal contact forces on a geom's contacts [N] (e.g. a wheel).
  double normalContactForce(const std::string& geom) const;
  /// Total contact force (normal and friction, W) that geom `from` exerts on geom `on` [N]
  /// (e.g. the board on a wheel). Throws if a geom is absent. No allocation.
  Eigen::Vector3d contactForce(const std::string& on, const std::string& from) const;
  /// Moves a geom of the world body (a marker such as a cone). Throws if absent.
  void setGeomPosition(const std::string& geom, const Eigen::Vector3d& position_W);
  /// World position of a site (e.g. "wheel_L_centre"). Throws if absent.
  Eigen::Vector3d sitePosition(const std::string& site) const;

  mjModel_* model() { return m_; }
  mjData_* data() { return d_; }
  const mjModel_* model() const { return m_; }
  const mjData_* data() const { return d_; }

 private:
  MujocoSimConfig cfg_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::vector<int> qadr_, vadr_, act_;
  Eigen::VectorXd tau_max_;
  JointCommand cmd_;
  SensorReading reading_;
  int torso_body_ = -1, imu_site_ = -1;
  int sensor_quat_ = -1, sensor_gyro_ = -1, sensor_acc_ = -1;
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  double push_until_ = -1.0;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero(), acc_bias_ = Eigen::Vector3d::Zero();
  double bias_time_s_ = 0.0;  ///< time the biases were last walked to
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace pedi::sim
