// wbc_standing: the whole-body controller alone (no NMPC) holds the simulated Tron1 in its
// standing pose in MuJoCo, at 800 Hz, for as long as it can. Shows the WBC's API on its own.
//
//   wbc_standing [--out DIR] [--seconds S]
//
// The WBC tracks a fixed torso pose and fixed wheel positions with the weight shared between
// the wheels. Tron1's COM sits ~2 cm ahead of its axles at the default pose and the WBC has no
// preview, so it cannot keep the wheeled pendulum balanced for long: the robot rolls forward
// and eventually falls. Balancing is the NMPC's job (examples velocity_tracking, stepping).
// Prints how long the robot stayed up and the torso's drift; writes DIR/wbc_standing.csv/.png.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/plot_csv.hpp"
#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "pedi/sim/mujoco_sim.hpp"
#include "pedi/wbc/wbc.hpp"

int main(int argc, char** argv) {
  std::string out_dir = "out/wbc_standing";
  double seconds = 10.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--seconds" && i + 1 < argc)
      seconds = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--out DIR] [--seconds S]\n", argv[0]);
      return 2;
    }
  }
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  const pedi::WbcConfig cfg = pedi::WbcConfig::tron1();
  pedi::Wbc wbc(robot, cfg);
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_flat.xml"), robot);
  sim.reset(pedi::sim::standingConfiguration(robot, cfg.wheel_frames[0], cfg.wheel_radius_m));

  // The reference: the initial torso pose and wheel centres, at rest, weight shared.
  pedi::WbcState s{Eigen::VectorXd(robot.nq()), Eigen::VectorXd(robot.nv())};
  sim.trueState(s.q, s.v);
  pedi::rbd::RobotData data(robot);
  pedi::rbd::forwardKinematics(robot, data, s.q, s.v);
  const pedi::rbd::Placement X =
      pedi::rbd::framePlacement(robot, data, robot.frameId(cfg.base_frame));
  pedi::WbcReference ref;
  ref.torso_position = X.act(cfg.torso_point_in_base);
  ref.torso_rotation = X.R;
  for (int i = 0; i < 2; ++i) {
    pedi::WbcWheelReference& w = ref.wheels[static_cast<std::size_t>(i)];
    w.position = pedi::rbd::framePlacement(robot, data, robot.frameId(cfg.wheel_frames[i])).p;
    w.force = Eigen::Vector3d(0.0, 0.0, 0.5 * robot.totalMass() * 9.81);
  }

  pedi::sim::CsvLog log(out_dir + "/wbc_standing.csv",
                        {"t", "torso_x", "torso_z", "pitch", "v_fwd", "qp_iterations", "tau_max"});
  pedi::sim::JointCommand cmd = pedi::sim::JointCommand::zero(sim.numJoints());
  const int wbc_every = static_cast<int>(std::lround(1.0 / (800.0 * sim.physicsDt())));
  long n = 0, not_ok = 0, ticks = 0;
  double t_fall = -1.0, max_iters = 0;
  const double z0 = ref.torso_position.z();
  while (sim.time() < seconds && t_fall < 0.0) {
    if (n % wbc_every == 0) {
      sim.trueState(s.q, s.v);
      const pedi::WbcCommand& c = wbc.solve(s, ref);
      ++ticks;
      not_ok += c.status != pedi::WbcStatus::Solved;
      max_iters = std::max(max_iters, double(c.qp_iterations));
      cmd.tau_ff = c.tau;
      sim.setCommand(cmd);
      if (ticks % 8 == 0) {
        pedi::rbd::forwardKinematics(robot, data, s.q, s.v);
        const pedi::rbd::Placement Xb =
            pedi::rbd::framePlacement(robot, data, robot.frameId(cfg.base_frame));
        const Eigen::Vector3d p = Xb.act(cfg.torso_point_in_base);
        const pedi::sim::TorsoMotion m = pedi::sim::torsoMotion(s.q, s.v);
        log.row({sim.time(), p.x() - ref.torso_position.x(), p.z(), m.rpy.y(), m.forward_speed_mps,
                 double(c.qp_iterations), c.tau.cwiseAbs().maxCoeff()});
        if (z0 - p.z() > 0.15 || std::abs(m.rpy.y()) > 0.6) t_fall = sim.time();
      }
    }
    sim.step();
    ++n;
  }
  sim.trueState(s.q, s.v);
  std::printf(
      "wbc_standing: WBC alone at 800 Hz, %ld ticks, %ld not Ok, at most %.0f QP iterations\n",
      ticks, not_ok, max_iters);
  if (t_fall >= 0.0)
    std::printf(
        "  the robot stayed up for %.2f s, then fell (no NMPC: nothing plans the balance)\n",
        t_fall);
  else
    std::printf("  the robot stayed up for the whole %.1f s\n", seconds);
  std::printf("  torso drift before the fall: %.3f m\n", s.q[0] - X.p.x());
  log.flush();
  pedi::examples::plotCsv(log.path(), out_dir + "/wbc_standing.png",
                          "torso_x,torso_z,pitch,v_fwd,tau_max");
  std::printf("CSV log: %s\n", log.path().c_str());
  return 0;
}
