// under_desk_retrieval: the simulated Tron1 retrieves the 1 kg object from under the desk of
// scene_desk.xml (paper Sec. VI-B, Fig. 3). The robot stands beside the desk, whose top blocks
// its torso; its right wheel steps sideways onto the object, the lateral-slide planner plans the
// pull from the measured state, the TRBO-1D NMPC tracks it with the object's pose streamed at
// 250 Hz, and the wheel steps back off the object onto the ground. The object observer runs
// alongside; with --observe-object the controllers run on the estimator and the object stream
// carries the observer's position (docs/estimation.md).
//
//   under_desk_retrieval [--out DIR] [--step M] [--pull M] [--no-film] [--observe-object]
//
// Prints progress, the outcome, the retrieved distance, the hip-roll (abad) torques of both
// legs per phase and the observer's error against the simulated object; writes
// DIR/under_desk_retrieval.csv, .png (object and wheel positions, both hip-roll torques, as Fig.
// 3c) and DIR/under_desk_filmstrip.png (front view).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/object_observer_errors.hpp"
#include "common/plot_csv.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"
#include "pedi/planner/plan_lifting.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "pedi/sim/offscreen_renderer.hpp"

namespace {

constexpr double kDeskEdgeY = 0.6;          // scene_desk.xml: the top spans |y| <= 0.6 m
constexpr double kObjectHalfWidth = 0.125;  // the 0.25 x 0.25 x 0.02 m object
constexpr double kObjectHalfHeight = 0.01;
constexpr double kWheelHalfWidth = 0.025;  // tron1.xml wheel cylinder

// The timeline [s].
constexpr double kLiftOut = 2.5, kSwing = 0.3, kPlanAt = 5.0, kReseatAt = 7.0, kLiftBack = 8.0,
                 kEnd = 11.0;

struct PeakTorque {
  double left = 0.0, right = 0.0;
  void add(double l, double r) {
    left = std::max(left, std::abs(l));
    right = std::max(right, std::abs(r));
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "out/under_desk_retrieval";
  double step = 0.15, pull = 0.15;  // [m]: the right wheel's step out, the pull towards the robot
  bool film = true, observe_object = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--step" && i + 1 < argc)
      step = std::atof(argv[++i]);
    else if (a == "--pull" && i + 1 < argc)
      pull = std::atof(argv[++i]);
    else if (a == "--no-film")
      film = false;
    else if (a == "--observe-object")
      observe_object = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--out DIR] [--step M] [--pull M] [--no-film] [--observe-object]\n",
                   argv[0]);
      return 2;
    }
  }
  if (!(step > 0.0 && step < 0.4) || !(pull > 0.0 && pull < 0.4)) {
    std::fprintf(stderr, "under_desk_retrieval: --step and --pull must be in (0, 0.4) m\n");
    return 2;
  }

  const auto robot = pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  pedi::TrbParams params = pedi::rbd::trbParamsFromUrdf(robot);
  params.object_mass_kg = 1.0;  // paper Table I
  params.wheel_on_object = {false, true};
  params.object_axis_W = Eigen::Vector3d::UnitY();
  pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
  cfg.nmpc.model = pedi::NmpcModel::Trbo1d;
  cfg.nmpc.limits.object_top_height = 2.0 * kObjectHalfHeight;
  pedi::sim::ClosedLoopConfig loop_cfg;
  loop_cfg.object_body = "object";
  pedi::sim::MujocoSimConfig sim_cfg;
  pedi::examples::observeDeskObject(params, observe_object, loop_cfg, sim_cfg);

  // Beside the desk, between its legs, heading +x: the right side faces the desk. After the step
  // the torso moves half the step towards the desk and must stay clear of its edge.
  pedi::sim::MujocoSim sim(pedi::sim::sceneFile("scene_desk.xml"), robot, sim_cfg);
  Eigen::VectorXd q0 =
      pedi::sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m);
  q0[0] = 1.1;
  q0[1] = kDeskEdgeY + 0.13 + 0.5 * step + 0.03;  // torso box half-width 0.13 m, 3 cm clear
  sim.reset(q0);
  const Eigen::Vector3d wheel_R0 = sim.sitePosition("wheel_R_centre");
  // The object's centre under the commanded landing point.
  const double landing_y = wheel_R0.y() - step;
  const Eigen::Vector3d object0(wheel_R0.x(), landing_y, kObjectHalfHeight);
  sim.setBodyPosition("object", object0);
  sim.reset(q0);
  std::printf(
      "under_desk_retrieval: robot at y = %.3f m, object centre at y = %.3f m (desk edge "
      "%.2f m, object %.0f%% under it), step %.2f m, pull %.2f m\n",
      q0[1], object0.y(), kDeskEdgeY,
      100.0 * std::clamp((kDeskEdgeY - (object0.y() - kObjectHalfWidth)) / (2.0 * kObjectHalfWidth),
                         0.0, 1.0),
      step, pull);

  pedi::LocomotionController ctrl(robot, params, cfg);
  pedi::sim::ClosedLoopRunner loop(sim, ctrl, loop_cfg);
  const int abad[2] = {robot.jointId("abad_L_Joint"), robot.jointId("abad_R_Joint")};

  pedi::sim::OffscreenRenderer renderer(sim.model(), 320, 240);
  film = film && renderer.available();
  pedi::sim::RenderCamera camera;
  camera.azimuth = 180.0;  // front view (looking along -x), as Fig. 3b
  camera.distance = 2.0;
  camera.elevation = -10.0;
  const std::vector<double> frame_t = {2.0, 2.65, 4.0, 5.8, 6.8, 8.15, 10.5};
  std::vector<pedi::sim::RgbImage> frames;

  pedi::sim::CsvLog log(out_dir + "/under_desk_retrieval.csv",
                        {"t", "y_o", "y_w_r", "y_w_l", "base_z", "tau_a_l", "tau_a_r", "stepping",
                         "sliding", "v_o", "y_o_observed", "v_o_observed", "observer_status"});
  const pedi::ObjectObserver& observer = *loop.objectObserver();
  pedi::examples::ObjectObserverErrors errors;
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  pedi::LocomotionCommand cmd;
  cmd.step.wheel = 1;
  cmd.step.lift_time_s = kLiftOut;
  cmd.step.touchdown_time_s = kLiftOut + kSwing;
  cmd.step.lateral_offset_m = -step;
  cmd.step.landing_mode = pedi::ContactMode::Object;
  ctrl.setCommand(cmd);

  pedi::LateralSlidePlan plan;
  double slide_end = 0.0, min_base_z = 10.0, y_o_before_pull = object0.y();
  bool planned = false, reseated = false, back_set = false, fell = false;
  PeakTorque stand, stepping, sliding;
  long n = 0;
  double next_report = 1.0;
  size_t next_frame = 0;

  auto phase = [&](double t) -> int {  // 0 stand, 1 stepping, 2 sliding
    const bool stepping_now = (t >= kLiftOut - 1.5 && t < kLiftOut + kSwing + 1.5) ||
                              (t >= kLiftBack - 1.5 && t < kLiftBack + kSwing + 1.5);
    if (planned && t >= kPlanAt && t < slide_end) return 2;
    return stepping_now ? 1 : 0;
  };

  loop.run(kEnd, [&] {
    const double t = sim.time();
    sim.trueState(q, v);
    const pedi::sim::BodyState object = sim.bodyState("object");
    const pedi::ObjectObserverOutput& o = observer.output();
    errors.add(o, object.position_W.y(), object.velocity_W.y(), sim.physicsDt());
    min_base_z = std::min(min_base_z, q[2]);
    if (q[2] < 0.5 && !fell) {
      fell = true;
      std::printf("  FELL at t = %.2f s\n", t);
    }
    if (!planned && t >= kPlanAt) {
      // Plan the pull from the measured state (at rest), lift it, hand it over.
      planned = true;
      pedi::LateralSlideProblem pr = pedi::LateralSlideProblem::pushAndPull(0.0, pull, 0.8, 0.02);
      pr.params = params;
      pedi::NmpcTrajectory traj;
      plan = pedi::planLateralSlideFrom(ctrl.lastTrbState(), pr, t, traj);
      std::printf("  t = %.2f s: pull planned: %s (%d iterations, %.2f s), %s\n", t,
                  pedi::toString(plan.status), plan.iterations, plan.solve_time_s,
                  plan.message.c_str());
      if (plan.ok() && ctrl.setTrajectory(traj)) slide_end = t + pr.duration();
      y_o_before_pull = sim.bodyState("object").position_W.y();
    }
    if (!reseated && t >= kReseatAt) {
      // Back to the velocity command: the wheel now stands where the pull took it.
      reseated = true;
      ctrl.clearTrajectory();
      const Eigen::VectorXd& x = ctrl.lastTrbState();
      const double track = x[pedi::trb::wheelPos(0) + 1] - x[pedi::trb::wheelPos(1) + 1];
      const double track0 =
          params.wheel_centre_stance_B[0].y() - params.wheel_centre_stance_B[1].y();
      cmd.step.lift_time_s = cmd.step.touchdown_time_s = t;  // already landed there
      cmd.step.lateral_offset_m = track0 - track;
      ctrl.setCommand(cmd);
    }
    if (!back_set && t >= kReseatAt + 0.5) {
      // Step off inwards, next to the object's edge nearer to the robot.
      back_set = true;
      const double edge = sim.bodyState("object").position_W.y() + kObjectHalfWidth;
      const double wheel_y = sim.sitePosition("wheel_R_centre").y();
      const double target = edge + kWheelHalfWidth + 0.025;
      cmd.step.lift_time_s = kLiftBack;
      cmd.step.touchdown_time_s = kLiftBack + kSwing;
      cmd.step.lateral_offset_m += target - wheel_y;
      cmd.step.landing_mode = pedi::ContactMode::Ground;
      ctrl.setCommand(cmd);
      std::printf("  t = %.2f s: stepping back %+.3f m onto the ground\n", t, target - wheel_y);
    }
    if (film && next_frame < frame_t.size() && t >= frame_t[next_frame]) {
      camera.lookat = {q[0], q[1] - 0.15, 0.35};
      char label[32];
      std::snprintf(label, sizeof label, "t = %.2f s", t);
      frames.push_back(renderer.render(sim.model(), sim.data(), camera, label));
      ++next_frame;
    }
    if (++n % 10) return;  // 100 Hz
    const pedi::WbcCommand& c = loop.lastWbcCommand();
    const double tl = c.tau.size() ? c.tau[abad[0]] : 0.0, tr = c.tau.size() ? c.tau[abad[1]] : 0.0;
    const int ph = phase(t);
    (ph == 0 ? stand : ph == 1 ? stepping : sliding).add(tl, tr);
    log.row({t, object.position_W.y(), sim.sitePosition("wheel_R_centre").y(),
             sim.sitePosition("wheel_L_centre").y(), q[2], tl, tr, ph == 1 ? 1.0 : 0.0,
             ph == 2 ? 1.0 : 0.0, object.velocity_W.y(), o.position_m, o.velocity_mps,
             static_cast<double>(o.status)});
    if (t >= next_report) {
      next_report += 1.0;
      std::printf(
          "  t = %4.1f s  base z %.3f m  object y %.3f m  right wheel y %.3f m  "
          "tau_abad L %+6.1f R %+6.1f Nm\n",
          t, q[2], sim.bodyState("object").position_W.y(), sim.sitePosition("wheel_R_centre").y(),
          tl, tr);
    }
  });
  log.flush();

  const auto& st = ctrl.stats();
  const double y_o = sim.bodyState("object").position_W.y();
  const double retrieved = y_o - object0.y();  // towards the robot (+y)
  const double out_of_desk = (y_o + kObjectHalfWidth) - kDeskEdgeY;
  const double load_r = sim.normalContactForce("wheel_R_collision");
  const double load_l = sim.normalContactForce("wheel_L_collision");
  const double weight = params.totalMass() * params.gravity_mps2;
  const bool back_on_two = std::min(load_r, load_l) > 0.25 * weight;
  const bool ok = plan.ok() && !fell && retrieved >= 0.8 * pull && out_of_desk > 0.0 && back_on_two;
  std::printf("NMPC %ld solves (%ld failed), WBC %ld ticks (%ld failed)\n", st.nmpc_solves,
              st.nmpc_failures, st.wbc_ticks, st.wbc_failures);
  std::printf(
      "retrieved: %.3f m towards the robot (commanded pull %.3f m; %.3f m during the "
      "pull), %.3f m of the object out from under the desk; lowest base height %.3f m; "
      "right wheel back on the ground: %s (loads L %.0f N, R %.0f N)\n",
      retrieved, pull, y_o - y_o_before_pull, out_of_desk, min_base_z, back_on_two ? "yes" : "NO",
      load_l, load_r);
  double plan_peak[2] = {0.0, 0.0};
  for (int k = 0; k < plan.numIntervals(); ++k)
    for (int i = 0; i < 2; ++i)
      plan_peak[i] = std::max(plan_peak[i], std::abs(plan.hip_roll_torque_Nm(i, k)));
  std::printf(
      "hip-roll (abad) torque, peak |tau| [Nm]   left   right   (paper: Fig. 3c, curves "
      "only, no value in the text; limit 80 Nm)\n");
  std::printf("  standing                         %6.1f  %6.1f\n", stand.left, stand.right);
  std::printf("  stepping (support shift, swing)  %6.1f  %6.1f\n", stepping.left, stepping.right);
  std::printf("  sliding (pull)                   %6.1f  %6.1f\n", sliding.left, sliding.right);
  std::printf("  sliding, planned (frontal model) %6.1f  %6.1f\n", plan_peak[0], plan_peak[1]);
  pedi::examples::plotCsv(log.path(), out_dir + "/under_desk_retrieval.png",
                          "y_o,y_o_observed,y_w_r,tau_a_l,tau_a_r,base_z");
  if (film) {
    const std::string png = out_dir + "/under_desk_filmstrip.png";
    if (pedi::sim::writeFilmstrip(png, frames)) std::printf("filmstrip: %s\n", png.c_str());
  } else {
    std::printf("filmstrip skipped%s\n", renderer.available() ? "" : " (no off-screen rendering)");
  }
  errors.print(observe_object ? "feeding the controllers" : "alongside, truth-fed run",
               observer.output());
  std::printf("result: %s\n", ok ? "SUCCESS, the object was retrieved" : "FAILED");
  return ok ? 0 : 1;
}
