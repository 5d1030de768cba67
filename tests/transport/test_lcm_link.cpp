// The LCM link over memq:// (one process, no network) and tcpq:// through LcmTcpHub on
// 127.0.0.1: every field round-trips, malformed messages are rejected with a count, old ones
// are dropped, staleness is reported, and the library's side of a tick does not allocate.
#include <gtest/gtest.h>
#include <lcm/lcm.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "common/alloc_counter.hpp"
#include "pedi/transport/lcm_link.hpp"
#include "pedi/transport/lcm_tcp_hub.hpp"
#include "transport/message_fixtures.hpp"

namespace pedi::transport {
namespace {

TEST(LcmLink, StateAndCommandRoundTripEveryFieldOverMemq) {
  LcmBus bus("memq://");
  LcmRobotEnd robot(bus);
  LcmControllerEnd ctrl(bus);
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  hw::tron1::RobotCmd c;
  EXPECT_EQ(ctrl.receiveState(s, imu), ReceiveStatus::NothingYet);
  EXPECT_EQ(robot.receiveCommand(c), ReceiveStatus::NothingYet);

  const auto s1 = test::distinctState(1'700'000'000'123'456'789ull, 1.5f);
  const auto imu1 = test::distinctImu(1'700'000'000'123'456'790ull, -2.5f);
  ASSERT_TRUE(robot.publishState(s1, imu1));
  EXPECT_EQ(ctrl.receiveState(s, imu), ReceiveStatus::New);
  test::expectSame(s, s1);
  test::expectSame(imu, imu1);
  EXPECT_EQ(ctrl.receiveState(s, imu), ReceiveStatus::Unchanged);

  const auto c1 = test::distinctCmd(1'700'000'000'223'456'789ull, 0.75f);
  ASSERT_TRUE(ctrl.publishCommand(c1));
  EXPECT_EQ(robot.receiveCommand(c), ReceiveStatus::New);
  test::expectSame(c, c1);
  EXPECT_EQ(ctrl.stats().received, 1);
  EXPECT_EQ(ctrl.stats().published, 1);
  EXPECT_EQ(robot.stats().rejected, 0);
}

TEST(LcmLink, ShortWrongTypeBadModeAndOlderMessagesAreRejectedAndTheLastGoodKept) {
  LcmBus bus("memq://");
  LcmRobotEnd robot(bus);
  LcmControllerEnd ctrl(bus);
  const LcmChannels ch;
  const auto c1 = test::distinctCmd(1000);
  ASSERT_TRUE(ctrl.publishCommand(c1));
  hw::tron1::RobotCmd c;
  ASSERT_EQ(robot.receiveCommand(c), ReceiveStatus::New);

  // a truncated copy of a valid message
  hw::tron1::RobotCmd c2 = test::distinctCmd(2000, 5.0f);
  {
    LcmBus tap("memq://");  // encodes through its own end, captured below
    LcmRobotEnd tap_robot(tap);
    LcmControllerEnd tap_ctrl(tap);
    struct Capture {
      std::vector<std::uint8_t> bytes;
      static void on(const lcm_recv_buf_t* rb, const char*, void* u) {
        auto* self = static_cast<Capture*>(u);
        const auto* p = static_cast<const std::uint8_t*>(rb->data);
        self->bytes.assign(p, p + rb->data_size);
      }
    } cap;
    lcm_subscribe(tap.raw(), ch.command.c_str(), &Capture::on, &cap);
    tap_ctrl.publishCommand(c2);
    tap.poll();
    ASSERT_GT(cap.bytes.size(), 16u);
    lcm_publish(bus.raw(), ch.command.c_str(), cap.bytes.data(),
                static_cast<unsigned>(cap.bytes.size() - 5));
    // a bad mode byte: the first mode is the byte after the hash and the stamp
    std::vector<std::uint8_t> bad = cap.bytes;
    bad[16] = 9;
    lcm_publish(bus.raw(), ch.command.c_str(), bad.data(), static_cast<unsigned>(bad.size()));
  }
  const char junk[] = "not an LCM message";
  lcm_publish(bus.raw(), ch.command.c_str(), junk, sizeof(junk));
  // a state message on the command channel (wrong type hash)
  {
    LcmRobotEnd wrong(bus, LcmChannels{ch.command, "UNUSED_CMD", ch.plan});
    wrong.publishState(test::distinctState(3000), test::distinctImu(3000));
  }
  EXPECT_NE(robot.receiveCommand(c), ReceiveStatus::New);
  test::expectSame(c, c1);
  EXPECT_EQ(robot.stats().rejected, 4);
  EXPECT_EQ(robot.stats().received, 1);

  // older than the latest: dropped; newer: taken
  ASSERT_TRUE(ctrl.publishCommand(test::distinctCmd(500)));
  EXPECT_NE(robot.receiveCommand(c), ReceiveStatus::New);
  EXPECT_EQ(robot.stats().rejected, 5);
  ASSERT_TRUE(ctrl.publishCommand(c2));
  EXPECT_EQ(robot.receiveCommand(c), ReceiveStatus::New);
  test::expectSame(c, c2);
}

TEST(LcmLink, StaleAfterTheThresholdAndTheLatestOfSeveralIsTaken) {
  LcmBus bus("memq://");
  LcmRobotEnd robot(bus);
  LcmControllerEnd ctrl(bus, LcmChannels{}, 0.005);
  for (std::uint64_t k = 1; k <= 5; ++k)
    robot.publishState(test::distinctState(k, static_cast<float>(k)), test::distinctImu(k));
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  EXPECT_EQ(ctrl.receiveState(s, imu), ReceiveStatus::New);
  EXPECT_EQ(s.stamp, 5u);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(ctrl.receiveState(s, imu), ReceiveStatus::Stale);
  EXPECT_EQ(s.stamp, 5u);
}

TEST(LcmLink, MulticastUrlsAreRefused) {
  EXPECT_THROW(LcmBus("udpm://239.255.76.67:7667?ttl=0"), std::runtime_error);
  EXPECT_THROW(LcmBus("mpudpm://239.255.76.67:7667"), std::runtime_error);
  EXPECT_THROW(LcmBus("nosuchprovider://"), std::runtime_error);
}

TrbPlan distinctPlan(int N, int nx, int nu) {
  TrbPlan p;
  p.resize(N, nx, nu);
  p.t0_s = 12.5;
  p.dt_s = 0.02;
  p.valid = true;
  p.torso_point_offset_W = Eigen::Vector3d(0.01, -0.02, 0.03);
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < nx; ++i) p.x[k][i] = 100.0 * k + i + 0.5;
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < nu; ++i) p.u[k][i] = -10.0 * k - i - 0.25;
    p.modes[k].wheel[0] = static_cast<ContactMode>(k % 3);
    p.modes[k].wheel[1] = static_cast<ContactMode>((k + 1) % 3);
    p.modes[k].object = static_cast<ObjectMode>(k % 2);
    p.modes[k].slide_direction = k % 2 ? 1 : -1;
  }
  return p;
}

