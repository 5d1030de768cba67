#pragma once
// Real-time scheduling of the calling thread: SCHED_FIFO at a priority and pinning to one CPU,
// each applied when the system permits it (root or CAP_SYS_NICE, an rtprio limit; containers
// usually refuse), with a message saying what was applied and what was refused.
#include <string>

namespace pedi::runtime {

struct ThreadPolicy {
  int fifo_priority = 0;  ///< 1..99 asks for SCHED_FIFO; 0 leaves the scheduler as it is
  int cpu = -1;           ///< >= 0 pins to that CPU; -1 leaves the affinity as it is
};

struct ThreadPolicyResult {
  bool fifo = false;    ///< SCHED_FIFO is in effect
  bool pinned = false;  ///< the affinity is the one CPU asked for
  std::string message;  ///< one line per request (applied, or refused and why)
};

/// Applies `policy` to the calling thread. Never throws; threads it starts afterwards inherit
/// the scheduler and the affinity.
ThreadPolicyResult applyToCurrentThread(const ThreadPolicy& policy);

/// mlockall(MCL_CURRENT | MCL_FUTURE), so that no page fault stalls a tick; false (with the
/// reason in `message`) when refused, and skipped under AddressSanitizer.
bool lockMemory(std::string& message);

}  // namespace pedi::runtime
