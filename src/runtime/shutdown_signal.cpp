#include "pedi/runtime/shutdown_signal.hpp"

#include <atomic>
#include <csignal>

namespace pedi::runtime {
namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_requested{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

extern "C" void onShutdownSignal(int sig) {
  g_signal.store(sig, std::memory_order_relaxed);
  g_requested.store(true, std::memory_order_release);
}

}  // namespace

void installShutdownHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onShutdownSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking call returns EINTR and the loop sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void removeShutdownHandlers() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool shutdownRequested() noexcept { return g_requested.load(std::memory_order_acquire); }
void requestShutdown() noexcept { g_requested.store(true, std::memory_order_release); }
void clearShutdownRequest() noexcept {
  g_requested.store(false, std::memory_order_release);
  g_signal.store(0, std::memory_order_relaxed);
}
int shutdownSignal() noexcept { return g_signal.load(std::memory_order_relaxed); }

}  // namespace pedi::runtime
