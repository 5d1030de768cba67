// A downstream project: builds against the installed package only (headers, library, the
// package config and the installed Tron1 model files) and runs the three layers a controller
// links: the TRB model, the NMPC and the whole-body controller.
#include <cstdio>

#include "pedi/model/trb_model.hpp"
#include "pedi/nmpc/nmpc.hpp"
#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"

namespace {

bool trbStep() {
  pedi::TrbModel model(pedi::TrbParams::tron1());
  const auto x = pedi::trbStandingState(model.params());
  const pedi::TrbModel::Input u = pedi::TrbModel::Input::Zero();
  const auto x_next = model.step(x, u, 0.01);
  std::printf("consumer: TRB torso height %.4f m -> %.4f m after one free-fall step\n", x(2),
              x_next(2));
  return x_next(2) < x(2);
}

bool nmpcSolve() {
  pedi::Nmpc nmpc(pedi::TrbParams::tron1());
  pedi::NmpcReference ref = nmpc.makeReference();
  const Eigen::VectorXd x0 = nmpc.stanceState();
  if (!nmpc.fillVelocityReference(x0, 0.5, 0.5, ref)) return false;
  const pedi::NmpcSolution& sol =
      nmpc.solve(x0, ref, pedi::ContactSchedule::ground(nmpc.horizon()));
  std::printf("consumer: NMPC %s in %d iterations\n", pedi::toString(sol.status),
              sol.stats.iterations);
  return sol.ok() && sol.status == pedi::NmpcStatus::Solved;
}

bool wbcSolve() {
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(PEDI_TRON1_URDF);
  const pedi::WbcConfig cfg = pedi::WbcConfig::tron1();
  pedi::Wbc wbc(robot, cfg);
  // Standing still at q = 0 with the wheels on the ground; the reference holds this pose.
  pedi::WbcState state{robot.neutralConfiguration(), Eigen::VectorXd::Zero(robot.nv())};
  state.q[2] = 0.9068;
  pedi::rbd::RobotData data(robot);
  pedi::rbd::update(robot, data, state.q, state.v);
  const pedi::rbd::Placement base =
      pedi::rbd::framePlacement(robot, data, robot.frameId(cfg.base_frame));
  pedi::WbcReference ref;
  ref.torso_position = base.act(cfg.torso_point_in_base);
  ref.torso_rotation = base.R;
  for (int i = 0; i < 2; ++i) {
    pedi::rbd::WheelContact wheel(robot, cfg.wheel_frames[i], cfg.wheel_radius_m);
    wheel.compute(robot, data, Eigen::Vector3d::UnitZ());
    ref.wheels[i].position = wheel.centre_W;
    ref.wheels[i].force = Eigen::Vector3d(0, 0, 0.5 * 9.81 * robot.totalMass());
  }
  const pedi::WbcCommand& cmd = wbc.solve(state, ref);
  std::printf("consumer: WBC %s, normal forces %.1f / %.1f N (weight %.1f N)\n",
              pedi::toString(cmd.status), cmd.force[0].z(), cmd.force[1].z(),
              9.81 * robot.totalMass());
  return cmd.status == pedi::WbcStatus::Solved && cmd.tau.allFinite();
}

}  // namespace

int main() {
  const bool trb = trbStep(), nmpc = nmpcSolve(), wbc = wbcSolve();
  return trb && nmpc && wbc ? 0 : 1;
}
