// lateral_slide: the lateral-slide planner's push-and-pull plan (paper Sec. V-A, VI-B) and the
// same task in MuJoCo. Part 1 plans on the frontal model: the right wheel on the 1 kg object
// pushes it `--push` m away (slip), holds (stick), pulls it `--pull` m back (slip). Part 2 puts
// scene_desk.xml's object under the simulated robot's right wheel, stands 1.5 s with the TRBO-1D
// NMPC (object pose streamed at 250 Hz), plans the same task from the measured state and tracks
// it. The object observer (docs/estimation.md) runs alongside on the state estimator from the
// robot's sensors; with --observe-object the controllers run on the estimator and the object
// stream carries the observer's position instead of the truth.
//
//   lateral_slide [--out DIR] [--push M] [--pull M] [--quasi-newton] [--plan-only]
//                 [--observe-object]
//
// Prints the plan's solve and peak forces / hip-roll torques, the simulated object's travel
// against the commanded distances and the observer's error against the simulated truth; writes
// DIR/lateral_slide_{plan,sim}.csv and .png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/object_observer_errors.hpp"
#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/wheel_odometry.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"
#include "pedi/planner/plan_lifting.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace {

namespace fr = pedi::frontal;
constexpr double kObjectHalfHeight = 0.01;  // scene_desk.xml's object

