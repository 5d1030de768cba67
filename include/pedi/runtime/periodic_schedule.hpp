#pragma once
// The release times of a periodic loop on the monotonic clock: tick k is released at
// start + k period (absolute, so late ticks do not drift the rate). A tick that ends after the
// next release missed its deadline; releases already past when a tick ends by more than one
// period are skipped (counted), so that a stalled loop resumes at its rate instead of bursting.
//
//   runtime::PeriodicSchedule s(1000.0, runtime::monotonicNowNs());
//   for (;;) { runtime::sleepUntilNs(s.nextReleaseNs()); s.begin(now()); work(); s.end(now()); }
#include <cstdint>

#include "pedi/runtime/latency_histogram.hpp"

namespace pedi::runtime {

class PeriodicSchedule {
 public:
  /// Throws std::invalid_argument unless rate_hz > 0.
  PeriodicSchedule(double rate_hz, std::int64_t start_ns);
  /// Restarts the releases (and clears the counters) at start_ns.
  void restart(std::int64_t start_ns) noexcept;

  std::int64_t nextReleaseNs() const { return release_ns_; }
  std::int64_t periodNs() const { return period_ns_; }
  /// The tick starts at now_ns (>= nextReleaseNs()): records its wake-up latency.
  void begin(std::int64_t now_ns) noexcept;
  /// The tick ended at now_ns: records its execution time and deadline, moves to the next release.
  void end(std::int64_t now_ns) noexcept;

  long ticks() const { return ticks_; }
  long deadlineMisses() const { return misses_; }
  long skippedReleases() const { return skipped_; }
  /// Deadline misses per tick (0 before the first).
  double missFraction() const { return ticks_ ? static_cast<double>(misses_) / ticks_ : 0.0; }
  /// Release -> start of the tick [us].
  const LatencyHistogram& wakeupLatency() const { return wakeup_; }
  /// Start -> end of the tick [us].
  const LatencyHistogram& executionTime() const { return execution_; }

 private:
  std::int64_t period_ns_, release_ns_ = 0, begin_ns_ = 0;
  long ticks_ = 0, misses_ = 0, skipped_ = 0;
  LatencyHistogram wakeup_, execution_;
};

}  // namespace pedi::runtime
