// tron1_sim_realtime: the whole stack against the simulated Tron1 in wall-clock time, in two
// processes over LCM, as the controller would run against the robot (docs/realtime.md):
//
//   sim process          MuJoCo stepped in real time (WallClockRobot), SDK-shaped state + IMU
//                        published at 1 kHz, commands taken (zero-order hold); hosts the LCM
//                        TCP hub on 127.0.0.1
//   controller process   adapter + state estimator + locomotion controller + RealtimeRunner
//                        (estimator 1 kHz, WBC 800 Hz, NMPC on its own thread)
//
//   tron1_sim_realtime [--duration S] [--speed MPS] [--nmpc-rate HZ] [--rti] [--port P]
//                      [--role both|sim|controller] [--out DIR]
//
// --role both (default) forks: the child is the sim process, the parent the controller (--port 0
// picks a free port). With --role sim and --role controller the two run in separate terminals
// (start the sim first). The exit status is 0 when no WBC tick was on damping and the last
// command the simulator received was the damping command.
// --speed: forward speed commanded from 2 s to 2 s before the end (default 0: stand).
// Prints the loop rates, deadline misses and latency percentiles next to the paper's rates,
// and writes DIR/tron1_sim_realtime.csv and .png (controller side) and DIR/tron1_sim_truth.csv
// (the simulator's true torso).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/runtime/realtime_runner.hpp"
#include "pedi/runtime/shutdown_signal.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "pedi/sim/wall_clock_robot.hpp"
#include "pedi/transport/lcm_link.hpp"
#include "pedi/transport/lcm_tcp_hub.hpp"

namespace {

struct Options {
  double duration_s = 10.0, speed_mps = 0.0, nmpc_rate_hz = 100.0;
  bool rti = false;
  int port = 7700;
  std::string role = "both", out = "out";
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--duration" && has)
      o.duration_s = std::atof(argv[++i]);
    else if (a == "--speed" && has)
      o.speed_mps = std::atof(argv[++i]);
    else if (a == "--nmpc-rate" && has)
      o.nmpc_rate_hz = std::atof(argv[++i]);
    else if (a == "--rti")
      o.rti = true;
    else if (a == "--port" && has)
      o.port = std::atoi(argv[++i]);
    else if (a == "--role" && has)
      o.role = argv[++i];
    else if (a == "--out" && has)
      o.out = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: %s [--duration S] [--speed MPS] [--nmpc-rate HZ] [--rti] [--port P] "
                   "[--role both|sim|controller] [--out DIR]\n",
                   argv[0]);
      std::exit(2);
    }
  }
  if (!(o.duration_s > 0.0) || o.port < 0 || o.port > 65535 || (o.port == 0 && o.role != "both") ||
      !(o.nmpc_rate_hz > 0.0) || (o.role != "both" && o.role != "sim" && o.role != "controller")) {
    std::fprintf(
        stderr,
        "bad option value (duration > 0, port 1-65535 or 0 with --role both, nmpc rate > 0)\n");
    std::exit(2);
  }
  return o;
}

const pedi::LocomotionConfig kConfig = pedi::LocomotionConfig::tron1();

pedi::rbd::RobotModel loadRobot() {
  return pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
}
Eigen::VectorXd standing(const pedi::rbd::RobotModel& robot) {
  return pedi::sim::standingConfiguration(robot, kConfig.wbc.wheel_frames[0],
                                          kConfig.wbc.wheel_radius_m);
}

