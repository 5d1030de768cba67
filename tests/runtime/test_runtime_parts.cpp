// The runner's parts: percentiles against the sorted samples, the deadline rule on a synthetic
// clock, absolute sleeps, the signal flag, thread policies that may be refused.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <random>
#include <vector>

#include "common/alloc_counter.hpp"
#include "pedi/runtime/clock.hpp"
#include "pedi/runtime/latency_histogram.hpp"
#include "pedi/runtime/periodic_schedule.hpp"
#include "pedi/runtime/shutdown_signal.hpp"
#include "pedi/runtime/thread_policy.hpp"

namespace pedi::runtime {
namespace {

TEST(LatencyHistogram, PercentilesWithinOneBinOfTheSortedSamples) {
  std::mt19937 rng(3);
  std::lognormal_distribution<double> d(4.0, 0.8);  // ~55 us median, a long tail
  LatencyHistogram h(2000.0, 1.0);
  std::vector<double> xs;
  for (int i = 0; i < 20000; ++i) {
    xs.push_back(d(rng));
    h.add(xs.back());
  }
  std::sort(xs.begin(), xs.end());
  for (double p : {1.0, 50.0, 90.0, 99.0, 99.9}) {
    // the sample of rank ceil(p n / 100), 1-based
    const double exact = xs[static_cast<std::size_t>(std::ceil(p / 100.0 * xs.size())) - 1];
    const double got = h.percentileUs(p);
    EXPECT_GE(got, exact) << p;
    EXPECT_LE(got, std::min(exact + 1.0, xs.back())) << p;
  }
  EXPECT_DOUBLE_EQ(h.maxUs(), xs.back());
  EXPECT_EQ(h.count(), 20000);
  double sum = 0;
  for (double x : xs) sum += x;
  EXPECT_NEAR(h.meanUs(), sum / xs.size(), 1e-9 * sum);
}

TEST(LatencyHistogram, BeyondTheRangeAndBadValues) {
  LatencyHistogram h(100.0, 1.0);
  EXPECT_EQ(h.percentileUs(50), 0.0);
  h.add(5000.0);
  h.add(std::nan(""));
  h.add(-3.0);
  EXPECT_EQ(h.count(), 3);
  EXPECT_EQ(h.maxUs(), 5000.0);
  EXPECT_EQ(h.percentileUs(100), 5000.0);
  EXPECT_LE(h.percentileUs(10), 1.0);
  EXPECT_THROW(LatencyHistogram(1.0, 2.0), std::invalid_argument);
}

TEST(PeriodicSchedule, DeadlineMissesAndSkippedReleasesOnASyntheticClock) {
  const std::int64_t ms = 1'000'000;
  PeriodicSchedule s(1000.0, 0);
  EXPECT_EQ(s.periodNs(), ms);
  // tick 0 on time, 0.3 ms of work
  s.begin(0);
  s.end(300'000);
  EXPECT_EQ(s.nextReleaseNs(), ms);
  EXPECT_EQ(s.deadlineMisses(), 0);
  // tick 1 wakes 0.2 ms late, works 1.0 ms: ends at 2.2 ms, after its deadline (2 ms)
  s.begin(ms + 200'000);
  s.end(2 * ms + 200'000);
  EXPECT_EQ(s.deadlineMisses(), 1);
  EXPECT_EQ(s.nextReleaseNs(), 2 * ms);  // late but not a whole period: run at once
  // tick 2 stalls 3.5 ms: ends at 5.7 ms; releases 3, 4 ms are skipped, next is 5 ms
  s.begin(2 * ms + 200'000);
  s.end(5 * ms + 700'000);
  EXPECT_EQ(s.deadlineMisses(), 2);
  EXPECT_EQ(s.skippedReleases(), 2);
  EXPECT_EQ(s.nextReleaseNs(), 5 * ms);
  EXPECT_EQ(s.ticks(), 3);
  EXPECT_NEAR(s.missFraction(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.wakeupLatency().maxUs(), 200.0, 1e-9);
  EXPECT_NEAR(s.executionTime().maxUs(), 3500.0, 1e-9);
  EXPECT_THROW(PeriodicSchedule(0.0, 0), std::invalid_argument);
}

TEST(Clock, AbsoluteSleepDoesNotWakeEarlyAndDoesNotAllocate) {
  int early = 0;
  test::AllocationCounter allocs;
  for (int i = 0; i < 20; ++i) {
    const std::int64_t t = monotonicNowNs() + 500'000;
    sleepUntilNs(t);
    early += monotonicNowNs() < t;
  }
  sleepUntilNs(monotonicNowNs() - 1'000'000);  // in the past: returns at once
  const std::size_t n_alloc = allocs.count();
  EXPECT_EQ(early, 0);
  if (test::allocationCountingAvailable()) {
    EXPECT_EQ(n_alloc, 0u);
  }
  EXPECT_GT(wallClockNowNs(), 1'600'000'000'000'000'000ull);  // after 2020
}

TEST(ShutdownSignal, SigintAndSigtermSetTheFlagAndNamedTheSignal) {
  installShutdownHandlers();
  clearShutdownRequest();
  EXPECT_FALSE(shutdownRequested());
  std::raise(SIGINT);
  EXPECT_TRUE(shutdownRequested());
  EXPECT_EQ(shutdownSignal(), SIGINT);
  clearShutdownRequest();
  std::raise(SIGTERM);
  EXPECT_TRUE(shutdownRequested());
  EXPECT_EQ(shutdownSignal(), SIGTERM);
  clearShutdownRequest();
  requestShutdown();
  EXPECT_TRUE(shutdownRequested());
  EXPECT_EQ(shutdownSignal(), 0);
  clearShutdownRequest();
  removeShutdownHandlers();
}

TEST(ThreadPolicy, AppliedOrRefusedWithAMessageNeverFatal) {
  cpu_set_t original;
  sched_getaffinity(0, sizeof(original), &original);
  const ThreadPolicyResult r = applyToCurrentThread(ThreadPolicy{10, 0});
  EXPECT_FALSE(r.message.empty());
  EXPECT_NE(r.message.find(r.fifo ? "set" : "refused"), std::string::npos) << r.message;
  std::printf("thread policy here: %s\n", r.message.c_str());
  // back to normal scheduling for the rest of the suite
  sched_param sp{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp);
  pthread_setaffinity_np(pthread_self(), sizeof(original), &original);
  const ThreadPolicyResult none = applyToCurrentThread(ThreadPolicy{});
  EXPECT_FALSE(none.fifo);
  EXPECT_FALSE(none.pinned);
}

}  // namespace
}  // namespace pedi::runtime
