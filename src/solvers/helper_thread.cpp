#include "helper_thread.hpp"

#include <chrono>

#include "pedi/ocp/stage_model.hpp"

namespace pedi::ocp {

namespace {
thread_local int tls_stage_worker = 0;
// How long the helper polls for the next task before it sleeps: inside a solve its tasks are up
// to about a millisecond apart, and a condition-variable wake-up costs tens of microseconds on
// a virtual machine. Between solves (an MPC period later) it sleeps.
constexpr auto kSpinTime = std::chrono::milliseconds(3);
constexpr int kSpinPolls = 20000;
}  // namespace

int currentStageWorker() { return tls_stage_worker; }

HelperThread::HelperThread(int worker_index) : th_([this, worker_index] { loop(worker_index); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lk(m_);
    stop_ = true;
  }
  cv_.notify_one();
  th_.join();
}

void HelperThread::start(void (*fn)(void*), void* ctx) {
  fn_ = fn;
  ctx_ = ctx;
  // seq_cst here and on the helper's side (store sleeping_, then read posted_): at least one of
  // the two sees the other's write, so a task is never posted to a sleeper without a wake-up
  posted_.fetch_add(1);
  if (sleeping_.load()) {
    // lock so that the notification cannot fall between the helper's check and its sleep
    std::lock_guard<std::mutex> lk(m_);
    cv_.notify_one();
  }
}

void HelperThread::wait() {
  const unsigned target = posted_.load(std::memory_order_relaxed);
  for (int i = 0; done_.load(std::memory_order_acquire) != target; ++i) {
    if (i < kSpinPolls)
      cpuRelax();
    else
      std::this_thread::yield();  // the helper may have been descheduled (loaded machine)
  }
}

void HelperThread::loop(int worker_index) {
  tls_stage_worker = worker_index;
  unsigned seen = 0;
  for (;;) {
    const auto spin_end = std::chrono::steady_clock::now() + kSpinTime;
    for (int polls = 0; posted_.load(std::memory_order_acquire) == seen; ++polls) {
      cpuRelax();
      if ((polls & 255) == 255 && std::chrono::steady_clock::now() > spin_end) break;
    }
    if (posted_.load(std::memory_order_acquire) == seen) {
      std::unique_lock<std::mutex> lk(m_);
      sleeping_.store(true);
      cv_.wait(lk, [&] { return stop_ || posted_.load() != seen; });
      sleeping_.store(false, std::memory_order_relaxed);
      if (stop_) return;
    }
    ++seen;
    fn_(ctx_);
    done_.store(seen, std::memory_order_release);
  }
}

}  // namespace pedi::ocp