/// The sim process: hub, MuJoCo in real time behind an LCM robot end.
int runSim(const Options& o) {
  pedi::runtime::installShutdownHandlers();
  // forked: Ctrl-C stops the controller, which sends damping and then SIGTERMs this process
  if (o.role == "both") std::signal(SIGINT, SIG_IGN);
  // the hub's thread inherits this (real-time, any CPU): a starved hub delays every message
  const std::string hub_policy = pedi::runtime::applyToCurrentThread({74, -1}).message;
  pedi::transport::LcmTcpHub hub(static_cast<std::uint16_t>(o.port));
  pedi::transport::LcmBus bus(hub.url());
  pedi::transport::LcmRobotEnd link(bus, {}, 0.05);
  const pedi::rbd::RobotModel robot = loadRobot();
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot);
  sim.reset(standing(robot));
  const pedi::hw::tron1::JointMap map(robot);
  pedi::sim::WallClockRobotConfig rc;
  rc.policy = {75, 1};  // above the NMPC thread that shares CPU 1 on a two-core machine
  pedi::sim::WallClockRobot robot_sim(sim, map, link, rc);
  std::printf("[sim] hub %s (%s), MuJoCo at %.0f Hz physics, state at %.0f Hz\n", hub.url().c_str(),
              hub_policy.c_str(), 1.0 / sim.physicsDt(), rc.rate_hz);

  pedi::sim::CsvLog log(o.out + "/tron1_sim_truth.csv",
                        {"t_s", "height_m", "forward_speed_mps", "yaw_rate_radps"});
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  std::vector<double> row(4);
  double min_z = 1e9;
  long tick = 0;
  // runs until the controller process's SIGTERM (or Ctrl-C), at most duration + 10 s
  robot_sim.runFor(o.duration_s + 10.0, [&] {
    if (pedi::runtime::shutdownRequested()) robot_sim.stop();  // ends runFor after this tick
    if (++tick % 10) return;
    sim.trueState(q, v);
    const pedi::sim::TorsoMotion m = pedi::sim::torsoMotion(q, v);
    // while controlled: before the first command and after the damping one it falls
    const pedi::hw::tron1::RobotCmd& c = robot_sim.lastCommand();
    if (c.tau[1] != 0.0f || c.Kp[1] != 0.0f) min_z = std::min(min_z, q[2]);
    row = {sim.time(), q[2], m.forward_speed_mps, m.omega_W.z()};
    log.row(row);
  });
  log.flush();
  const pedi::hw::tron1::RobotCmd& last = robot_sim.lastCommand();
  bool damping = true;
  for (int i = 0; i < pedi::hw::tron1::kNumMotors; ++i)
    damping = damping && last.Kp[i] == 0.0f && last.tau[i] == 0.0f && last.Kd[i] > 0.0f;
  const pedi::runtime::PeriodicSchedule& s = robot_sim.schedule();
  char lowest[32] = "n/a (never controlled)";
  if (min_z < 1e9) std::snprintf(lowest, sizeof(lowest), "%.3f m", min_z);
  std::printf(
      "[sim] %.2f s simulated, %ld ticks, deadline misses %ld (%.2f %%), skipped %ld, commands "
      "%ld, hub forwarded %ld\n"
      "[sim] %s\n"
      "[sim] lowest torso height while controlled %s; last command %s (Kp 0, Kd %.1f)\n",
      sim.time(), s.ticks(), s.deadlineMisses(), 100.0 * s.missFraction(), s.skippedReleases(),
      robot_sim.commandsReceived(), hub.forwardedMessages(), robot_sim.policyMessage().c_str(),
      lowest, damping ? "is damping" : "is NOT damping", last.Kd[0]);
  return damping ? 0 : 1;
}

