#include "pedi/sim/wall_clock_robot.hpp"

#include <cmath>
#include <stdexcept>

#include "pedi/runtime/clock.hpp"
#include "pedi/sim/sdk_messages.hpp"

namespace pedi::sim {

WallClockRobot::WallClockRobot(MujocoSim& sim, const hw::tron1::JointMap& map,
                               transport::RobotEnd& link, const WallClockRobotConfig& config)
    : sim_(sim),
      map_(map),
      link_(link),
      cfg_(config),
      loop_(config.rate_hz, 0),
      jc_(JointCommand::zero(sim.numJoints())) {
  const double steps = 1.0 / (config.rate_hz * sim.physicsDt());
  steps_per_tick_ = static_cast<int>(std::lround(steps));
  if (steps_per_tick_ < 1 || std::abs(steps - steps_per_tick_) > 1e-6)
    throw std::invalid_argument(
        "WallClockRobot: the period must be a whole number of physics steps");
  epoch_ns_ = runtime::wallClockNowNs();
}

WallClockRobot::~WallClockRobot() { stop(); }

void WallClockRobot::start() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { runFor(0.0); });
}

void WallClockRobot::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void WallClockRobot::runFor(double duration_s, const std::function<void()>& each_tick) {
  policy_message_ = runtime::applyToCurrentThread(cfg_.policy).message;
  const std::int64_t t0 = runtime::monotonicNowNs();
  const std::int64_t t_end =
      duration_s > 0.0 ? t0 + static_cast<std::int64_t>(duration_s * 1e9) : INT64_MAX;
  loop_.restart(t0);
  while (!stop_.load(std::memory_order_relaxed) && loop_.nextReleaseNs() < t_end) {
    runtime::sleepUntilNs(loop_.nextReleaseNs());
    loop_.begin(runtime::monotonicNowNs());
    tick();
    if (each_tick) each_tick();
    loop_.end(runtime::monotonicNowNs());
  }
}

void WallClockRobot::tick() noexcept {
  const transport::ReceiveStatus s = link_.receiveCommand(cmd_);
  if (s == transport::ReceiveStatus::New) {
    ++commands_;
    toJointCommand(map_, cmd_, jc_);
    sim_.setCommand(jc_);
  } else {
    ++no_command_;
    stale_ += (s == transport::ReceiveStatus::Stale);
  }
  if (commands_ > 0 || !cfg_.hold_until_first_command)
    for (int i = 0; i < steps_per_tick_; ++i) sim_.step();
  senseAsSdk(sim_, map_, epoch_ns_, state_, imu_);
  link_.publishState(state_, imu_);
}

}  // namespace pedi::sim
