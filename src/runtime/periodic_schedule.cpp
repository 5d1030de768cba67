#include "pedi/runtime/periodic_schedule.hpp"

#include <cmath>
#include <stdexcept>

namespace pedi::runtime {

PeriodicSchedule::PeriodicSchedule(double rate_hz, std::int64_t start_ns) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw std::invalid_argument("PeriodicSchedule: rate_hz must be positive");
  period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
  restart(start_ns);
}

void PeriodicSchedule::restart(std::int64_t start_ns) noexcept {
  release_ns_ = begin_ns_ = start_ns;
  ticks_ = misses_ = skipped_ = 0;
  wakeup_.clear();
  execution_.clear();
}

void PeriodicSchedule::begin(std::int64_t now_ns) noexcept {
  begin_ns_ = now_ns;
  wakeup_.add((now_ns - release_ns_) * 1e-3);
}

void PeriodicSchedule::end(std::int64_t now_ns) noexcept {
  execution_.add((now_ns - begin_ns_) * 1e-3);
  ++ticks_;
  release_ns_ += period_ns_;  // this tick's deadline and the next release
  if (now_ns > release_ns_) ++misses_;
  if (now_ns - release_ns_ > period_ns_) {
    const std::int64_t behind = (now_ns - release_ns_) / period_ns_;
    skipped_ += behind;
    release_ns_ += behind * period_ns_;
  }
}

}  // namespace pedi::runtime
