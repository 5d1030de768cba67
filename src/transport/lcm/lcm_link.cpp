#include "pedi/transport/lcm_link.hpp"

#include <lcm/lcm.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "pedi/runtime/clock.hpp"
#include "pedi/transport/freshness.hpp"
#include "pedi_lcm/robot_cmd_t.hpp"
#include "pedi_lcm/robot_state_t.hpp"
#include "pedi_lcm/trb_plan_t.hpp"

namespace pedi::transport {
namespace {

// ---- one subscribed stream: decode, validate, keep the latest -------------------------------

double stampOf(const pedi_lcm::robot_state_t& m) { return static_cast<double>(m.stamp_ns); }
double stampOf(const pedi_lcm::robot_cmd_t& m) { return static_cast<double>(m.stamp_ns); }
double stampOf(const pedi_lcm::trb_plan_t& m) { return m.t0_s; }

// Non-finite or out-of-range readings and commands are the SafetyGuard's to judge (it latches
// damping), so only what would not map onto the SDK types is rejected here.
bool valid(const pedi_lcm::robot_state_t&) { return true; }
bool valid(const pedi_lcm::robot_cmd_t& m) {
  for (std::int8_t mode : m.mode)
    if (mode < 0 || mode > static_cast<int>(hw::tron1::MotorMode::Torque)) return false;
  return true;
}
bool valid(const pedi_lcm::trb_plan_t& m) {
  for (const auto& v : m.x)
    for (double e : v)
      if (!std::isfinite(e)) return false;
  for (const auto& v : m.u)
    for (double e : v)
      if (!std::isfinite(e)) return false;
  constexpr int kMaxContact = static_cast<int>(ContactMode::Swing);
  constexpr int kMaxObject = static_cast<int>(ObjectMode::Slip);
  for (int k = 0; k < m.num_stages; ++k) {
    if (m.left_mode[k] < 0 || m.left_mode[k] > kMaxContact || m.right_mode[k] < 0 ||
        m.right_mode[k] > kMaxContact || m.object_mode[k] < 0 || m.object_mode[k] > kMaxObject ||
        (m.slide_direction[k] != 1 && m.slide_direction[k] != -1))
      return false;
  }
  for (double e : m.torso_point_offset_W)
    if (!std::isfinite(e)) return false;
  return std::isfinite(m.t0_s) && std::isfinite(m.dt_s) && m.dt_s > 0.0;
}

/// Subscribes to one channel; each message is decoded into a scratch copy and becomes the
/// latest only when it passes `accept` (before decoding), decodes whole, is valid() and is not
/// older than the latest.
template <class Msg>
class Inbox {
 public:
  using Accept = bool (*)(const void* data, int size, const void* ctx);

  Inbox(LcmBus& bus, const std::string& channel, double stale_after_s, const Msg& prototype,
        Accept accept = nullptr, const void* ctx = nullptr)
      : bus_(bus),
        fresh_(stale_after_s),
        scratch_(prototype),
        latest_(prototype),
        accept_(accept),
        ctx_(ctx) {
    sub_ = lcm_subscribe(bus.raw(), channel.c_str(), &Inbox::onMessage, this);
    if (!sub_) throw std::runtime_error("LCM: cannot subscribe to " + channel);
  }
  ~Inbox() { lcm_unsubscribe(bus_.raw(), sub_); }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  /// Drains the bus, then reports the stream's status; latest() holds the last valid message.
  ReceiveStatus poll() noexcept {
    arrived_ = false;
    bus_.poll();
    return fresh_.update(arrived_, runtime::monotonicNowNs());
  }
  const Msg& latest() const { return latest_; }
  LinkStats& stats() { return stats_; }

 private:
  static void onMessage(const lcm_recv_buf_t* rbuf, const char*, void* user) {
    static_cast<Inbox*>(user)->take(rbuf->data, static_cast<int>(rbuf->data_size));
  }
  void take(const void* data, int size) {
    const bool ok = (!accept_ || accept_(data, size, ctx_)) &&
                    scratch_.decode(data, 0, size) == size && valid(scratch_) &&
                    !(any_ && stampOf(scratch_) < stampOf(latest_));
    if (!ok) {
      ++stats_.rejected;
      return;
    }
    std::swap(scratch_, latest_);  // equal sizes: swaps buffers, no allocation
    any_ = arrived_ = true;
    ++stats_.received;
  }

