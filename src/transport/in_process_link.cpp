#include "pedi/transport/in_process_link.hpp"

#include "pedi/runtime/clock.hpp"

namespace pedi::transport {

InProcessLink::InProcessLink(double stale_after_s)
    : robot_(*this, stale_after_s), controller_(*this, stale_after_s) {}

bool InProcessLink::Robot::publishState(const hw::tron1::RobotState& state,
                                        const hw::tron1::ImuData& imu) noexcept {
  StateMessage& m = link_.state_.back();
  m.state = state;
  m.imu = imu;
  link_.state_.publish();
  ++stats_.published;
  return true;
}

ReceiveStatus InProcessLink::Robot::receiveCommand(hw::tron1::RobotCmd& cmd) noexcept {
  const bool arrived = link_.command_.fetch();
  const ReceiveStatus s = fresh_.update(arrived, runtime::monotonicNowNs());
  if (arrived) ++stats_.received;
  if (s != ReceiveStatus::NothingYet) cmd = link_.command_.front();
  return s;
}

bool InProcessLink::Controller::publishCommand(const hw::tron1::RobotCmd& cmd) noexcept {
  link_.command_.back() = cmd;
  link_.command_.publish();
  ++stats_.published;
  return true;
}

ReceiveStatus InProcessLink::Controller::receiveState(hw::tron1::RobotState& state,
                                                      hw::tron1::ImuData& imu) noexcept {
  const bool arrived = link_.state_.fetch();
  const ReceiveStatus s = fresh_.update(arrived, runtime::monotonicNowNs());
  if (arrived) ++stats_.received;
  if (s != ReceiveStatus::NothingYet) {
    state = link_.state_.front().state;
    imu = link_.state_.front().imu;
  }
  return s;
}

}  // namespace pedi::transport
