#pragma once
// The slid object's motion along its slide axis from the robot's own sensors, while a wheel
// rolls on it (docs/estimation.md): no camera, no motion capture.
//
//   pedi::ObjectObserver obs(cfg);                          // cfg.axis_W, object mass, friction
//   obs.reset(t0, s0);                                      // position along the axis at rest
//   // every state tick, after StateEstimator::update():
//   pedi::ObjectObserverInput in;
//   pedi::objectObserverInput(est, t, wheel, wbc_cmd.force[wheel], in);   // wheel on the object
//   const pedi::ObjectObserverOutput& o = obs.update(in);
//   if (o.status == pedi::ObjectObserverStatus::Tracking) {
//     use(o.position_m, o.velocity_mps);
//     est_in.surface_velocity_W[wheel] = o.velocity_mps * cfg.axis_W;   // next estimator step
//   }
//
// Measurement: the velocity of the wheel's material point at the contact, which moves with the
// object while the wheel rolls on it: the estimated base velocity plus the leg's, the base
// rotation's and the wheel spin's contributions, J_point v = v_B + J_rest [omega; qdot]
// (= v_B - WheelOdometry::baseVelocity, the rolling term r_w phi_dot inside J_rest).
// Process model: the TRBO object along the axis, m_o sddot = f_o - lambda_s + m_o d, with
// Coulomb friction f_o to the ground (|f_o| <= mu_o N, N = m_o g + lambda_z) that sticks the
// object when it can; lambda is the contact force of the object on the wheel (the WBC's
// command) and d an unknown acceleration (a random-walk state: a push, another contact).
// A chi-square test on the velocity innovation detects a contact point that moves unlike the
// object can (the wheel slipping on it): after lost_after_steps failed steps in a row the status
// is LostTrack and the estimate runs on the model alone until regain_after_steps pass in a row.
//
// update() never throws and never allocates.
#include <Eigen/Core>
#include <cstdint>

namespace pedi {

class StateEstimator;

struct ObjectObserverConfig {
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitX();  ///< slide axis (unit, horizontal)
  double object_mass_kg = 4.0;
  double friction_object_ground = 0.3;  ///< mu_o (paper Table I)
  double gravity_mps2 = 9.81;
  /// White model error of the object's acceleration [m/s^2] (friction variation, the force
  /// command's error), per step.
  double acceleration_process_std_mps2 = 1.0;
  /// The unknown force over the mass, d [m/s^2] (a push, a second contact): a state of the
  /// filter, a random walk of this density [m/s^2 / sqrt(s)].
  double disturbance_walk_mps2_per_sqrt_s = 20.0;
  double initial_disturbance_std_mps2 = 1.0;
  /// Model error of the contact point velocity [m/s] (tyre, contact patch), added to the
  /// variance of the estimated base velocity along the axis.
  double contact_velocity_std_mps = 0.02;
  /// Chi-square gate on the 1-dof velocity innovation (10.83: p = 0.999).
  double gate_chi2 = 10.83;
  int lost_after_steps = 10;     ///< consecutive failed steps -> LostTrack
  int regain_after_steps = 100;  ///< consecutive passed steps -> Tracking again
  /// While LostTrack the velocity variance the gate uses is capped at this std [m/s], so that
  /// a model run alone does not widen the gate until the slipping wheel passes it.
  double lost_velocity_std_cap_mps = 0.05;
  double initial_velocity_std_mps = 0.01;  ///< at reset()
  double max_dt_s = 0.01;                  ///< a longer step is integrated as this

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// One observer step's input: the wheel's contact point velocity and force.
struct ObjectObserverInput {
  double time_s = 0.0;
  bool wheel_on_object = false;  ///< a wheel rolls on the object (else: model only)
  /// Velocity of the wheel's material point at the contact (W) and the variance of its
  /// component along the axis that the base velocity estimate brings [m^2/s^2].
  Eigen::Vector3d contact_velocity_W = Eigen::Vector3d::Zero();
  double contact_velocity_variance = 0.0;
  /// Contact force of the object on the wheel, lambda (W) [N]: the object receives -lambda.
  Eigen::Vector3d wheel_force_W = Eigen::Vector3d::Zero();
};

enum class ObjectObserverStatus : std::uint8_t {
  NoContact,     ///< no wheel on the object: the model alone
  Tracking,      ///< the contact point velocity is consistent with the object's motion
  LostTrack,     ///< it has not been for lost_after_steps steps: the wheel slips on the object
  InvalidInput,  ///< non-finite input or time not advancing: estimate kept
};
const char* toString(ObjectObserverStatus status);

struct ObjectObserverOutput {
  ObjectObserverStatus status = ObjectObserverStatus::NoContact;
  double position_m = 0.0;    ///< along the axis (axis . p_object, from reset())
  double velocity_mps = 0.0;  ///< along the axis
  double position_variance = 0.0, velocity_variance = 0.0;
  double disturbance_mps2 = 0.0;  ///< d, the unknown force over the mass
  bool sticking = true;           ///< the model's Coulomb friction holds the object this step
  double innovation_mps = 0.0;    ///< measured minus predicted velocity (0 when not measured)
  double nis = 0.0;               ///< normalised innovation squared (0 when not measured)
  bool measurement_used = false;  ///< the velocity passed the gate and corrected the estimate
  long lost_track_events = 0;     ///< transitions to LostTrack since reset()
  long rejected_inputs = 0;       ///< InvalidInput steps since reset()
};

class ObjectObserver {
 public:
  /// Throws std::invalid_argument for an invalid configuration.
  explicit ObjectObserver(const ObjectObserverConfig& config = {});

  /// Starts at position s0 along the axis with velocity v0 (time set by the first update()).
  void reset(double position_m = 0.0, double velocity_mps = 0.0);
  /// One step. No allocation, no exceptions.
  const ObjectObserverOutput& update(const ObjectObserverInput& input);

  const ObjectObserverOutput& output() const { return out_; }
  const ObjectObserverConfig& config() const { return cfg_; }

 private:
  void forgetDisturbance();

  ObjectObserverConfig cfg_;
  ObjectObserverOutput out_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();  ///< [s, sdot, d]
  Eigen::Matrix3d P_ = Eigen::Matrix3d::Zero();
  double t_last_ = 0.0;
  bool started_ = false;
  int failed_run_ = 0, passed_run_ = 0;
};

/// The observer's input from the state estimator's last step: the contact point velocity of
/// `wheel` (0 left, 1 right; -1: none on the object) from the estimated base velocity and the
/// estimator's wheel kinematics, the base velocity's variance along the axis, and the wheel's
/// contact force (e.g. WbcCommand::force[wheel]). No allocation.
void objectObserverInput(const StateEstimator& estimator, const Eigen::Vector3d& axis_W,
                         double time_s, int wheel, const Eigen::Vector3d& wheel_force_W,
                         ObjectObserverInput& in);

}  // namespace pedi