void printPlan(const char* what, const pedi::LateralSlidePlan& plan) {
  double tau[2] = {0, 0}, push = 0.0;
  for (int k = 0; k < plan.numIntervals(); ++k) {
    for (int i = 0; i < 2; ++i) tau[i] = std::max(tau[i], std::abs(plan.hip_roll_torque_Nm(i, k)));
    push = std::max(push, std::abs(plan.u(fr::grf(plan.object_wheel), k)));
  }
  std::printf(
      "%s: %s, %d iterations, %.2f s, max violation %.1e; peak |lambda_y| on the object "
      "wheel %.1f N, peak |tau_abad| L %.1f R %.1f Nm (limit 80)\n",
      what, pedi::toString(plan.status), plan.iterations, plan.solve_time_s, plan.max_violation,
      push, tau[0], tau[1]);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/lateral_slide";
  double push = 0.10, pull = 0.10;
  bool quasi_newton = false, plan_only = false, observe_object = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--push" && i + 1 < argc)
      push = std::atof(argv[++i]);
    else if (a == "--pull" && i + 1 < argc)
      pull = std::atof(argv[++i]);
    else if (a == "--quasi-newton")
      quasi_newton = true;
    else if (a == "--plan-only")
      plan_only = true;
    else if (a == "--observe-object")
      observe_object = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--out DIR] [--push M] [--pull M] [--quasi-newton] [--plan-only] "
                   "[--observe-object]\n",
                   argv[0]);
      return 2;
    }
  }
  pedi::PlannerOptions popt;
  popt.exact_hessian = !quasi_newton;
  popt.max_iterations = 3000;

  // ---- part 1: the plan on Tron1's published parameters
  const pedi::LateralSlideProblem pr = pedi::LateralSlideProblem::pushAndPull(push, pull);
  std::printf("lateral_slide plan: push %.3f m, pull %.3f m, %d intervals over %.1f s, %s\n", push,
              pull, pr.numIntervals(), pr.duration(), quasi_newton ? "L-BFGS" : "exact Hessian");
  const pedi::LateralSlidePlan plan = pedi::LateralSlidePlanner(popt).plan(pr);
  printPlan("  plan", plan);
  if (!plan.ok()) {
    std::printf("  %s\nresult: FAILED\n", plan.message.c_str());
    return 1;
  }
  {
    pedi::sim::CsvLog log(
        out_dir + "/lateral_slide_plan.csv",
        {"t", "y_o", "y_w_r", "y_t", "lambda_y_r", "lambda_z_r", "tau_a_l", "tau_a_r", "slip"});
    const int ow = plan.object_wheel;
    for (int k = 0; k < plan.numIntervals(); ++k)
      log.row({plan.t[k], plan.x(fr::kObjectY, k), plan.x(fr::wheelY(ow), k),
               plan.x(fr::kTorsoY, k), plan.u(fr::grf(ow), k), plan.u(fr::grf(ow) + 1, k),
               plan.hip_roll_torque_Nm(0, k), plan.hip_roll_torque_Nm(1, k),
               plan.slip[k] ? 1.0 : 0.0});
    log.flush();
    pedi::examples::plotCsv(log.path(), out_dir + "/lateral_slide_plan.png",
                            "y_o,lambda_y_r,lambda_z_r,tau_a_l,tau_a_r,slip");
  }
  if (plan_only) {
    std::printf("result: planned\n");
    return 0;
  }

  // ---- part 2: MuJoCo, the object under the right wheel, away from the desk
  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  pedi::TrbParams params = pedi::rbd::trbParamsFromUrdf(robot);
  params.object_mass_kg = 1.0;
  params.wheel_on_object = {false, true};
  params.object_axis_W = Eigen::Vector3d::UnitY();
  pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
  cfg.nmpc.model = pedi::NmpcModel::Trbo1d;
  cfg.nmpc.limits.object_top_height = 2.0 * kObjectHalfHeight;
  cfg.initial_wheel_modes = {pedi::ContactMode::Ground, pedi::ContactMode::Object};
  pedi::sim::ClosedLoopConfig loop_cfg;
  loop_cfg.object_body = "object";
  pedi::sim::MujocoSimConfig sim_cfg;
  pedi::examples::observeDeskObject(params, observe_object, loop_cfg, sim_cfg);
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_desk.xml"), robot, sim_cfg);
  Eigen::VectorXd q0 =
      pedi::sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m);
  sim.reset(q0);
  Eigen::Vector3d object0 = sim.sitePosition("wheel_R_centre");
  object0.z() = kObjectHalfHeight;
  sim.setBodyPosition("object", object0);
  q0[2] += 2.0 * kObjectHalfHeight;  // the left wheel drops 2 cm onto the ground
  sim.reset(q0);
  pedi::LocomotionController ctrl(robot, params, cfg);
  pedi::sim::ClosedLoopRunner loop(sim, ctrl, loop_cfg);
  const int abad[2] = {robot.jointId("abad_L_Joint"), robot.jointId("abad_R_Joint")};
  pedi::sim::CsvLog log(out_dir + "/lateral_slide_sim.csv",
                        {"t", "y_o", "y_o_planned", "y_w_r", "base_z", "tau_a_l", "tau_a_r", "v_o",
                         "y_o_observed", "v_o_observed", "observer_status", "v_contact_r"});
  const pedi::ObjectObserver& observer = *loop.objectObserver();
  // What the observer measures, from the true state: the right wheel's contact point velocity.
  pedi::WheelOdometry odometry(robot, cfg.wbc.wheel_frames, cfg.wbc.wheel_radius_m);
  pedi::examples::ObjectObserverErrors errors;
  double se_creep = 0.0;
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  const double t_plan = 1.5, away = pr.awayDirection();
  pedi::LateralSlidePlan sim_plan;
  double y0 = 0.0, pushed = 0.0, min_z = 10.0, next_report = 1.0;
  long n = 0;
  std::printf("lateral_slide sim: standing %.1f s with the right wheel on the object\n", t_plan);
  loop.run(t_plan + pr.duration() + 1.0, [&] {
    const double t = sim.time();
    sim.trueState(q, v);
    const pedi::sim::BodyState object = sim.bodyState("object");
    const double y_o = object.position_W.y();
    const pedi::ObjectObserverOutput& o = observer.output();
    errors.add(o, y_o, object.velocity_W.y(), sim.physicsDt());
    odometry.compute(q, v);
    const double v_contact = (v.head<3>() - odometry.baseVelocity(1)).y();
    se_creep += std::pow(v_contact - object.velocity_W.y(), 2);
    if (!sim_plan.ok() && sim_plan.iterations == 0 && t >= t_plan) {
      pedi::NmpcTrajectory traj;
      pedi::LateralSlideProblem p = pr;
      p.params = params;
      sim_plan = pedi::planLateralSlideFrom(ctrl.lastTrbState(), p, t, traj, popt);
      printPlan("  plan from the measured state", sim_plan);
      if (!sim_plan.ok() || !ctrl.setTrajectory(traj)) {
        std::printf("  no trajectory: %s\n", sim_plan.message.c_str());
        sim_plan.iterations = -1;  // do not retry
      }
      y0 = y_o;
    }
    if (t >= t_plan) {
      pushed = std::max(pushed, away * (y_o - y0));
      min_z = std::min(min_z, q[2]);
    }
    if (++n % 10) return;  // 100 Hz
    double planned = y_o;
    if (sim_plan.ok()) {
      const int k = std::clamp(static_cast<int>(std::lround((t - t_plan) / 0.02)), 0,
                               sim_plan.numIntervals());
      planned = sim_plan.x(fr::kObjectY, k) - sim_plan.x(fr::kObjectY, 0) + y0;
    }
    const pedi::WbcCommand& c = loop.lastWbcCommand();
    log.row({t, y_o, t >= t_plan ? planned : y_o, sim.sitePosition("wheel_R_centre").y(), q[2],
             c.tau.size() ? c.tau[abad[0]] : 0.0, c.tau.size() ? c.tau[abad[1]] : 0.0,
             object.velocity_W.y(), o.position_m, o.velocity_mps, static_cast<double>(o.status),
             v_contact});
    if (t >= next_report && (next_report += 1.0) > 0.0)
      std::printf("  t = %4.1f s  object y %+.3f m  base z %.3f m\n", t, y_o, q[2]);
  });
  log.flush();
  pedi::examples::plotCsv(log.path(), out_dir + "/lateral_slide_sim.png",
                          "y_o,y_o_planned,y_o_observed,y_w_r,tau_a_l,tau_a_r,base_z");
  const double back = away * (sim.bodyState("object").position_W.y() - y0);
  const auto& st = ctrl.stats();
  std::printf("NMPC %ld solves (%ld failed), WBC %ld ticks (%ld failed)\n", st.nmpc_solves,
              st.nmpc_failures, st.wbc_ticks, st.wbc_failures);
  std::printf(
      "object pushed %.3f m away (commanded %.3f m), ends %+.3f m from its start "
      "(commanded %+.3f m); lowest base height %.3f m\n",
      pushed, push, back, push - pull, min_z);
  errors.print(observe_object ? "feeding the controllers" : "alongside, truth-fed run",
               observer.output());
  std::printf(
      "  what it measures, from the true state: the right wheel's contact point moves %.4f m/s "
      "RMS from the object\n",
      std::sqrt(se_creep / std::max(1L, errors.samples)));
  const bool ok = sim_plan.ok() && std::abs(pushed - push) <= 0.25 * push &&
                  std::abs(back - (push - pull)) <= 0.25 * std::max(push, pull) && min_z > 0.6;
  std::printf("result: %s\n", ok ? "SUCCESS (within 25 % of the commanded distances)" : "FAILED");
  return ok ? 0 : 1;
}
