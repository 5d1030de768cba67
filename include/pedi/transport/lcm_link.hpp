#pragma once
// The robot <-> controller link and the plan hand-over over LCM (target pedipulation::lcm;
// message types in lcm/*.lcm, docs/transport.md).
//
//   pedi::transport::LcmBus bus("tcpq://127.0.0.1:7700");   // or "memq://" within a process
//   pedi::transport::LcmControllerEnd ctrl(bus);             // default channels
//   ctrl.publishCommand(cmd);
//   if (isFresh(ctrl.receiveState(state, imu))) { ... }
//
// URLs: "memq://" delivers only to subscribers of the same LcmBus (tests); "tcpq://HOST:PORT"
// talks to an LCM TCP hub (LcmTcpHub, lcm_tcp_hub.hpp) over one TCP connection, with no
// multicast. LCM 1.3.1 has no unicast UDP provider; its udpm:// is multicast (even with
// ttl=0 it joins a multicast group), so it is not used here.
//
// Ends that share a bus must be polled from one thread: LCM runs a subscription's handler on
// the thread that polls the bus. Publishing and polling do not allocate in this library (the
// messages are encoded into and decoded from buffers sized at construction); LCM itself
// allocates per message with memq:// (a queued copy), and not with tcpq:// once its receive
// buffer has grown to the largest message.
#include <memory>
#include <string>

#include "pedi/transport/plan_link.hpp"
#include "pedi/transport/robot_link.hpp"

struct _lcm_t;

namespace pedi::transport {

struct LcmChannels {
  std::string state = "PEDI_ROBOT_STATE";
  std::string command = "PEDI_ROBOT_CMD";
  std::string plan = "PEDI_TRB_PLAN";
};

/// One LCM instance (lcm_t). Throws std::runtime_error when LCM rejects the URL.
class LcmBus {
 public:
  explicit LcmBus(const std::string& url = "memq://");
  ~LcmBus();
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  /// Dispatches every message waiting on the bus to its subscribers, without blocking.
  /// Returns the number dispatched (negative on an LCM error). The ends call it themselves.
  int poll() noexcept;
  /// Waits up to timeout_ms for one message and dispatches it (0: none came, < 0: error).
  int waitOne(int timeout_ms) noexcept;
  const std::string& url() const { return url_; }
  _lcm_t* raw() { return lcm_; }

 private:
  void keepNoDelay() noexcept;
  std::string url_;
  _lcm_t* lcm_ = nullptr;
  bool tcp_ = false;
  int nodelay_fd_ = -1;
};

class LcmRobotEnd final : public RobotEnd {
 public:
  explicit LcmRobotEnd(LcmBus& bus, const LcmChannels& channels = {}, double stale_after_s = 0.01);
  ~LcmRobotEnd() override;
  bool publishState(const hw::tron1::RobotState& state,
                    const hw::tron1::ImuData& imu) noexcept override;
  ReceiveStatus receiveCommand(hw::tron1::RobotCmd& cmd) noexcept override;
  const LinkStats& stats() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

class LcmControllerEnd final : public ControllerEnd {
 public:
  explicit LcmControllerEnd(LcmBus& bus, const LcmChannels& channels = {},
                            double stale_after_s = 0.01);
  ~LcmControllerEnd() override;
  bool publishCommand(const hw::tron1::RobotCmd& cmd) noexcept override;
  ReceiveStatus receiveState(hw::tron1::RobotState& state,
                             hw::tron1::ImuData& imu) noexcept override;
  const LinkStats& stats() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Plans of horizon N, state size nx and input size nu (others are rejected by the subscriber).
class LcmPlanPublisher final : public PlanPublisher {
 public:
  LcmPlanPublisher(LcmBus& bus, int N, int nx, int nu, const LcmChannels& channels = {});
  ~LcmPlanPublisher() override;
  bool publishPlan(const TrbPlan& plan) noexcept override;
  const LinkStats& stats() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

class LcmPlanSubscriber final : public PlanSubscriber {
 public:
  LcmPlanSubscriber(LcmBus& bus, int N, int nx, int nu, const LcmChannels& channels = {},
                    double stale_after_s = 0.05);
  ~LcmPlanSubscriber() override;
  ReceiveStatus receivePlan(TrbPlan& plan) noexcept override;
  const LinkStats& stats() const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedi::transport
