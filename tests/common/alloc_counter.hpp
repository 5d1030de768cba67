#pragma once
// Counts heap allocations made by this process (malloc/calloc/realloc/aligned allocs, which also
// covers operator new and Eigen's aligned_malloc), so a test can prove a per-tick call allocates
// nothing. Link the target pedi_test_alloc into the test executable.
//
//   pedi::test::AllocationCounter c;   // starts counting
//   controller.solve(...);
//   EXPECT_EQ(c.count(), 0u);
#include <cstddef>

namespace pedi::test {

/// Number of allocations since process start (monotonic).
std::size_t allocationsSoFar();
/// False where counting is unavailable (then tests should GTEST_SKIP with a message).
bool allocationCountingAvailable();

class AllocationCounter {
 public:
  AllocationCounter() : start_(allocationsSoFar()) {}
  std::size_t count() const { return allocationsSoFar() - start_; }
  void reset() { start_ = allocationsSoFar(); }

 private:
  std::size_t start_;
};

}  // namespace pedi::test