TEST(LcmPlanLink, EveryFieldRoundTripsAndOtherSizesAreRejected) {
  const int N = 25, nx = 18, nu = 12;
  LcmBus bus("memq://");
  LcmPlanPublisher pub(bus, N, nx, nu);
  LcmPlanSubscriber sub(bus, N, nx, nu);
  TrbPlan got;
  got.resize(N, nx, nu);
  EXPECT_EQ(sub.receivePlan(got), ReceiveStatus::NothingYet);
  const TrbPlan p = distinctPlan(N, nx, nu);
  ASSERT_TRUE(pub.publishPlan(p));
  ASSERT_EQ(sub.receivePlan(got), ReceiveStatus::New);
  EXPECT_EQ(got.t0_s, p.t0_s);
  EXPECT_EQ(got.dt_s, p.dt_s);
  EXPECT_EQ(got.valid, p.valid);
  EXPECT_EQ(got.torso_point_offset_W, p.torso_point_offset_W);
  for (int k = 0; k <= N; ++k) EXPECT_EQ(got.x[k], p.x[k]) << k;
  for (int k = 0; k < N; ++k) {
    EXPECT_EQ(got.u[k], p.u[k]) << k;
    EXPECT_EQ(got.modes[k].wheel, p.modes[k].wheel) << k;
    EXPECT_EQ(got.modes[k].object, p.modes[k].object) << k;
    EXPECT_EQ(got.modes[k].slide_direction, p.modes[k].slide_direction) << k;
  }

  // a publisher of another horizon: rejected before decoding; a plan of the wrong size is not
  // published
  LcmPlanPublisher other(bus, N - 1, nx, nu);
  EXPECT_TRUE(other.publishPlan(distinctPlan(N - 1, nx, nu)));
  EXPECT_FALSE(pub.publishPlan(distinctPlan(N, nx + 1, nu)));
  TrbPlan p2 = distinctPlan(N, nx, nu);
  p2.x[3][2] = std::numeric_limits<double>::quiet_NaN();  // non-finite: rejected
  p2.t0_s = 13.0;
  ASSERT_TRUE(pub.publishPlan(p2));
  EXPECT_EQ(sub.receivePlan(got), ReceiveStatus::Unchanged);
  EXPECT_EQ(sub.stats().rejected, 2);
  EXPECT_EQ(got.t0_s, p.t0_s);
}

