#pragma once
// The closed-loop tests' set-up: the Tron1 model, a MuJoCo scene with the robot standing, the
// locomotion controller and the runner that schedules it.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace pedi::test {

struct ClosedLoopRig {
  rbd::RobotModel robot = rbd::RobotModel::fromUrdfFile(sim::sceneFile("tron1.urdf"));
  TrbParams params = rbd::trbParamsFromUrdf(robot);
  LocomotionConfig cfg = LocomotionConfig::tron1();
  sim::MujocoSimConfig sim_cfg;
  sim::ClosedLoopConfig loop_cfg;
  std::unique_ptr<sim::MujocoSim> sim;
  std::unique_ptr<LocomotionController> ctrl;
  std::unique_ptr<sim::ClosedLoopRunner> loop;
  Eigen::VectorXd q, v;  ///< the true state after the last step
  /// The robot starts this much higher (standing on an object of this height), after
  /// place_objects (optional) has put the scene's free bodies where they start.
  double stand_height_m = 0.0;
  std::function<void(sim::MujocoSim&)> place_objects;

  /// The robot standing in `scene` (joints at 0, wheels on the ground), with base velocity v0
  /// (empty: at rest); cfg, sim_cfg and loop_cfg as set before the call.
  void start(const std::string& scene = "scene_flat.xml", const Eigen::VectorXd& v0 = {}) {
    sim = std::make_unique<sim::MujocoSim>(sim::sceneFile(scene), robot, sim_cfg);
    Eigen::VectorXd q0 =
        sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m);
    q0[2] += stand_height_m;
    if (place_objects) place_objects(*sim);
    sim->reset(q0, v0.size() ? v0 : Eigen::VectorXd::Zero(robot.nv()));
    ctrl = std::make_unique<LocomotionController>(robot, params, cfg);
    loop = std::make_unique<sim::ClosedLoopRunner>(*sim, *ctrl, loop_cfg);
    q.resize(robot.nq());
    v.resize(robot.nv());
    sim->trueState(q, v);
  }
  /// Runs for `seconds`; `each(t)` after every physics step, with q, v the true state.
  void run(double seconds, const std::function<void(double)>& each) {
    loop->run(seconds, [&] {
      sim->trueState(q, v);
      each(sim->time());
    });
  }
  double weight() const { return params.totalMass() * params.gravity_mps2; }
};

}  // namespace pedi::test
