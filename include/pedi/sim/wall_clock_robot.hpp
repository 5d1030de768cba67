#pragma once
// The MuJoCo robot played in wall-clock time behind a transport's robot end, as LimX's MuJoCo
// simulator plays Tron1 behind the SDK: every period (1 ms by default) it takes the latest
// command (zero-order hold), steps the physics by one period, and publishes the state and IMU
// stamped epoch + simulated time. Until the first command the physics is held (configurable).
//
//   pedi::sim::WallClockRobot robot(sim, map, link.robotEnd());
//   robot.start();                 // on its own thread; or robot.runFor(seconds) on this one
//   ...
//   robot.stop();
//   robot.lastCommand();           // what the controller sent last
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/runtime/periodic_schedule.hpp"
#include "pedi/runtime/thread_policy.hpp"
#include "pedi/sim/mujoco_sim.hpp"
#include "pedi/transport/robot_link.hpp"

namespace pedi::sim {

struct WallClockRobotConfig {
  double rate_hz = 1000.0;  ///< state publication and command pick-up; a multiple of the physics
  /// Applied to the robot's thread at start() / runFor() (refusals are reported, not fatal).
  runtime::ThreadPolicy policy{};
  /// The physics waits (the robot held in its initial pose, as on its stand) until the first
  /// command arrives; the state is published meanwhile. Off: it falls until a controller acts.
  bool hold_until_first_command = true;
};

class WallClockRobot {
 public:
  /// All must outlive it. The stamps start at the wall clock of construction. Throws
  /// std::invalid_argument when the period is not a whole number of physics steps.
  WallClockRobot(MujocoSim& sim, const hw::tron1::JointMap& map, transport::RobotEnd& link,
                 const WallClockRobotConfig& config = {});
  ~WallClockRobot();
  WallClockRobot(const WallClockRobot&) = delete;
  WallClockRobot& operator=(const WallClockRobot&) = delete;

  /// Runs on its own thread until stop().
  void start();
  void stop();
  /// Runs on the calling thread for duration_s (<= 0: until stop() from another thread or from
  /// `each_tick`); `each_tick` (optional) runs after every tick's physics, on this thread (a
  /// logger may read the simulator there, a signal check may call stop()).
  void runFor(double duration_s, const std::function<void()>& each_tick = {});

  /// Read after stop() (or from the thread that runs it).
  const hw::tron1::RobotCmd& lastCommand() const { return cmd_; }
  long commandsReceived() const { return commands_; }
  /// Periods in which no new command arrived / the link reported stale.
  long periodsWithoutCommand() const { return no_command_; }
  long stalePeriods() const { return stale_; }
  const runtime::PeriodicSchedule& schedule() const { return loop_; }
  const std::string& policyMessage() const { return policy_message_; }
  std::uint64_t epochNs() const { return epoch_ns_; }

 private:
  void tick() noexcept;

  MujocoSim& sim_;
  const hw::tron1::JointMap& map_;
  transport::RobotEnd& link_;
  WallClockRobotConfig cfg_;
  int steps_per_tick_ = 1;
  std::uint64_t epoch_ns_ = 0;
  runtime::PeriodicSchedule loop_;
  hw::tron1::RobotState state_;
  hw::tron1::ImuData imu_;
  hw::tron1::RobotCmd cmd_;
  JointCommand jc_;
  long commands_ = 0, no_command_ = 0, stale_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::string policy_message_;
};

}  // namespace pedi::sim
