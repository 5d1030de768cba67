#pragma once
// One persistent helper thread that shares a list of independent items (the stages of an
// evaluation or of the look-ahead condensation) with the calling thread. Items are claimed one at
// a time by whichever thread gets there first: in a look-ahead job (begin()) both threads take
// them in ascending order, in forEach() the caller from the front and the helper from the back.
// So a helper that is asleep, slow to wake (a halted virtual CPU) or descheduled never holds the
// caller up: the caller simply does more of the items itself, and waits only for items the helper
// is already working on.
// Started once, at construction; nothing here allocates or throws after that. Internal to the
// solvers.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pedi::ocp {

/// One polling step of a spin-wait.
inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

/// Spins until `done()`, then yields between polls (on a loaded machine the thread that makes
/// it true may have been descheduled).
template <class Done>
void spinUntil(Done done) {
  for (int i = 0; !done(); ++i) {
    if (i < 20000)
      cpuRelax();
    else
      std::this_thread::yield();
  }
}

/// Waits until `flag` is non-zero and returns it.
inline int awaitFlag(const std::atomic<int>& flag) {
  int v = 0;
  spinUntil([&] { return (v = flag.load(std::memory_order_acquire)) != 0; });
  return v;
}

class HelperThread {
 public:
  /// `worker_index` is what currentStageWorker() returns on the helper thread.
  explicit HelperThread(int worker_index);
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  /// Publishes items 0..n-1 of `f(int)`; `f` must stay alive until finish() returns. Then the
  /// caller may claim items with claimIf() (reporting each with complete()) and must end with
  /// finish().
  template <class F>
  void begin(int n, F& f) {
    publishJob(n, f, false);
  }
  /// Claims item i if it is the next unclaimed one.
  bool claimIf(int i);
  /// The caller reports an item it claimed as done.
  void complete() { done_.fetch_add(1, std::memory_order_acq_rel); }
  /// Runs every item not claimed yet on the caller, then waits for those in progress.
  void finish();
  /// Starts a busy phase (a solve): wakes a sleeping helper (an empty job) and keeps it polling
  /// between jobs, up to a bound, until idle(); returns at once.
  void wake() {
    active_.store(true, std::memory_order_relaxed);
    publish(0, nullptr, nullptr, false);
  }
  /// Ends the busy phase: the helper blocks after a short poll once its current job is done.
  void idle() { active_.store(false, std::memory_order_relaxed); }
  /// All items through the caller and the helper; returns when all are done. The caller takes
  /// items from the front, the helper from the back: a stage then tends to stay on the same
  /// core from one forEach to the next (its data in that core's cache), and neither thread ever
  /// waits for an item the other has not started.
  template <class F>
  void forEach(int n, F& f) {
    publishJob(n, f, true);
    finish();
  }

 private:
  // state_ = generation (24 bits) | end of the unclaimed items (20 bits) | first unclaimed
  // item (20 bits): the unclaimed items are [first, end)
  static constexpr int kBits = 20;
  static constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
  void publish(int n, void (*fn)(void*, int), void* ctx, bool helper_from_back);
  template <class F>
  void publishJob(int n, F& f, bool helper_from_back) {
    publish(
        n, +[](void* c, int i) { (*static_cast<F*>(c))(i); }, &f, helper_from_back);
  }
  int claim(std::uint64_t gen, int only = -1, bool from_back = false);
  // claims and runs items of `gen` (from the back or the front) until none is left
  void runClaimed(std::uint64_t gen, bool from_back = false);
  void loop(int worker_index);

  std::atomic<std::uint64_t> state_{0};
  std::atomic<int> done_{0};
  void (*fn_)(void*, int) = nullptr;
  void* ctx_ = nullptr;
  // which end the helper claims from; atomic because a helper that saw no item of the last job
  // may still read it when the next job is published
  std::atomic<bool> helper_from_back_{false};
  std::uint64_t gen_ = 0;  // the caller's current generation
  int n_ = 0;
  std::mutex m_;
  std::condition_variable cv_;
  std::atomic<bool> sleeping_{false};
  std::atomic<bool> active_{false};  // between wake() and idle()
  std::atomic<bool> stop_{false};
  std::thread th_;
};

}  // namespace pedi::ocp
