#include "pedi/runtime/realtime_runner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pedi/hw/tron1/conversions.hpp"
#include "pedi/runtime/clock.hpp"
#include "pedi/runtime/shutdown_signal.hpp"

namespace pedi::runtime {
namespace {

LoopReport loopReport(const PeriodicSchedule& s, double wall_s) {
  LoopReport r;
  r.ticks = s.ticks();
  r.rate_hz = wall_s > 0.0 ? s.ticks() / wall_s : 0.0;
  r.deadline_misses = s.deadlineMisses();
  r.skipped_releases = s.skippedReleases();
  r.wakeup_p50_us = s.wakeupLatency().percentileUs(50);
  r.wakeup_p99_us = s.wakeupLatency().percentileUs(99);
  r.wakeup_max_us = s.wakeupLatency().maxUs();
  r.exec_p50_us = s.executionTime().percentileUs(50);
  r.exec_p99_us = s.executionTime().percentileUs(99);
  r.exec_max_us = s.executionTime().maxUs();
  return r;
}

void printLoop(std::FILE* out, const char* name, const LoopReport& r, double target_hz) {
  std::fprintf(
      out,
      "  %-9s %7.1f Hz (target %.0f)  ticks %ld  deadline misses %ld (%.2f %%)  skipped %ld\n"
      "            wake-up latency p50 %.0f us  p99 %.0f us  max %.0f us;  execution p50 "
      "%.0f us  p99 %.0f us  max %.0f us\n",
      name, r.rate_hz, target_hz, r.ticks, r.deadline_misses,
      r.ticks ? 100.0 * r.deadline_misses / r.ticks : 0.0, r.skipped_releases, r.wakeup_p50_us,
      r.wakeup_p99_us, r.wakeup_max_us, r.exec_p50_us, r.exec_p99_us, r.exec_max_us);
}

}  // namespace

RealtimeRunner::RealtimeRunner(transport::ControllerEnd& link, const hw::tron1::JointMap& map,
                               StateEstimator& estimator, LocomotionController& controller,
                               hw::tron1::SafetyGuard& guard, const RealtimeConfig& config)
    : link_(link),
      map_(map),
      est_(estimator),
      ctrl_(controller),
      guard_(guard),
      cfg_(config),
      est_loop_(config.estimator_rate_hz, 0),
      wbc_loop_(config.wbc_rate_hz, 0) {
  const double nmpc_hz = controller.config().nmpc_rate_hz;
  if (!(nmpc_hz > 0.0)) throw std::invalid_argument("RealtimeRunner: NMPC rate must be positive");
  if (cfg_.damping_repeats < 1) throw std::invalid_argument("RealtimeRunner: damping_repeats < 1");
  nmpc_period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / nmpc_hz));
  const rbd::RobotModel& robot = controller.robot();
  state_.q = Eigen::VectorXd::Zero(robot.nq());
  state_.v = Eigen::VectorXd::Zero(robot.nv());
  // sized here so that the first tick does not allocate
  hw::tron1::toEstimatorInput(map_, rs_, imu_, 0, est_in_);
}

RealtimeRunner::~RealtimeRunner() {
  if (started_ && !shut_down_) shutdown();
}

double RealtimeRunner::time() const { return (monotonicNowNs() - start_ns_) * 1e-9; }

void RealtimeRunner::start() {
  if (started_) return;
  policy_message_ = "planner thread: " + applyToCurrentThread(cfg_.planner).message;
  ctrl_.startPlannerThread();  // inherits the planner policy
  policy_message_ += "\ncontrol thread: " + applyToCurrentThread(cfg_.control).message;
  if (cfg_.lock_memory) {
    std::string m;
    lockMemory(m);
    policy_message_ += "\nmemory: " + m;
  }
  if (cfg_.handle_signals) installShutdownHandlers();
  start_ns_ = monotonicNowNs();
  est_loop_.restart(start_ns_);
  wbc_loop_.restart(start_ns_);
  next_nmpc_ns_ = start_ns_;
  started_ = true;
  shut_down_ = false;
  stop_ = false;
}

bool RealtimeRunner::runFor(double duration_s) {
  if (shut_down_) return false;  // the damping command was the last: nothing runs after it
  if (!started_) start();
  const std::int64_t t_begin = monotonicNowNs();
  const std::int64_t t_end =
      duration_s > 0.0 ? t_begin + static_cast<std::int64_t>(duration_s * 1e9) : INT64_MAX;
  bool stopped = false;
  for (;;) {
    if (stop_.load(std::memory_order_relaxed) || (cfg_.handle_signals && shutdownRequested())) {
      stopped = true;
      break;
    }
    const std::int64_t next = std::min(est_loop_.nextReleaseNs(), wbc_loop_.nextReleaseNs());
    if (next >= t_end) break;
    sleepUntilNs(next);
    std::int64_t now = monotonicNowNs();
    if (now >= est_loop_.nextReleaseNs()) {
      est_loop_.begin(now);
      estimatorTick();
      now = monotonicNowNs();
      est_loop_.end(now);
    }
    if (now >= wbc_loop_.nextReleaseNs()) {
      wbc_loop_.begin(now);
      wbcTick(now);
      wbc_loop_.end(monotonicNowNs());
    }
  }
  // a run that reached its end was idle until t_end
  run_ns_ += (stopped ? monotonicNowNs() : t_end) - t_begin;
  return !stopped;
}

