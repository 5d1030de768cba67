// One state message (RobotState + ImuData) from the robot end to the controller end, taken as
// the latest: in process (triple buffer), over LCM memq:// (same lcm_t), and over LCM tcpq://
// through LcmTcpHub on 127.0.0.1 (publish, then poll until it has come back from the hub:
// the loopback round trip through a second thread, two TCP hops). No Ipopt baseline applies.
#include <benchmark/benchmark.h>

#include "common/bench_context.hpp"
#include "pedi/transport/in_process_link.hpp"
#if PEDI_HAVE_LCM
#include "pedi/transport/lcm_link.hpp"
#include "pedi/transport/lcm_tcp_hub.hpp"
#endif

namespace {

using pedi::transport::ReceiveStatus;

pedi::hw::tron1::RobotState state(std::uint64_t k) {
  pedi::hw::tron1::RobotState s;
  s.stamp = k;
  s.q.fill(0.1f);
  return s;
}

template <class RobotEnd, class ControllerEnd>
void roundTrip(benchmark::State& st, RobotEnd& robot, ControllerEnd& ctrl) {
  pedi::hw::tron1::RobotState out;
  pedi::hw::tron1::ImuData imu, out_imu;
  std::uint64_t k = 1;
  long polls = 0;
  for (auto _ : st) {
    robot.publishState(state(++k), imu);
    while (ctrl.receiveState(out, out_imu) != ReceiveStatus::New) ++polls;
    benchmark::DoNotOptimize(out);
  }
  st.counters["extra_polls"] =
      benchmark::Counter(static_cast<double>(polls), benchmark::Counter::kAvgIterations);
}

void BM_InProcessStateMessage(benchmark::State& st) {
  pedi::transport::InProcessLink link;
  roundTrip(st, link.robotEnd(), link.controllerEnd());
}
BENCHMARK(BM_InProcessStateMessage);

#if PEDI_HAVE_LCM
void BM_LcmMemqStateMessage(benchmark::State& st) {
  pedi::transport::LcmBus bus("memq://");
  pedi::transport::LcmRobotEnd robot(bus);
  pedi::transport::LcmControllerEnd ctrl(bus);
  roundTrip(st, robot, ctrl);
}
BENCHMARK(BM_LcmMemqStateMessage);

void BM_LcmTcpqStateMessageThroughTheHub(benchmark::State& st) {
  pedi::transport::LcmTcpHub hub(0);
  pedi::transport::LcmBus robot_bus(hub.url()), ctrl_bus(hub.url());
  pedi::transport::LcmRobotEnd robot(robot_bus);
  pedi::transport::LcmControllerEnd ctrl(ctrl_bus, {}, 1.0);
  pedi::hw::tron1::ImuData imu;
  for (int i = 0; i < 1000 && ctrl.stats().received == 0; ++i) {  // subscriptions reach the hub
    robot.publishState(state(1), imu);
    ctrl_bus.waitOne(5);
  }
  roundTrip(st, robot, ctrl);
}
BENCHMARK(BM_LcmTcpqStateMessageThroughTheHub);
#endif

}  // namespace

PEDI_BENCHMARK_MAIN();
