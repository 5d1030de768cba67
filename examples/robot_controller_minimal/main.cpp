// robot_controller_minimal: the smallest complete controller process for Tron1 (the program of
// docs/integration.md): Tron1 adapter + state estimator + locomotion controller + real-time
// runner, talking to the robot through a transport's controller end. Here the end is LCM over
// TCP on 127.0.0.1, so it runs against the simulated robot of
//
//   tron1_sim_realtime --role sim          # terminal 1: MuJoCo in real time + the LCM hub
//   robot_controller_minimal [URDF]        # terminal 2: stands until Ctrl-C, then damps
//
// On your robot, replace LcmControllerEnd by your middleware's pedi::transport::ControllerEnd.
#include <cstdio>
#include <string>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/runtime/realtime_runner.hpp"
#include "pedi/transport/lcm_link.hpp"
#include "pedi/transport/lcm_tcp_hub.hpp"

int main(int argc, char** argv) {
  const std::string urdf =
      argc > 1 ? argv[1] : std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf";

  // 1. The robot model and the controllers (construction may throw; nothing after it does).
  const pedi::rbd::RobotModel robot = pedi::rbd::RobotModel::fromUrdfFile(urdf);
  pedi::LocomotionController controller(robot, pedi::rbd::trbParamsFromUrdf(robot),
                                        pedi::LocomotionConfig::tron1());
  pedi::StateEstimator estimator(robot);
  estimator.reset();  // odometry origin here; the height comes from the wheel contacts

  // 2. The Tron1 adapter: SDK motor order and signs, and the last safety stage.
  const pedi::hw::tron1::JointMap map(robot);
  pedi::hw::tron1::SafetyConfig safety;  // soft start 1 s, clamps, watchdog -> damping
  safety.max_stale_cycles = 40;          // 50 ms at 800 Hz without a new state -> damping
  pedi::hw::tron1::SafetyGuard guard(robot, map, safety);

  // 3. The transport: the controller's end of the robot link.
  if (!pedi::transport::waitForTcpListener("127.0.0.1", 7700, 10.0)) {
    std::fprintf(stderr, "no LCM hub on 127.0.0.1:7700 (run tron1_sim_realtime --role sim)\n");
    return 1;
  }
  pedi::transport::LcmBus bus("tcpq://127.0.0.1:7700");
  pedi::transport::LcmControllerEnd link(bus);

  // 4. The runner: estimator 1 kHz, WBC 800 Hz, NMPC on its own thread, until SIGINT/SIGTERM.
  pedi::runtime::RealtimeRunner runner(link, map, estimator, controller, guard);
  runner.start();
  std::printf("%s\n", runner.policyMessage().c_str());
  controller.setCommand(pedi::LocomotionCommand{});  // stand; set speeds here while running
  runner.runFor(0.0);
  runner.shutdown();  // damping (Kp 0, Kd 1) is the last command sent
  runner.printReport(stdout);
  return 0;
}