  LcmBus& bus_;
  Freshness fresh_;
  Msg scratch_, latest_;
  Accept accept_;
  const void* ctx_;
  lcm_subscription_t* sub_ = nullptr;
  LinkStats stats_;
  bool arrived_ = false, any_ = false;
};

/// Encodes into a buffer sized once for the message's size, then publishes.
template <class Msg>
class Outbox {
 public:
  Outbox(LcmBus& bus, std::string channel, const Msg& prototype)
      : bus_(bus), channel_(std::move(channel)), buf_(prototype.getEncodedSize()) {}
  bool publish(const Msg& m) noexcept {
    const int n = m.getEncodedSize();
    const bool ok = n <= static_cast<int>(buf_.size()) && m.encode(buf_.data(), 0, n) == n &&
                    lcm_publish(bus_.raw(), channel_.c_str(), buf_.data(), n) == 0;
    ++(ok ? stats_.published : stats_.publish_failures);
    return ok;
  }
  LinkStats& stats() { return stats_; }

 private:
  LcmBus& bus_;
  std::string channel_;
  std::vector<std::uint8_t> buf_;
  LinkStats stats_;
};

/// One stream out and one in: an end of the robot link.
template <class OutMsg, class InMsg>
struct Duplex {
  Duplex(LcmBus& bus, const std::string& out_channel, const std::string& in_channel,
         double stale_after_s)
      : out(bus, out_channel, out_msg), in(bus, in_channel, stale_after_s, InMsg{}) {}
  const LinkStats& combinedStats() {
    const LinkStats &o = out.stats(), &i = in.stats();
    stats = {o.published, o.publish_failures, i.received, i.rejected};
    return stats;
  }
  OutMsg out_msg{};  ///< filled by the end, then published (declared before `out`)
  Outbox<OutMsg> out;
  Inbox<InMsg> in;
  LinkStats stats;
};

// ---- message <-> SDK mirror --------------------------------------------------------------------

template <class Dst, class Src>
void copyArray(Dst& dst, const Src& src, int n) {
  for (int i = 0; i < n; ++i) dst[i] = src[i];
}

/// dst = src for a number, element by element for an array (with the element type's cast).
template <class Dst, class Src>
void assignField(Dst& dst, const Src& src) {
  if constexpr (std::is_arithmetic_v<Dst>) {
    dst = static_cast<Dst>(src);
  } else {
    for (std::size_t i = 0; i < std::size(dst); ++i)
      dst[i] = static_cast<std::decay_t<decltype(dst[0])>>(src[i]);
  }
}
struct ToLcm {
  template <class L, class S>
  void operator()(L& lcm, const S& sdk) const {
    assignField(lcm, sdk);
  }
};
struct FromLcm {
  template <class L, class S>
  void operator()(const L& lcm, S& sdk) const {
    assignField(sdk, lcm);
  }
};

/// The LCM message's fields paired with the SDK mirror's, for either direction.
template <class Msg, class State, class Imu, class Copy>
void stateFields(Msg& m, State& s, Imu& imu, Copy copy) {
  copy(m.stamp_ns, s.stamp);
  copy(m.tau, s.tau);
  copy(m.q, s.q);
  copy(m.dq, s.dq);
  copy(m.imu_stamp_ns, imu.stamp);
  copy(m.acc, imu.acc);
  copy(m.gyro, imu.gyro);
  copy(m.quat, imu.quat);
}
template <class Msg, class Cmd, class Copy>
void commandFields(Msg& m, Cmd& c, Copy copy) {
  copy(m.stamp_ns, c.stamp);
  copy(m.mode, c.mode);
  copy(m.q, c.q);
  copy(m.dq, c.dq);
  copy(m.tau, c.tau);
  copy(m.Kp, c.Kp);
  copy(m.Kd, c.Kd);
}

struct PlanDims {
  int N, nx, nu;
};
pedi_lcm::trb_plan_t planPrototype(const PlanDims& d) {
  if (d.N < 1 || d.nx < 1 || d.nu < 1)
    throw std::invalid_argument("LCM plan link: N, nx, nu must be positive");
  pedi_lcm::trb_plan_t m;
  m.num_stages = d.N;
  m.num_states = d.N + 1;
  m.nx = d.nx;
  m.nu = d.nu;
  m.x.assign(d.N + 1, std::vector<double>(d.nx, 0.0));
  m.u.assign(d.N, std::vector<double>(d.nu, 0.0));
  m.left_mode.assign(d.N, 0);
  m.right_mode.assign(d.N, 0);
  m.object_mode.assign(d.N, 0);
  m.slide_direction.assign(d.N, 1);
  m.dt_s = 0.02;
  return m;
}
std::int32_t readBigEndianInt32(const void* data, int offset) {
  const auto* b = static_cast<const std::uint8_t*>(data) + offset;
  return static_cast<std::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
                                   (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
}
/// Checks the plan's sizes before decoding (so a hostile size cannot make decode allocate):
/// after the 8-byte type hash come t0, dt (doubles), valid (1 byte), the offset (3 doubles),
/// then num_stages, num_states, nx, nu.
bool acceptPlan(const void* data, int size, const void* ctx) {
  constexpr int kDims = 8 + 8 + 8 + 1 + 24;
  if (size < kDims + 16) return false;
  const auto& d = *static_cast<const PlanDims*>(ctx);
  return readBigEndianInt32(data, kDims) == d.N && readBigEndianInt32(data, kDims + 4) == d.N + 1 &&
         readBigEndianInt32(data, kDims + 8) == d.nx &&
         readBigEndianInt32(data, kDims + 12) == d.nu;
}
bool planHasDims(const TrbPlan& p, const PlanDims& d) {
  if (p.horizon() != d.N || static_cast<int>(p.x.size()) != d.N + 1 ||
      static_cast<int>(p.modes.size()) != d.N)
    return false;
  for (const auto& x : p.x)
    if (x.size() != d.nx) return false;
  for (const auto& u : p.u)
    if (u.size() != d.nu) return false;
  return true;
}

}  // namespace

// ---- LcmBus -------------------------------------------------------------------------------------

LcmBus::LcmBus(const std::string& url) : url_(url) {
  if (url.rfind("udpm://", 0) == 0 || url.rfind("mpudpm://", 0) == 0)
    throw std::runtime_error("LcmBus: " + url +
                             " is multicast; use memq:// in one process or tcpq://127.0.0.1:PORT "
                             "with an LcmTcpHub");
  lcm_ = lcm_create(url.c_str());
  if (!lcm_) throw std::runtime_error("LcmBus: LCM rejected the URL " + url);
  tcp_ = url.rfind("tcpq://", 0) == 0;
  keepNoDelay();
}

LcmBus::~LcmBus() {
  if (lcm_) lcm_destroy(lcm_);
}

// tcpq sends each frame as several small writes; with Nagle's algorithm on, the later ones wait
// for the peer's (delayed) acknowledgement, tens of milliseconds on loopback.
void LcmBus::keepNoDelay() noexcept {
  if (!tcp_) return;
  const int fd = lcm_get_fileno(lcm_);
  if (fd < 0 || fd == nodelay_fd_) return;
  const int one = 1;
  if (setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one)) == 0) nodelay_fd_ = fd;
}