void RealtimeRunner::requestStop() noexcept { stop_ = true; }

void RealtimeRunner::estimatorTick() noexcept {
  const transport::ReceiveStatus s = link_.receiveState(rs_, imu_);
  if (s == transport::ReceiveStatus::Stale) ++counts_.stale_ticks;
  if (s != transport::ReceiveStatus::New) return;
  ++counts_.states_received;
  // a robot that republishes its last state (a simulator held before the first command)
  if (have_stamp_ && rs_.stamp == last_stamp_) {
    ++counts_.repeated_states;
    return;
  }
  have_stamp_ = true;
  last_stamp_ = rs_.stamp;
  if (origin_stamp_ == 0) origin_stamp_ = rs_.stamp;
  hw::tron1::toEstimatorInput(map_, rs_, imu_, origin_stamp_, est_in_);
  for (int i = 0; i < 2; ++i) est_in_.modes[i] = ctrl_.wbcReference().wheels[i].mode;
  const EstimatorOutput& out = est_.update(est_in_);
  if (out.status != EstimatorStatus::Ok) {
    ++counts_.estimator_rejects;
    return;
  }
  state_.q = out.state.q;
  state_.v = out.state.v;
  have_state_ = true;
}

void RealtimeRunner::wbcTick(std::int64_t now_ns) noexcept {
  if (!have_state_) {
    ++counts_.no_state_ticks;
    guard_.dampingCommand(rs_, cmd_);
    cmd_.stamp = wallClockNowNs();
    publish();
    return;
  }
  const double t = (now_ns - start_ns_) * 1e-9;
  if (now_ns >= next_nmpc_ns_) {
    ctrl_.postState(t, state_);
    ++counts_.nmpc_posts;
    next_nmpc_ns_ += nmpc_period_ns_;
    if (next_nmpc_ns_ <= now_ns) next_nmpc_ns_ = now_ns + nmpc_period_ns_;
  }
  const WbcCommand& c = ctrl_.computeTorques(t, state_);
  hw::tron1::toRobotCmd(map_, c.tau, rs_.stamp, cmd_);
  if (guard_.apply(rs_, imu_, cmd_) == hw::tron1::SafetyStatus::Damping) ++counts_.damping_ticks;
  publish();
}

void RealtimeRunner::publish() noexcept {
  if (link_.publishCommand(cmd_))
    ++counts_.commands_published;
  else
    ++counts_.publish_failures;
}

void RealtimeRunner::shutdown() {
  if (shut_down_) return;
  // Damping at once, then again after the planner thread has stopped (which waits for a solve
  // in progress), so that the damping command is the last one sent.
  for (int i = 0; i < cfg_.damping_repeats; ++i) {
    if (i == 1) ctrl_.stopPlannerThread();
    if (i > 0) sleepUntilNs(monotonicNowNs() + 1'000'000);
    guard_.dampingCommand(rs_, cmd_);
    cmd_.stamp = wallClockNowNs();
    publish();
  }
  ctrl_.stopPlannerThread();
  shut_down_ = true;
}

RealtimeReport RealtimeRunner::report() const {
  RealtimeReport r = counts_;
  r.wall_s = run_ns_ * 1e-9;
  r.estimator = loopReport(est_loop_, r.wall_s);
  r.wbc = loopReport(wbc_loop_, r.wall_s);
  r.nmpc_solves = ctrl_.stats().nmpc_solves;
  r.nmpc_failures = ctrl_.stats().nmpc_failures;
  return r;
}

void RealtimeRunner::printReport(std::FILE* out) const {
  const RealtimeReport r = report();
  std::fprintf(out, "real-time runner: %.2f s wall\n", r.wall_s);
  printLoop(out, "estimator", r.estimator, cfg_.estimator_rate_hz);
  printLoop(out, "WBC", r.wbc, cfg_.wbc_rate_hz);
  std::fprintf(out,
               "  NMPC      %.1f Hz solved (%.0f Hz posted), failures %ld, last solve %.2f ms\n"
               "  link      states %ld, stale ticks %ld, ticks before a state %ld, estimator "
               "rejects %ld, repeated states %ld, commands %ld (failed %ld), damping ticks %ld\n",
               r.wall_s > 0 ? r.nmpc_solves / r.wall_s : 0.0,
               r.wall_s > 0 ? r.nmpc_posts / r.wall_s : 0.0, r.nmpc_failures,
               1e3 * ctrl_.stats().last_nmpc_solve_time_s, r.states_received, r.stale_ticks,
               r.no_state_ticks, r.estimator_rejects, r.repeated_states, r.commands_published,
               r.publish_failures, r.damping_ticks);
}

}  // namespace pedi::runtime
