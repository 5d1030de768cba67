// stand_up: Tron1 powers on crouched on its wheels in MuJoCo and stands up, played through the
// hardware adapter's SDK-shaped messages as on the robot: sense -> RobotState + ImuData ->
// StateEstimator -> LocomotionController (StandUp's torso height offset) -> RobotCmd ->
// SafetyGuard (soft start) -> the simulator's drive law.
//
//   stand_up [--out DIR] [--hip RAD] [--knee RAD] [--soft-start S] [--rise S]
//
// Prints the crouch and final heights, the lowest point while the torques ramp in, the largest
// pitch and any safety trip; writes DIR/stand_up.csv and .png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/control/stand_up.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/hw/tron1/conversions.hpp"
#include "pedi/hw/tron1/safety_guard.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "pedi/sim/sdk_messages.hpp"

int main(int argc, char** argv) {
  std::string out_dir = "out/stand_up";
  double hip = 0.4, knee = 1.2, soft_start = 0.2;
  pedi::StandUpConfig up_cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--hip" && i + 1 < argc)
      hip = std::atof(argv[++i]);
    else if (a == "--knee" && i + 1 < argc)
      knee = std::atof(argv[++i]);
    else if (a == "--soft-start" && i + 1 < argc)
      soft_start = std::atof(argv[++i]);
    else if (a == "--rise" && i + 1 < argc)
      up_cfg.rise_s = std::atof(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: %s [--out DIR] [--hip RAD] [--knee RAD] [--soft-start S] [--rise S]\n",
                   argv[0]);
      return 2;
    }
  }
  namespace hw = pedi::hw::tron1;
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
  const std::string& wheel = cfg.wbc.wheel_frames[0];
  const double r_w = cfg.wbc.wheel_radius_m;
  pedi::sim::MujocoSimConfig sim_cfg;
  sim_cfg.noise = pedi::sim::SensorNoise::tron1();
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot, sim_cfg);
  const Eigen::VectorXd q_stand = pedi::sim::standingConfiguration(robot, wheel, r_w);
  const Eigen::VectorXd q_crouch = pedi::sim::crouchedConfiguration(robot, hip, knee, wheel, r_w);
  sim.reset(q_crouch);
  pedi::LocomotionController ctrl(robot, pedi::rbd::trbParamsFromUrdf(robot), cfg);
  pedi::StateEstimator est(robot);
  const hw::JointMap map(robot);
  hw::SafetyConfig safety;
  safety.soft_start_s = soft_start;
  hw::SafetyGuard guard(robot, map, safety);
  up_cfg.hold_s = std::max(up_cfg.hold_s, soft_start);  // hold through the soft start
  pedi::StandUp up(up_cfg);
  const double offset = pedi::crouchHeightOffset(robot, q_crouch, wheel);
  if (!up.start(0.0, offset))
    std::printf("crouch offset %.3f m outside [%.2f, 0]: clamped\n", offset, up_cfg.min_offset_m);
  std::printf(
      "stand_up: crouch hip %.2f, knee %.2f rad, base %.3f m (%.3f m below standing), "
      "soft start %.2f s, hold %.2f s, rise %.2f s\n",
      hip, knee, q_crouch[2], -offset, soft_start, up_cfg.hold_s, up_cfg.rise_s);

  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  sim.trueState(q, v);
  est.reset(q.head<3>(), v.head<3>());
  pedi::WbcState state{q, v};
  const std::uint64_t epoch = 1'700'000'000'000'000'000ull;
  hw::RobotState rs;
  hw::ImuData imu;
  hw::RobotCmd cmd;
  pedi::EstimatorInput in;
  pedi::sim::JointCommand jc = pedi::sim::JointCommand::zero(robot.numJoints());
  pedi::sim::CsvLog log(out_dir + "/stand_up.csv",
                        {"t", "base_z", "base_z_ref", "pitch", "soft_start_scale", "phase"});
  const double seconds = up_cfg.hold_s + up_cfg.rise_s + 1.5;
  const int ticks = static_cast<int>(std::lround(seconds * 1000.0));
  double min_z = 1e9, max_pitch = 0.0;
  long damping_ticks = 0;
  for (int k = 0; k < ticks; ++k) {
    pedi::sim::senseAsSdk(sim, map, epoch, rs, imu);
    hw::toEstimatorInput(map, rs, imu, epoch, in);
    for (int i = 0; i < 2; ++i) in.modes[i] = ctrl.wbcReference().wheels[i].mode;
    const pedi::EstimatorOutput& out = est.update(in);
    if (out.status == pedi::EstimatorStatus::Ok) state = out.state;
    const double t = in.time_s;
    pedi::LocomotionCommand c;
    c.torso_height_offset_m = up.heightOffset(t);
    ctrl.setCommand(c);
    if (k % 10 == 0) {  // NMPC at 100 Hz
      ctrl.solveNmpc(t, state);
      ctrl.activatePlan();
    }
    hw::toRobotCmd(map, ctrl.computeTorques(t, state).tau, rs.stamp, cmd);
    damping_ticks += guard.apply(rs, imu, cmd) == hw::SafetyStatus::Damping;
    pedi::sim::toJointCommand(map, cmd, jc);
    sim.setCommand(jc);
    for (int p = 0; p < 4; ++p) sim.step();  // physics at 4 kHz
    sim.trueState(q, v);
    const double pitch = pedi::sim::torsoMotion(q, v).rpy.y();
    min_z = std::min(min_z, q[2]);
    max_pitch = std::max(max_pitch, std::abs(pitch));
    if (k % 5 == 0)
      log.row({t, q[2], q_stand[2] + c.torso_height_offset_m, pitch, guard.softStartScale(),
               static_cast<double>(up.phase(t))});
    if (k % 1000 == 999)
      std::printf("  t %.1f s: base %.3f m, %s\n", t, q[2], pedi::toString(up.phase(t)));
  }
  log.flush();
  const bool stood = std::abs(q[2] - q_stand[2]) < 0.03 && damping_ticks == 0 && max_pitch < 0.5;
  std::printf(
      "\nbase height: crouch %.3f m, lowest %.3f m, end %.3f m (standing pose %.3f m); max |pitch| "
      "%.3f rad; damping ticks %ld%s; WBC failures %ld -> %s (the paper reports no stand-up "
      "figure)\n",
      q_crouch[2], min_z, q[2], q_stand[2], max_pitch, damping_ticks,
      guard.damping() ? (std::string(" (") + hw::toString(guard.tripCause()) + ")").c_str() : "",
      ctrl.stats().wbc_failures, stood ? "stood up" : "did NOT stand up");
  pedi::examples::plotCsv(log.path(), out_dir + "/stand_up.png",
                          "base_z,base_z_ref,pitch,soft_start_scale,phase");
  return stood ? 0 : 1;
}
