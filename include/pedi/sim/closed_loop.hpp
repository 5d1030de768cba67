#pragma once
// The locomotion controller closed around the MuJoCo robot, each loop at its own rate in
// simulated time (docs/simulation.md):
//
//   physics every physics_dt (0.25 ms)   state at 1 kHz   WBC at 800 Hz   NMPC at its rate
//   object pose at 250 Hz (when an object body is named: the motion-capture stream)
//
// A loop is due at the first physics step at or after its next tick (k / rate), so every rate
// holds on average, also one (175 Hz) whose period is not a multiple of the physics step. An
// NMPC plan reaches the WBC `nmpc_delay_s` after the state it was solved from (default 2 ms,
// about one warm solve on the reference machine, so that a run is deterministic), or, with
// delay_from_solve_time, after the solve's measured wall time (realistic, not reproducible).
#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/object_observer.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/sim/mujoco_sim.hpp"

namespace pedi::sim {

struct ClosedLoopConfig {
  double state_rate_hz = 1000.0;
  double wbc_rate_hz = 800.0;
  double nmpc_delay_s = 0.002;
  bool delay_from_solve_time = false;
  /// The NMPC on the controller's planner thread (startPlannerThread): the runner posts the
  /// state at the NMPC rate and the WBC uses whatever plan has arrived. The simulation is then
  /// paced to the wall clock, so a plan is as late as its solve was (not reproducible).
  bool planner_thread = false;
  /// The controllers run on the state estimator's output (sense() -> StateEstimator, contact
  /// modes from the active plan's WBC reference) instead of the true state. The estimator
  /// starts at the true base position and velocity at restart() (its odometry origin).
  bool use_estimator = false;
  StateEstimatorConfig estimator;
  /// The object-pose stream (the paper's motion capture): the position of this free body of the
  /// scene goes to LocomotionController::setObjectPose at object_rate_hz, with Gaussian noise
  /// per axis. Empty: no stream.
  std::string object_body;
  double object_rate_hz = 250.0;
  double object_position_noise_std_m = 0.0;
  std::uint32_t object_noise_seed = 7;
  /// The slid object's state along object_observer.axis_W (objectState()). Empty: no object.
  /// Otherwise the simulated truth of this free body, or, with observe_object, the
  /// ObjectObserver's estimate from the robot's own sensors (needs use_estimator): at each state
  /// tick the wheel whose WBC reference mode is Object while the other's is Ground (with both on
  /// the object the observer runs on its model alone), its contact point velocity from the
  /// estimate, and the WBC's last contact force on it; while tracking, its velocity goes back to
  /// the estimator as that wheel's surface velocity. The observer starts at the truth at
  /// restart(). With observe_object the object-pose stream above (object_body) sends the
  /// observed position along the axis instead of the truth (across the axis: the position at
  /// restart(); no noise added): set object_observer.axis_W to TrbParams::object_axis_W.
  std::string object_state_body;
  bool observe_object = false;
  /// The ObjectObserver runs as with observe_object, on the estimator (its own one when
  /// use_estimator is off), and objectObserver() reports it, but nothing is fed from it: the
  /// controllers, objectState() and the stream stay on the truth (to measure the observer in a
  /// truth-fed run). Needs object_state_body; observe_object implies it.
  bool run_object_observer = false;
  ObjectObserverConfig object_observer;
};

/// The slid object along its axis, as the runner hands it to a pedipulation controller.
struct ObjectAxisState {
  double position_m = 0.0, velocity_mps = 0.0;  ///< along the axis (axis . p, axis . v)
  /// Observer status (truth: Tracking).
  ObjectObserverStatus status = ObjectObserverStatus::NoContact;
  bool observed = false;  ///< from the ObjectObserver (else the simulated truth)
};

/// Where the time of a run went (wall seconds).
struct ClosedLoopTiming {
  double physics_s = 0.0, state_s = 0.0, wbc_s = 0.0, nmpc_s = 0.0;  ///< object stream: state_s
  double total() const { return physics_s + state_s + wbc_s + nmpc_s; }
};

class ClosedLoopRunner {
 public:
  /// Both must outlive the runner. The NMPC rate is the controller's (config().nmpc_rate_hz).
  ClosedLoopRunner(MujocoSim& sim, LocomotionController& controller,
                   const ClosedLoopConfig& config = {});
  /// Stops the controller's planner thread when this runner started it.
  ~ClosedLoopRunner();
  ClosedLoopRunner(const ClosedLoopRunner&) = delete;
  ClosedLoopRunner& operator=(const ClosedLoopRunner&) = delete;

  /// Restarts the schedule at the simulator's current time (call after MujocoSim::reset).
  void restart();
  /// One physics step, with every loop that is due before it.
  void step();
  /// Steps until the simulated time has advanced by `seconds`; `each_step` (optional) runs
  /// after every physics step.
  void run(double seconds, const std::function<void()>& each_step = {});

  double time() const { return sim_.time(); }
  /// The latest 1 kHz state sample the controllers use (rbd convention).
  const WbcState& state() const { return state_; }
  /// The estimator (use_estimator or an object observer), else nullptr.
  const StateEstimator* estimator() const { return estimator_.get(); }
  /// The object observer (observe_object or run_object_observer), else nullptr.
  const ObjectObserver* objectObserver() const { return object_observer_.get(); }
  /// The object along its axis at the last state tick (config object_state_body); zero when
  /// none is configured.
  const ObjectAxisState& objectState() const { return object_state_; }
  /// The WBC's latest command (its default, the damping fallback, before the first tick).
  const WbcCommand& lastWbcCommand() const { return ctrl_.wbc().command(); }
  const ClosedLoopTiming& timing() const { return timing_; }
  MujocoSim& sim() { return sim_; }
  LocomotionController& controller() { return ctrl_; }

 private:
  void updateObjectState();
  void objectStateFromTruth();

  MujocoSim& sim_;
  LocomotionController& ctrl_;
  ClosedLoopConfig cfg_;
  WbcState state_;
  std::unique_ptr<StateEstimator> estimator_;
  EstimatorInput est_in_;
  std::unique_ptr<ObjectObserver> object_observer_;
  ObjectObserverInput object_in_;
  ObjectAxisState object_state_;
  Eigen::Vector3d object_p0_W_ = Eigen::Vector3d::Zero();  ///< the object at restart()
  JointCommand joint_cmd_;
  double next_state_ = 0.0, next_wbc_ = 0.0, next_nmpc_ = 0.0, next_object_ = 0.0;
  double activate_at_ = -1.0;  ///< when the pending NMPC plan reaches the WBC (< 0: none)
  long state_ticks_ = 0, wbc_ticks_ = 0, nmpc_ticks_ = 0, object_ticks_ = 0;
  std::mt19937 object_rng_;
  std::normal_distribution<double> object_noise_{0.0, 1.0};
  double t_start_ = 0.0;
  ClosedLoopTiming timing_;
  std::chrono::steady_clock::time_point wall_start_;
};

/// A CSV log: one header, rows of numbers. Rows are written as they come.
class CsvLog {
 public:
  /// Creates the parent folders. Throws std::runtime_error when the file cannot be written.
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  /// Values in column order (the count must match; otherwise throws std::invalid_argument).
  void row(const std::vector<double>& values);
  /// Writes what is buffered (before a plot script reads the file).
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::size_t ncols_;
  std::FILE* f_ = nullptr;
};

}  // namespace pedi::sim