int LcmBus::poll() noexcept {
  keepNoDelay();
  int n = 0;
  for (;;) {
    const int r = lcm_handle_timeout(lcm_, 0);
    if (r < 0) return n > 0 ? n : r;
    if (r == 0) return n;
    ++n;
  }
}

int LcmBus::waitOne(int timeout_ms) noexcept {
  keepNoDelay();
  return lcm_handle_timeout(lcm_, std::max(0, timeout_ms));
}

// ---- robot end --------------------------------------------------------------------------------

struct LcmRobotEnd::Impl : Duplex<pedi_lcm::robot_state_t, pedi_lcm::robot_cmd_t> {
  Impl(LcmBus& bus, const LcmChannels& ch, double stale_after_s)
      : Duplex(bus, ch.state, ch.command, stale_after_s) {}
};

LcmRobotEnd::LcmRobotEnd(LcmBus& bus, const LcmChannels& channels, double stale_after_s)
    : impl_(std::make_unique<Impl>(bus, channels, stale_after_s)) {}
LcmRobotEnd::~LcmRobotEnd() = default;

bool LcmRobotEnd::publishState(const hw::tron1::RobotState& state,
                               const hw::tron1::ImuData& imu) noexcept {
  stateFields(impl_->out_msg, state, imu, ToLcm{});
  return impl_->out.publish(impl_->out_msg);
}

ReceiveStatus LcmRobotEnd::receiveCommand(hw::tron1::RobotCmd& cmd) noexcept {
  const ReceiveStatus s = impl_->in.poll();
  if (s != ReceiveStatus::NothingYet) commandFields(impl_->in.latest(), cmd, FromLcm{});
  return s;
}

const LinkStats& LcmRobotEnd::stats() const { return impl_->combinedStats(); }

// ---- controller end -----------------------------------------------------------------------------

struct LcmControllerEnd::Impl : Duplex<pedi_lcm::robot_cmd_t, pedi_lcm::robot_state_t> {
  Impl(LcmBus& bus, const LcmChannels& ch, double stale_after_s)
      : Duplex(bus, ch.command, ch.state, stale_after_s) {}
};

LcmControllerEnd::LcmControllerEnd(LcmBus& bus, const LcmChannels& channels, double stale_after_s)
    : impl_(std::make_unique<Impl>(bus, channels, stale_after_s)) {}
LcmControllerEnd::~LcmControllerEnd() = default;

