#pragma once
// The two ends of the robot <-> controller link, in the SDK's own messages (sdk_types.hpp): the
// robot (or a simulator playing it) publishes state and IMU and takes commands; the controller
// publishes commands and takes state and IMU. Implement both for your middleware
// (docs/transport.md); the project has an in-process one (in_process_link.hpp) and an LCM one
// (lcm_link.hpp, target pedipulation::lcm).
//
// Contract for implementations: the per-tick calls neither throw nor allocate where the
// middleware allows it; receive*() never blocks, hands out the latest valid message only
// (older queued ones are dropped), rejects malformed ones (LinkStats::rejected) and reports
// staleness through ReceiveStatus.
#include "pedi/hw/tron1/sdk_types.hpp"
#include "pedi/transport/link_status.hpp"

namespace pedi::transport {

/// The robot's end.
class RobotEnd {
 public:
  virtual ~RobotEnd() = default;
  /// False when the message could not be sent (counted in stats()).
  virtual bool publishState(const hw::tron1::RobotState& state,
                            const hw::tron1::ImuData& imu) noexcept = 0;
  /// The latest command into `cmd` (see ReceiveStatus for what `cmd` holds).
  virtual ReceiveStatus receiveCommand(hw::tron1::RobotCmd& cmd) noexcept = 0;
  virtual const LinkStats& stats() const = 0;
};

/// The controller's end.
class ControllerEnd {
 public:
  virtual ~ControllerEnd() = default;
  virtual bool publishCommand(const hw::tron1::RobotCmd& cmd) noexcept = 0;
  /// The latest state and IMU into `state`, `imu`.
  virtual ReceiveStatus receiveState(hw::tron1::RobotState& state,
                                     hw::tron1::ImuData& imu) noexcept = 0;
  virtual const LinkStats& stats() const = 0;
};

}  // namespace pedi::transport
