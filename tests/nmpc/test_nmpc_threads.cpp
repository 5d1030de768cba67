// The Riccati IPM's helper thread (RiccatiIpmOptions::num_threads = 2) changes where stages are
// evaluated and condensed, not the arithmetic: the closed loop must give bitwise the same plans,
// iteration counts and statuses as one thread, on every instance, in solve() and in the RTI.
#include <gtest/gtest.h>

#include "nmpc/nmpc_instances.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {
double maxAbsDiff(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  double d = a.size() == b.size() ? 0.0 : 1e300;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    d = std::max(d, (a[k] - b[k]).lpNorm<Eigen::Infinity>());
  return d;
}

void compareThreads(Instance inst) {
  NmpcConfig c1 = baseConfig(inst), c2 = c1;
  c2.riccati.num_threads = 2;
  Nmpc one(TrbParams::tron1(), c1), two(TrbParams::tron1(), c2);
  InstanceSetup s;
  closedLoopPair(inst, one, two, s, 5, [&](const NmpcSolution& a, const NmpcSolution& b, int step) {
    EXPECT_EQ(a.status, NmpcStatus::Solved) << name(inst) << " step " << step;
    EXPECT_EQ(a.status, b.status) << name(inst) << " step " << step;
    EXPECT_EQ(a.stats.iterations, b.stats.iterations) << name(inst) << " step " << step;
    EXPECT_EQ(maxAbsDiff(a.x, b.x), 0.0) << name(inst) << " step " << step;
    EXPECT_EQ(maxAbsDiff(a.u, b.u), 0.0) << name(inst) << " step " << step;
  });
  // real-time iterations from the same warm start
  for (int step = 0; step < 3; ++step) {
    ASSERT_EQ(one.prepare(s.ref, s.schedule), NmpcStatus::Solved);
    ASSERT_EQ(two.prepare(s.ref, s.schedule), NmpcStatus::Solved);
    const NmpcSolution& a = one.feedback(s.x0);
    const NmpcSolution& b = two.feedback(s.x0);
    ASSERT_EQ(a.status, NmpcStatus::RtiStep);
    EXPECT_EQ(b.status, NmpcStatus::RtiStep);
    EXPECT_EQ(maxAbsDiff(a.x, b.x), 0.0) << name(inst) << " RTI step " << step;
    EXPECT_EQ(maxAbsDiff(a.u, b.u), 0.0) << name(inst) << " RTI step " << step;
    advanceShifted(a, 0.01, s);
  }
}
}  // namespace

TEST(NmpcThreads, TwoThreadsGiveBitwiseTheSameClosedLoop) {
  for (Instance inst : kAllInstances) compareThreads(inst);
}

TEST(NmpcThreads, CreatingAndDestroyingManyThreadedSolversIsSafe) {
  // the helper thread starts in the constructor and is joined in the destructor, sleeping or not
  NmpcConfig c = baseConfig(Instance::StanceForward);
  c.riccati.num_threads = 2;
  InstanceSetup s;
  for (int i = 0; i < 20; ++i) {
    Nmpc n(TrbParams::tron1(), c);
    if (i == 0) fill(Instance::StanceForward, n, s);
    if (i % 2 == 0) {
      EXPECT_EQ(n.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
    }
  }
}
