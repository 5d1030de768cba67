#pragma once
// Turns "did a message arrive" and the time since the last one into a ReceiveStatus, the same
// way for every transport.
#include <cstdint>

#include "pedi/transport/link_status.hpp"

namespace pedi::transport {

class Freshness {
 public:
  /// Throws std::invalid_argument unless stale_after_s > 0.
  explicit Freshness(double stale_after_s);
  /// One poll at monotonic time now_ns: `arrived` when a valid message was taken since the last.
  ReceiveStatus update(bool arrived, std::int64_t now_ns) noexcept;
  /// Monotonic time of the last valid message (0 before one).
  std::int64_t lastArrivalNs() const { return last_ns_; }
  double staleAfterS() const { return stale_after_ns_ * 1e-9; }

 private:
  std::int64_t stale_after_ns_;
  std::int64_t last_ns_ = 0;
  bool any_ = false;
};

}  // namespace pedi::transport
