// The in-process link (every field across, latest wins, staleness, no allocation) and the
// staleness rule shared by the transports.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "common/alloc_counter.hpp"
#include "pedi/transport/freshness.hpp"
#include "pedi/transport/in_process_link.hpp"
#include "transport/message_fixtures.hpp"

namespace pedi::transport {
namespace {

TEST(Freshness, NothingYetThenNewUnchangedAndStaleAtTheThreshold) {
  Freshness f(0.010);
  EXPECT_EQ(f.update(false, 5'000'000), ReceiveStatus::NothingYet);
  EXPECT_EQ(f.update(true, 10'000'000), ReceiveStatus::New);
  EXPECT_EQ(f.update(false, 20'000'000), ReceiveStatus::Unchanged);  // exactly 10 ms: not stale
  EXPECT_EQ(f.update(false, 20'000'001), ReceiveStatus::Stale);
  EXPECT_EQ(f.update(true, 30'000'000), ReceiveStatus::New);
  EXPECT_FALSE(isFresh(ReceiveStatus::Stale));
  EXPECT_TRUE(isFresh(ReceiveStatus::Unchanged));
  EXPECT_THROW(Freshness(0.0), std::invalid_argument);
  EXPECT_THROW(Freshness(-1.0), std::invalid_argument);
}

TEST(InProcessLink, EveryFieldCrossesBothWays) {
  InProcessLink link;
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  hw::tron1::RobotCmd c;
  EXPECT_EQ(link.controllerEnd().receiveState(s, imu), ReceiveStatus::NothingYet);
  EXPECT_EQ(link.robotEnd().receiveCommand(c), ReceiveStatus::NothingYet);

  const auto s0 = test::distinctState(123), s1 = test::distinctState(456, 1.0f);
  const auto imu1 = test::distinctImu(456, 2.0f);
  ASSERT_TRUE(link.robotEnd().publishState(s0, test::distinctImu(123)));
  ASSERT_TRUE(link.robotEnd().publishState(s1, imu1));  // the latest wins
  EXPECT_EQ(link.controllerEnd().receiveState(s, imu), ReceiveStatus::New);
  test::expectSame(s, s1);
  test::expectSame(imu, imu1);
  EXPECT_EQ(link.controllerEnd().receiveState(s, imu), ReceiveStatus::Unchanged);
  test::expectSame(s, s1);

  const auto c1 = test::distinctCmd(789, 3.0f);
  ASSERT_TRUE(link.controllerEnd().publishCommand(c1));
  EXPECT_EQ(link.robotEnd().receiveCommand(c), ReceiveStatus::New);
  test::expectSame(c, c1);
  EXPECT_EQ(link.robotEnd().stats().published, 2);
  EXPECT_EQ(link.controllerEnd().stats().received, 1);
}

TEST(InProcessLink, StaleAfterTheThresholdWithTheLastMessageKept) {
  InProcessLink link(0.005);
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  const auto s1 = test::distinctState(1);
  link.robotEnd().publishState(s1, test::distinctImu(1));
  EXPECT_EQ(link.controllerEnd().receiveState(s, imu), ReceiveStatus::New);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(link.controllerEnd().receiveState(s, imu), ReceiveStatus::Stale);
  test::expectSame(s, s1);
}

TEST(InProcessLink, TwoThreadsSeeWholeMessagesInOrderWithoutAllocating) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  InProcessLink link;
  std::atomic<bool> done{false};
  std::thread robot([&] {
    for (std::uint64_t k = 1; k <= 20000; ++k) {
      // every field carries k, so a torn message would show mixed values
      link.robotEnd().publishState(test::distinctState(k, static_cast<float>(k)),
                                   test::distinctImu(k, static_cast<float>(k)));
    }
    done = true;
  });
  test::AllocationCounter allocs;  // after the thread's own start-up allocation
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  std::uint64_t last = 0;
  long torn = 0, backwards = 0;
  while (!done || last < 20000) {
    if (link.controllerEnd().receiveState(s, imu) != ReceiveStatus::New) continue;
    torn += s.q[0] != static_cast<float>(s.stamp) || imu.stamp != s.stamp ||
            imu.acc[0] != static_cast<float>(s.stamp) + 9.0f;
    backwards += s.stamp <= last;
    last = s.stamp;
  }
  robot.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_EQ(allocs.count(), 0u);
}

}  // namespace
}  // namespace pedi::transport
