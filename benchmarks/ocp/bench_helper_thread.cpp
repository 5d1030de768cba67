// What a job handed to the solvers' helper thread (src/solvers/helper_thread.hpp) costs: a
// forEach() of two items of ~20 us each when the helper is still polling (it takes one item, the
// job ends after ~20 us) and when it has gone to sleep (the caller wakes it and, if the wake-up
// is slower than an item, runs both). The difference is the price of a sleeping helper; wake()
// alone is the caller's part of it (the notification). Run pinned to two cores:
//   taskset -c 0,1 ./bench_helper_thread
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include "common/bench_context.hpp"
#include "solvers/helper_thread.hpp"

namespace {

using pedi::ocp::HelperThread;
using Clock = std::chrono::steady_clock;

void busyWait(std::chrono::microseconds d) {
  const auto end = Clock::now() + d;
  while (Clock::now() < end) pedi::ocp::cpuRelax();
}

// Two 20 us items; `sleep`: the helper has been idle for 2 ms (asleep) when the job comes.
void forEachTwoItems(benchmark::State& st, bool sleep) {
  HelperThread helper(1);
  auto item = [](int) { busyWait(std::chrono::microseconds(20)); };
  for (auto _ : st) {
    st.PauseTiming();
    if (sleep) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    st.ResumeTiming();
    helper.forEach(2, item);
  }
}

// The caller's cost of waking a sleeping helper (an empty job and the notification).
void wakeSleeping(benchmark::State& st) {
  HelperThread helper(1);
  for (auto _ : st) {
    st.PauseTiming();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    st.ResumeTiming();
    helper.wake();
  }
}

}  // namespace

BENCHMARK_CAPTURE(forEachTwoItems, helper_polling, false)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(forEachTwoItems, helper_asleep, true)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Iterations(2000);
BENCHMARK(wakeSleeping)->Unit(benchmark::kMicrosecond)->UseRealTime()->Iterations(2000);
PEDI_BENCHMARK_MAIN();