TEST(LcmLink, TcpHubOnLoopbackCarriesBothWaysBetweenTwoBuses) {
  LcmTcpHub hub(0);  // a free port on 127.0.0.1
  ASSERT_GT(hub.port(), 0);
  EXPECT_EQ(hub.url().rfind("tcpq://127.0.0.1:", 0), 0u);
  LcmBus robot_bus(hub.url()), ctrl_bus(hub.url());
  LcmRobotEnd robot(robot_bus);
  LcmControllerEnd ctrl(ctrl_bus, LcmChannels{}, 1.0);
  // the subscriptions reach the hub asynchronously: retry until the first message crosses
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  const auto s1 = test::distinctState(42, 4.0f);
  const auto imu1 = test::distinctImu(42, 4.0f);
  ReceiveStatus st = ReceiveStatus::NothingYet;
  for (int i = 0; i < 200 && st != ReceiveStatus::New; ++i) {
    robot.publishState(s1, imu1);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    st = ctrl.receiveState(s, imu);
  }
  ASSERT_EQ(st, ReceiveStatus::New);
  test::expectSame(s, s1);
  test::expectSame(imu, imu1);

  const auto c1 = test::distinctCmd(43, 1.0f);
  hw::tron1::RobotCmd c;
  ctrl.publishCommand(c1);
  for (int i = 0; i < 200 && (st = robot.receiveCommand(c)) != ReceiveStatus::New; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(st, ReceiveStatus::New);
  test::expectSame(c, c1);
  EXPECT_EQ(hub.clients(), 2);
}

TEST(LcmLink, PublishPollAndTheHubDoNotAllocateOverTcpq) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  LcmTcpHub hub(0);
  LcmBus robot_bus(hub.url()), ctrl_bus(hub.url());
  LcmRobotEnd robot(robot_bus);
  LcmControllerEnd ctrl(ctrl_bus, LcmChannels{}, 1.0);
  hw::tron1::RobotState s;
  hw::tron1::ImuData imu;
  hw::tron1::RobotCmd c;
  // warm-up: subscriptions reach the hub, LCM's per-channel handler lists are built
  for (std::uint64_t i = 1; i < 200 && (ctrl.stats().received < 3 || robot.stats().received < 3);
       ++i) {
    robot.publishState(test::distinctState(i), test::distinctImu(i));
    ctrl.publishCommand(test::distinctCmd(i));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ctrl.receiveState(s, imu);
    robot.receiveCommand(c);
  }
  ASSERT_GE(ctrl.stats().received, 3);
  ASSERT_GE(robot.stats().received, 3);
  const auto st = test::distinctState(1000);
  const auto im = test::distinctImu(1000);
  const auto cm = test::distinctCmd(1000);
  // counts the whole process: this thread's publishes and polls, and the hub's forwarding
  std::size_t allocs = 0;
  for (int k = 0; k < 50; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    test::AllocationCounter a;
    robot.publishState(st, im);
    ctrl.publishCommand(cm);
    allocs += a.count();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    a.reset();
    ctrl.receiveState(s, imu);
    robot.receiveCommand(c);
    allocs += a.count();
  }
  EXPECT_EQ(allocs, 0u);
}

}  // namespace
}  // namespace pedi::transport