bool LcmControllerEnd::publishCommand(const hw::tron1::RobotCmd& cmd) noexcept {
  commandFields(impl_->out_msg, cmd, ToLcm{});
  return impl_->out.publish(impl_->out_msg);
}

ReceiveStatus LcmControllerEnd::receiveState(hw::tron1::RobotState& state,
                                             hw::tron1::ImuData& imu) noexcept {
  const ReceiveStatus s = impl_->in.poll();
  if (s != ReceiveStatus::NothingYet) stateFields(impl_->in.latest(), state, imu, FromLcm{});
  return s;
}

const LinkStats& LcmControllerEnd::stats() const { return impl_->combinedStats(); }

// ---- plans
// ---------------------------------------------------------------------------------------

struct LcmPlanPublisher::Impl {
  Impl(LcmBus& bus, const PlanDims& d, const LcmChannels& ch)
      : dims(d), msg(planPrototype(d)), out(bus, ch.plan, msg) {}
  PlanDims dims;
  pedi_lcm::trb_plan_t msg;
  Outbox<pedi_lcm::trb_plan_t> out;
};

LcmPlanPublisher::LcmPlanPublisher(LcmBus& bus, int N, int nx, int nu, const LcmChannels& channels)
    : impl_(std::make_unique<Impl>(bus, PlanDims{N, nx, nu}, channels)) {}
LcmPlanPublisher::~LcmPlanPublisher() = default;

bool LcmPlanPublisher::publishPlan(const TrbPlan& plan) noexcept {
  const PlanDims& d = impl_->dims;
  if (!planHasDims(plan, d)) {
    ++impl_->out.stats().publish_failures;
    return false;
  }
  pedi_lcm::trb_plan_t& m = impl_->msg;
  m.t0_s = plan.t0_s;
  m.dt_s = plan.dt_s;
  m.valid = plan.valid;
  copyArray(m.torso_point_offset_W, plan.torso_point_offset_W, 3);
  for (int k = 0; k <= d.N; ++k) copyArray(m.x[k], plan.x[k], d.nx);
  for (int k = 0; k < d.N; ++k) {
    copyArray(m.u[k], plan.u[k], d.nu);
    const StageMode& s = plan.modes[k];
    m.left_mode[k] = static_cast<std::int8_t>(s.wheel[0]);
    m.right_mode[k] = static_cast<std::int8_t>(s.wheel[1]);
    m.object_mode[k] = static_cast<std::int8_t>(s.object);
    m.slide_direction[k] = static_cast<std::int8_t>(s.slide_direction);
  }
  return impl_->out.publish(m);
}

const LinkStats& LcmPlanPublisher::stats() const { return impl_->out.stats(); }

struct LcmPlanSubscriber::Impl {
  Impl(LcmBus& bus, const PlanDims& d, const LcmChannels& ch, double stale_after_s)
      : dims(d), in(bus, ch.plan, stale_after_s, planPrototype(d), &acceptPlan, &dims) {}
  PlanDims dims;
  Inbox<pedi_lcm::trb_plan_t> in;
};

LcmPlanSubscriber::LcmPlanSubscriber(LcmBus& bus, int N, int nx, int nu,
                                     const LcmChannels& channels, double stale_after_s)
    : impl_(std::make_unique<Impl>(bus, PlanDims{N, nx, nu}, channels, stale_after_s)) {}
LcmPlanSubscriber::~LcmPlanSubscriber() = default;

ReceiveStatus LcmPlanSubscriber::receivePlan(TrbPlan& plan) noexcept {
  const ReceiveStatus s = impl_->in.poll();
  if (s == ReceiveStatus::NothingYet) return s;
  const PlanDims& d = impl_->dims;
  if (!planHasDims(plan, d)) {
    ++impl_->in.stats().rejected;
    return ReceiveStatus::NothingYet;
  }
  const pedi_lcm::trb_plan_t& m = impl_->in.latest();
  plan.t0_s = m.t0_s;
  plan.dt_s = m.dt_s;
  plan.valid = m.valid;
  copyArray(plan.torso_point_offset_W, m.torso_point_offset_W, 3);
  for (int k = 0; k <= d.N; ++k) copyArray(plan.x[k], m.x[k], d.nx);
  for (int k = 0; k < d.N; ++k) {
    copyArray(plan.u[k], m.u[k], d.nu);
    StageMode& st = plan.modes[k];
    st.wheel[0] = static_cast<ContactMode>(m.left_mode[k]);
    st.wheel[1] = static_cast<ContactMode>(m.right_mode[k]);
    st.object = static_cast<ObjectMode>(m.object_mode[k]);
    st.slide_direction = m.slide_direction[k];
  }
  return s;
}

const LinkStats& LcmPlanSubscriber::stats() const { return impl_->in.stats(); }

}  // namespace pedi::transport
