#pragma once
// One persistent helper thread that runs a task handed to it while the caller works on
// something else (the Riccati IPM's look-ahead stage work). Started once, at construction; run()
// and wait() neither allocate nor throw. The helper spins briefly for new work, then sleeps on a
// condition variable, so an idle solver costs no CPU. Internal to the solvers.
#include <atomic>
#include <condition_variable>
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

/// Waits until `flag` is non-zero and returns it: spins, then yields (on a loaded machine the
/// thread that sets it may have been descheduled).
inline int awaitFlag(const std::atomic<int>& flag) {
  for (int i = 0;; ++i) {
    const int v = flag.load(std::memory_order_acquire);
    if (v != 0) return v;
    if (i < 20000)
      cpuRelax();
    else
      std::this_thread::yield();
  }
}

class HelperThread {
 public:
  /// `worker_index` is what currentStageWorker() returns on the helper thread.
  explicit HelperThread(int worker_index);
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  /// Starts `f()` on the helper; `f` must stay alive until wait() returns. One task at a time.
  template <class F>
  void run(F& f) {
    start(
        +[](void* c) { (*static_cast<F*>(c))(); }, &f);
  }
  /// Blocks until the task started by run() has finished (returns at once if none).
  void wait();

 private:
  void start(void (*fn)(void*), void* ctx);
  void loop(int worker_index);

  std::mutex m_;
  std::condition_variable cv_;
  void (*fn_)(void*) = nullptr;
  void* ctx_ = nullptr;
  std::atomic<unsigned> posted_{0};  // tasks handed over
  std::atomic<unsigned> done_{0};    // tasks finished
  std::atomic<bool> sleeping_{false};
  bool stop_ = false;
  std::thread th_;
};

}  // namespace pedi::ocp
