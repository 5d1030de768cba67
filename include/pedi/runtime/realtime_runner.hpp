#pragma once
// The controller side of a robot in wall-clock time (docs/realtime.md): on the calling thread,
// the state estimator at 1 kHz and the WBC at 800 Hz, each released at absolute monotonic
// deadlines (clock_nanosleep TIMER_ABSTIME); the NMPC on LocomotionController's planner
// thread, fed the latest estimate at the NMPC rate and handing its plan back through the
// controller's lock-free buffer.
//
//   pedi::runtime::RealtimeRunner runner(link, map, estimator, controller, guard);
//   runner.start();               // scheduling policies, planner thread, signal handlers
//   runner.runFor(0.0);           // until SIGINT / SIGTERM or requestStop()
//   runner.shutdown();            // damping command sent last, planner stopped
//   runner.printReport(stdout);   // rates, deadline misses, latency percentiles
//
// Per estimator tick: the latest state and IMU from the link (a repeated stamp is skipped) ->
// toEstimatorInput (contact modes from the controller's WBC reference) -> StateEstimator. Per WBC
// tick: the NMPC input posted when due, LocomotionController::computeTorques on the latest
// estimate, toRobotCmd, the SafetyGuard, publish. Before the first state the runner publishes the
// damping command. No tick allocates or throws; a rejected estimate keeps the previous one, a stale
// link trips the guard's watchdog (damping).
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"
#include "pedi/runtime/periodic_schedule.hpp"
#include "pedi/runtime/thread_policy.hpp"
#include "pedi/transport/robot_link.hpp"

namespace pedi::runtime {

struct RealtimeConfig {
  double estimator_rate_hz = 1000.0;
  double wbc_rate_hz = 800.0;  ///< the NMPC rate is the controller's (nmpc_rate_hz)
  /// Asked for when start() runs; refused policies are reported, not fatal.
  ThreadPolicy control{80, 0};
  ThreadPolicy planner{70, 1};
  bool lock_memory = true;
  /// SIGINT / SIGTERM end runFor() (installShutdownHandlers at start()).
  bool handle_signals = true;
  /// The damping command is published this many times, 1 ms apart, by shutdown().
  int damping_repeats = 3;
};

/// One loop's figures.
struct LoopReport {
  double rate_hz = 0.0;  ///< ticks per wall second of the run
  long ticks = 0, deadline_misses = 0, skipped_releases = 0;
  double wakeup_p50_us = 0, wakeup_p99_us = 0, wakeup_max_us = 0;
  double exec_p50_us = 0, exec_p99_us = 0, exec_max_us = 0;
};

struct RealtimeReport {
  double wall_s = 0.0;
  LoopReport estimator, wbc;
  long nmpc_posts = 0, nmpc_solves = 0, nmpc_failures = 0;
  long states_received = 0, stale_ticks = 0, no_state_ticks = 0, estimator_rejects = 0;
  long repeated_states = 0;  ///< new messages with the last one's stamp: not estimated again
  long damping_ticks = 0;    ///< WBC ticks on which the SafetyGuard commanded damping
  long commands_published = 0, publish_failures = 0;
};

class RealtimeRunner {
 public:
  /// Everything must outlive the runner. The estimator's odometry origin is the caller's
  /// (StateEstimator::reset before start()). Throws std::invalid_argument for bad rates.
  RealtimeRunner(transport::ControllerEnd& link, const hw::tron1::JointMap& map,
                 StateEstimator& estimator, LocomotionController& controller,
                 hw::tron1::SafetyGuard& guard, const RealtimeConfig& config = {});
  /// Calls shutdown() when started and not shut down.
  ~RealtimeRunner();
  RealtimeRunner(const RealtimeRunner&) = delete;
  RealtimeRunner& operator=(const RealtimeRunner&) = delete;

  /// Applies the scheduling policies (planner policy first, so that the planner thread started
  /// here inherits it, then the control policy on this thread), locks memory, installs the
  /// signal handlers, starts the planner thread and the loop clocks. policyMessage() says what
  /// was applied.
  void start();
  /// Runs the loops for duration_s wall seconds (<= 0: without limit) or until a shutdown
  /// signal or requestStop(). May be called again to continue (not after shutdown(): a runner
  /// runs once). Returns false when it ended on a stop request or after shutdown().
  bool runFor(double duration_s);
  /// From any thread (or a signal handler through runtime::requestShutdown()).
  void requestStop() noexcept;
  /// Publishes the damping command (Kp 0, Kd SafetyConfig::damping_kd, tau 0) damping_repeats
  /// times, so that it is the last command sent, and stops the planner thread.
  void shutdown();

  RealtimeReport report() const;
  void printReport(std::FILE* out) const;
  const std::string& policyMessage() const { return policy_message_; }
  const RealtimeConfig& config() const { return cfg_; }
  /// The latest estimate the controllers use (rbd convention).
  const WbcState& state() const { return state_; }
  /// The last command published.
  const hw::tron1::RobotCmd& lastCommand() const { return cmd_; }
  /// Controller time [s]: monotonic seconds since start().
  double time() const;

 private:
  void estimatorTick() noexcept;
  void wbcTick(std::int64_t now_ns) noexcept;
  void publish() noexcept;

  transport::ControllerEnd& link_;
  const hw::tron1::JointMap& map_;
  StateEstimator& est_;
  LocomotionController& ctrl_;
  hw::tron1::SafetyGuard& guard_;
  RealtimeConfig cfg_;
  PeriodicSchedule est_loop_, wbc_loop_;
  std::int64_t nmpc_period_ns_ = 0, next_nmpc_ns_ = 0, start_ns_ = 0, run_ns_ = 0;
  hw::tron1::RobotState rs_;
  hw::tron1::ImuData imu_;
  hw::tron1::RobotCmd cmd_;
  EstimatorInput est_in_;
  WbcState state_;
  std::uint64_t origin_stamp_ = 0, last_stamp_ = 0;
  bool have_stamp_ = false;
  bool have_state_ = false, started_ = false, shut_down_ = false;
  std::atomic<bool> stop_{false};
  std::string policy_message_;
  RealtimeReport counts_;
};

}  // namespace pedi::runtime
