#pragma once
// Robot and controller in one process (a simulator on its own thread playing the robot, as
// LimX's own simulator does through the SDK): the two ends hand the latest message over
// through lock-free triple buffers. One thread may use robotEnd() and one other thread
// controllerEnd(). Nothing allocates after construction.
//
//   pedi::transport::InProcessLink link;
//   pedi::transport::RobotEnd& robot = link.robotEnd();            // the simulator's thread
//   pedi::transport::ControllerEnd& ctrl = link.controllerEnd();   // the runner's thread
#include "pedi/control/triple_buffer.hpp"
#include "pedi/transport/freshness.hpp"
#include "pedi/transport/robot_link.hpp"

namespace pedi::transport {

class InProcessLink {
 public:
  /// Each end reports Stale after stale_after_s without a new message.
  explicit InProcessLink(double stale_after_s = 0.01);
  InProcessLink(const InProcessLink&) = delete;
  InProcessLink& operator=(const InProcessLink&) = delete;

  RobotEnd& robotEnd() { return robot_; }
  ControllerEnd& controllerEnd() { return controller_; }

 private:
  struct StateMessage {
    hw::tron1::RobotState state;
    hw::tron1::ImuData imu;
  };
  class Robot final : public RobotEnd {
   public:
    Robot(InProcessLink& link, double stale_after_s) : link_(link), fresh_(stale_after_s) {}
    bool publishState(const hw::tron1::RobotState& state,
                      const hw::tron1::ImuData& imu) noexcept override;
    ReceiveStatus receiveCommand(hw::tron1::RobotCmd& cmd) noexcept override;
    const LinkStats& stats() const override { return stats_; }

   private:
    InProcessLink& link_;
    Freshness fresh_;
    LinkStats stats_;
  };
  class Controller final : public ControllerEnd {
   public:
    Controller(InProcessLink& link, double stale_after_s) : link_(link), fresh_(stale_after_s) {}
    bool publishCommand(const hw::tron1::RobotCmd& cmd) noexcept override;
    ReceiveStatus receiveState(hw::tron1::RobotState& state,
                               hw::tron1::ImuData& imu) noexcept override;
    const LinkStats& stats() const override { return stats_; }

   private:
    InProcessLink& link_;
    Freshness fresh_;
    LinkStats stats_;
  };

  TripleBuffer<StateMessage> state_;
  TripleBuffer<hw::tron1::RobotCmd> command_;
  Robot robot_;
  Controller controller_;
};

}  // namespace pedi::transport
