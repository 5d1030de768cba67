// The solvers' helper thread (src/solvers/helper_thread.hpp): every item of a job runs exactly
// once, forEach() splits a job into a prefix on the caller and a suffix on the helper (so that
// a stage stays on one core from one job to the next), and the look-ahead jobs (begin() /
// claimIf()) hand out items in ascending order to both threads.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <vector>

#include "pedi/ocp/stage_model.hpp"
#include "solvers/helper_thread.hpp"

namespace pedi::ocp {
namespace {

void busyWait(std::chrono::microseconds d) {
  const auto end = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < end) cpuRelax();
}

TEST(HelperThread, ForEachRunsEveryItemExactlyOnce) {
  HelperThread helper(1);
  for (int n : {0, 1, 2, 3, 26, 101}) {
    std::vector<std::atomic<int>> count(n);
    for (int rep = 0; rep < 300; ++rep) {
      for (auto& c : count) c.store(0);
      auto f = [&](int i) { count[i].fetch_add(1); };
      helper.forEach(n, f);
      for (int i = 0; i < n; ++i) ASSERT_EQ(count[i].load(), 1) << "n " << n << " item " << i;
    }
  }
}

// The caller takes items from the front and the helper from the back: the items each ran form
// a prefix [0, m) and a suffix [m, n).
TEST(HelperThread, ForEachGivesTheCallerAPrefixAndTheHelperASuffix) {
  HelperThread helper(1);
  const int n = 12;
  std::vector<int> worker(n);
  int jobs_shared = 0;
  for (int rep = 0; rep < 100; ++rep) {
    helper.wake();
    std::fill(worker.begin(), worker.end(), -1);
    auto f = [&](int i) {
      worker[i] = currentStageWorker();
      busyWait(std::chrono::microseconds(50));  // long enough for the helper to take some
    };
    helper.forEach(n, f);
    int m = 0;
    while (m < n && worker[m] == 0) ++m;
    for (int i = m; i < n; ++i) ASSERT_EQ(worker[i], 1) << "item " << i << " of rep " << rep;
    if (m > 0 && m < n) ++jobs_shared;
  }
  // on two cores the helper takes part in most jobs; one shared job proves the split
  EXPECT_GT(jobs_shared, 0);
}

// Look-ahead jobs: both threads claim from the front, and claimIf(i) succeeds only for the next
// unclaimed item: the caller walking the items in order runs each that the helper has not
// claimed, and every item runs once.
TEST(HelperThread, LookAheadHandsOutItemsInAscendingOrder) {
  HelperThread helper(1);
  const int n = 20;
  for (int rep = 0; rep < 100; ++rep) {
    std::vector<std::atomic<int>> count(n);
    std::vector<int> worker(n, -1);
    auto f = [&](int i) {
      count[i].fetch_add(1);
      worker[i] = currentStageWorker();
      busyWait(std::chrono::microseconds(20));
    };
    helper.begin(n, f);
    // the caller waits for item i in order, running it itself when it is still unclaimed
    for (int i = 0; i < n; ++i) {
      if (helper.claimIf(i)) {
        f(i);
        helper.complete();
      }
      EXPECT_FALSE(helper.claimIf(i)) << "item " << i << " claimed twice";
    }
    helper.finish();
    for (int i = 0; i < n; ++i) ASSERT_EQ(count[i].load(), 1) << "item " << i;
  }
}

}  // namespace
}  // namespace pedi::ocp
