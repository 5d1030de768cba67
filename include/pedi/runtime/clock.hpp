#pragma once
// The monotonic clock the runner's loops and the transports' staleness checks share
// (CLOCK_MONOTONIC: never steps, unlike the wall clock the robot stamps its messages with).
#include <cstdint>

namespace pedi::runtime {

/// CLOCK_MONOTONIC now [ns].
std::int64_t monotonicNowNs() noexcept;
/// Sleeps until the absolute CLOCK_MONOTONIC time t_ns (clock_nanosleep with TIMER_ABSTIME,
/// resumed after signals, so a late wake-up does not push the next deadline back).
void sleepUntilNs(std::int64_t t_ns) noexcept;
/// CLOCK_REALTIME now [ns]: what the SDK stamps its messages with.
std::uint64_t wallClockNowNs() noexcept;

}  // namespace pedi::runtime