/// The controller process: adapter + estimator + controller + runner behind an LCM end.
/// `after_shutdown` runs once the damping command has been sent (ends the forked sim).
int runController(const Options& o, const std::function<void()>& after_shutdown = {}) {
  if (!pedi::transport::waitForTcpListener("127.0.0.1", static_cast<std::uint16_t>(o.port), 10.0)) {
    std::fprintf(stderr, "[ctrl] no LCM hub on 127.0.0.1:%d (start the sim first)\n", o.port);
    return 1;
  }
  pedi::transport::LcmBus bus("tcpq://127.0.0.1:" + std::to_string(o.port));
  pedi::transport::LcmControllerEnd link(bus, {}, 0.05);
  const pedi::rbd::RobotModel robot = loadRobot();
  pedi::LocomotionConfig cfg = kConfig;
  cfg.nmpc_rate_hz = o.nmpc_rate_hz;
  cfg.use_rti = o.rti;
  pedi::LocomotionController ctrl(robot, pedi::rbd::trbParamsFromUrdf(robot), cfg);
  pedi::StateEstimator est(robot);
  est.reset(standing(robot).head<3>());  // the sim starts the robot there, at rest
  const pedi::hw::tron1::JointMap map(robot);
  pedi::hw::tron1::SafetyConfig safety;
  safety.soft_start_s = 0.0;     // the simulated robot starts standing: hold it at once
  safety.max_stale_cycles = 40;  // 50 ms of late states before damping
  pedi::hw::tron1::SafetyGuard guard(robot, map, safety);
  pedi::runtime::RealtimeRunner runner(link, map, est, ctrl, guard);

  pedi::sim::CsvLog log(
      o.out + "/tron1_sim_realtime.csv",
      {"t_s", "height_est_m", "forward_speed_est_mps", "forward_speed_cmd_mps", "nmpc_solve_ms"});
  std::vector<double> row(5);
  runner.start();
  std::printf("[ctrl] %s\n", runner.policyMessage().c_str());
  std::printf("[ctrl] estimator %.0f Hz, WBC %.0f Hz, NMPC %.0f Hz (%s) over %s\n",
              runner.config().estimator_rate_hz, runner.config().wbc_rate_hz, cfg.nmpc_rate_hz,
              cfg.use_rti ? "RTI" : "full solves", bus.url().c_str());
  const double dt_log = 0.01;
  int next_progress = 1;
  bool completed = true;
  for (double t = 0.0; t < o.duration_s; t += dt_log) {
    const double ramp = std::clamp(std::min(t - 2.0, o.duration_s - 2.0 - t), 0.0, 1.0);
    pedi::LocomotionCommand cmd;
    cmd.forward_speed_mps = o.speed_mps * ramp;
    ctrl.setCommand(cmd);
    if (!runner.runFor(dt_log)) {
      completed = false;
      break;
    }
    const pedi::WbcState& x = runner.state();
    const pedi::sim::TorsoMotion m = pedi::sim::torsoMotion(x.q, x.v);
    row = {runner.time(), x.q[2], m.forward_speed_mps, cmd.forward_speed_mps,
           1e3 * ctrl.stats().last_nmpc_solve_time_s};
    log.row(row);
    if (t + dt_log >= next_progress) {
      std::printf("[ctrl] %4.1f s  height %.3f m  forward %.2f m/s  WBC misses %ld\n",
                  runner.time(), x.q[2], m.forward_speed_mps, runner.report().wbc.deadline_misses);
      std::fflush(stdout);
      ++next_progress;
    }
  }
  runner.shutdown();
  if (after_shutdown) after_shutdown();
  log.flush();
  if (!completed) std::printf("[ctrl] stopped by signal %d\n", pedi::runtime::shutdownSignal());
  runner.printReport(stdout);
  const pedi::runtime::RealtimeReport r = runner.report();
  std::printf(
      "[ctrl] rates: estimator %.0f Hz (paper 1000 Hz), WBC %.0f Hz (paper 800 Hz), NMPC %.0f Hz "
      "solved (paper 175 +- 11 Hz)\n",
      r.estimator.rate_hz, r.wbc.rate_hz, r.wall_s > 0 ? r.nmpc_solves / r.wall_s : 0.0);
  pedi::examples::plotCsv(log.path(), o.out + "/tron1_sim_realtime.png",
                          "height_est_m,forward_speed_est_mps,forward_speed_cmd_mps,nmpc_solve_ms");
  return r.damping_ticks == 0 ? 0 : 1;
}

}  // namespace

/// A TCP port on 127.0.0.1 that was free a moment ago (for --port 0).
static int freeLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(sa);
  const bool ok = fd >= 0 && bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len) == 0;
  if (fd >= 0) close(fd);
  return ok ? ntohs(sa.sin_port) : 7700;
}

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  if (o.port == 0) o.port = freeLoopbackPort();
  if (o.role == "sim") return runSim(o);
  if (o.role == "controller") return runController(o);
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) {
    std::perror("fork");
    return 1;
  }
  if (child == 0) {
    const int sim_rc = runSim(o);
    std::fflush(stdout);
    std::_Exit(sim_rc);
  }
  // after the damping command: the sim reports and exits
  const int rc = runController(o, [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the damping reaches it
    kill(child, SIGTERM);
  });
  int status = 0;
  waitpid(child, &status, 0);
  const int sim_rc = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  return rc != 0 ? rc : sim_rc;
}
