#pragma once
// A hub for LCM's tcpq:// provider (target pedipulation::lcm): every message a connected LCM
// instance publishes goes to each connected instance that subscribed to its channel, over TCP
// on one host, no multicast. LCM 1.3.1 ships the client side only (its server is Java), so the
// project has this one; the simulator process of examples/tron1_sim_realtime hosts it.
//
//   pedi::transport::LcmTcpHub hub(7700);   // listens on 127.0.0.1:7700, serves on a thread
//   pedi::transport::LcmBus bus("tcpq://127.0.0.1:7700");
//
// Protocol (LCM's lcm_tcpq.c): big-endian 32-bit words; the hub greets with magic 0x287617fa
// and version 0x0100, the client with 0x287617fb and its version; then the client sends
// SUBSCRIBE (2) / UNSUBSCRIBE (3) + channel length + channel, or PUBLISH (1) + channel length
// + channel + data length + data, and the hub forwards PUBLISH frames. Subscriptions are
// matched as LCM regular expressions (whole channel name).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace pedi::transport {

class LcmTcpHub {
 public:
  /// Listens on address:port (a loopback address by default) and serves on its own thread.
  /// Port 0 picks a free one (port()). Throws std::runtime_error when it cannot listen.
  explicit LcmTcpHub(std::uint16_t port, const std::string& address = "127.0.0.1");
  /// Closes every connection and stops the thread.
  ~LcmTcpHub();
  LcmTcpHub(const LcmTcpHub&) = delete;
  LcmTcpHub& operator=(const LcmTcpHub&) = delete;

  std::uint16_t port() const { return port_; }
  /// "tcpq://address:port" for LcmBus.
  std::string url() const;
  long forwardedMessages() const { return forwarded_.load(std::memory_order_relaxed); }
  int clients() const { return clients_.load(std::memory_order_relaxed); }

  struct State;

 private:
  void serve();
  std::unique_ptr<State> state_;
  std::string address_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<long> forwarded_{0};
  std::atomic<int> clients_{0};
  std::thread thread_;
};

/// Waits until a TCP connection to address:port succeeds (a hub in another process is up), for
/// at most timeout_s. Connect before creating an LcmBus on it: LCM's tcpq client retries a
/// failed connection on every publish, printing a line each time.
bool waitForTcpListener(const std::string& address, std::uint16_t port, double timeout_s);

}  // namespace pedi::transport
