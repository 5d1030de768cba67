#include "helper_thread.hpp"

#include <chrono>

#include "pedi/ocp/stage_model.hpp"

namespace pedi::ocp {

namespace {
thread_local int tls_stage_worker = 0;
// The helper polls for kSpinTime after a job. Then, inside a call (between wake() and idle()),
// it keeps polling but yields the core at each poll: the caller's serial work between two jobs
// takes up to a few hundred microseconds, and blocking there (after 1 ms) made two-thread warm
// solves 2-3x slower on a loaded two-core machine (a woken helper competes for the caller's
// core). After the call it blocks (futex, through the condition variable), so an
// idle controller costs no CPU; waking it costs the caller ~4 us and the helper tens of
// microseconds (benchmarks/ocp/bench_helper_thread.cpp).
constexpr auto kSpinTime = std::chrono::microseconds(50);
constexpr int kPollsPerClockRead = 16;  // a pause is ~10-50 ns, a clock read ~20 ns
}  // namespace

int currentStageWorker() { return tls_stage_worker; }

HelperThread::HelperThread(int worker_index) : th_([this, worker_index] { loop(worker_index); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lk(m_);
    stop_.store(true);
  }
  cv_.notify_one();
  th_.join();
}

void HelperThread::publish(int n, void (*fn)(void*, int), void* ctx, bool helper_from_back) {
  // the previous job is finished (finish() returned), so nobody reads fn_/ctx_ now
  fn_ = fn;
  ctx_ = ctx;
  helper_from_back_.store(helper_from_back, std::memory_order_relaxed);
  n_ = n;
  done_.store(0, std::memory_order_relaxed);
  gen_ = (gen_ + 1) & ((std::uint64_t{1} << (64 - 2 * kBits)) - 1);
  // seq_cst store, then read sleeping_ (the helper: store sleeping_, then read state_): at least
  // one of the two sees the other's write, so a job is never published to a sleeper unnoticed
  state_.store((gen_ << (2 * kBits)) | (static_cast<std::uint64_t>(n) << kBits));
  if (sleeping_.load()) {
    std::lock_guard<std::mutex> lk(m_);
    cv_.notify_one();
  }
}

int HelperThread::claim(std::uint64_t gen, int only, bool from_back) {
  std::uint64_t s = state_.load(std::memory_order_acquire);
  for (;;) {
    if ((s >> (2 * kBits)) != gen) return -1;
    const int end = static_cast<int>((s >> kBits) & kMask);
    const int first = static_cast<int>(s & kMask);
    if (first >= end) return -1;
    const int item = from_back ? end - 1 : first;
    if (only >= 0 && item != only) return -1;
    const std::uint64_t next = from_back ? s - (std::uint64_t{1} << kBits) : s + 1;
    if (state_.compare_exchange_weak(s, next, std::memory_order_acq_rel)) return item;
  }
}

bool HelperThread::claimIf(int i) { return claim(gen_, i) == i; }

void HelperThread::runClaimed(std::uint64_t gen, bool from_back) {
  for (int i; (i = claim(gen, -1, from_back)) >= 0;) {
    fn_(ctx_, i);
    complete();
  }
}

void HelperThread::finish() {
  runClaimed(gen_);
  // then the items the helper is still working on (it may have been descheduled mid-item)
  spinUntil([&] { return done_.load(std::memory_order_acquire) == n_; });
}

void HelperThread::loop(int worker_index) {
  tls_stage_worker = worker_index;
  std::uint64_t seen = 0;  // last generation worked on
  for (;;) {
    const auto last_job = std::chrono::steady_clock::now();
    std::uint64_t gen = seen;
    for (int polls = 0;; ++polls) {
      gen = state_.load(std::memory_order_acquire) >> (2 * kBits);
      if (gen != seen || stop_.load(std::memory_order_relaxed)) break;
      cpuRelax();
      if (polls % kPollsPerClockRead != kPollsPerClockRead - 1) continue;
      if (std::chrono::steady_clock::now() - last_job < kSpinTime) continue;
      if (active_.load(std::memory_order_relaxed)) {
        std::this_thread::yield();
        continue;
      }
      {
        std::unique_lock<std::mutex> lk(m_);
        sleeping_.store(true);
        cv_.wait(lk, [&] { return stop_.load() || (state_.load() >> (2 * kBits)) != seen; });
        sleeping_.store(false);
      }
    }
    if (stop_.load()) return;
    seen = gen;
    // fn_/ctx_ belong to generation `gen` while one of its items is claimed and not completed
    runClaimed(gen, helper_from_back_.load(std::memory_order_relaxed));
  }
}

}  // namespace pedi::ocp
