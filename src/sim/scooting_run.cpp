#include "pedi/sim/scooting_run.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "pedi/model/trb_index.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"

namespace pedi::sim {

namespace {

constexpr const char* kBoard = "object";
constexpr const char* kWheelGeoms[2] = {"wheel_L_collision", "wheel_R_collision"};
constexpr double kSlidingSpeed = 0.02;     // |v_o| above this counts as sliding [m/s]
constexpr double kWheelHalfWidth = 0.025;  // tron1.xml wheel cylinders

/// Interval of `tr` that holds t (clamped), and the interpolation weight within it.
int intervalAt(const NmpcTrajectory& tr, double t, double* alpha) {
  const int K = tr.numIntervals();
  const auto it = std::upper_bound(tr.t.begin(), tr.t.end(), t);
  const int k = std::clamp(static_cast<int>(it - tr.t.begin()) - 1, 0, K - 1);
  *alpha = std::clamp((t - tr.t[k]) / (tr.t[k + 1] - tr.t[k]), 0.0, 1.0);
  return k;
}

}  // namespace

ScootingRun::ScootingRun(const rbd::RobotModel& robot, const ScootingRunConfig& config)
    : cfg_(config), planner_(config.planner) {
  if (cfg_.cycles < 1) throw std::invalid_argument("ScootingRun: cycles must be >= 1");
  if (!(cfg_.board_mass_kg > 0.0) || !std::isfinite(cfg_.board_mass_kg))
    throw std::invalid_argument("ScootingRun: board_mass_kg must be positive");
  if (!(cfg_.settle_s >= 0.1) || !(cfg_.tail_s >= 0.0) || !(cfg_.sample_rate_hz > 0.0))
    throw std::invalid_argument("ScootingRun: settle_s >= 0.1, tail_s >= 0, sample rate > 0");
  params_ = rbd::trbParamsFromUrdf(robot);
  params_.object_mass_kg = cfg_.board_mass_kg;
  params_.wheel_on_object = {true, true};
  params_.object_axis_W = Eigen::Vector3d::UnitX();

  sim_ = std::make_unique<MujocoSim>(sceneFile(cfg_.scene), robot);
  const int board_geom = mj_name2id(sim_->model(), mjOBJ_GEOM, kBoard);
  if (board_geom < 0 || sim_->model()->geom_type[board_geom] != mjGEOM_BOX)
    throw std::invalid_argument("ScootingRun: the scene has no box geom '" + std::string(kBoard) +
                                "'");
  const double board_height = 2.0 * sim_->model()->geom_size[3 * board_geom + 2];
  LocomotionConfig c = cfg_.controller;
  c.nmpc.model = NmpcModel::Trbo1d;
  c.nmpc.limits.object_top_height = board_height;
  c.nmpc.limits.mu_wheel_object = cfg_.cycle.limits.mu_wheel_object;
  c.nmpc.limits.mu_object_ground = cfg_.cycle.limits.mu_object_ground;
  c.initial_wheel_modes = {ContactMode::Object, ContactMode::Object};

  {
    // The board's mass (inertia scaled with it) and the derived constants.
    mjModel* m = sim_->model();
    const int b = mj_name2id(m, mjOBJ_BODY, kBoard);
    const double scale = cfg_.board_mass_kg / m->body_mass[b];
    m->body_mass[b] = cfg_.board_mass_kg;
    for (int a = 0; a < 3; ++a) m->body_inertia[3 * b + a] *= scale;
    mj_setConst(m, sim_->data());
  }
  Eigen::VectorXd q0 = standingConfiguration(robot, c.wbc.wheel_frames[0], c.wbc.wheel_radius_m);
  q0[2] += board_height;
  sim_->reset(q0);
  // The board under both wheels, centred on their midpoint.
  const Eigen::Vector3d mid =
      0.5 * (sim_->sitePosition("wheel_L_centre") + sim_->sitePosition("wheel_R_centre"));
  sim_->setBodyPosition(kBoard, Eigen::Vector3d(mid.x(), mid.y(), 0.5 * board_height));
  sim_->reset(q0);

  ClosedLoopConfig lc = cfg_.loop;
  lc.object_body = kBoard;
  lc.object_position_noise_std_m = cfg_.object_position_noise_std_m;
  ctrl_ = std::make_unique<LocomotionController>(robot, params_, c);
  loop_ = std::make_unique<ClosedLoopRunner>(*sim_, *ctrl_, lc);

  // Settle; the static normal force over the second half.
  double lz = 0.0;
  long n = 0;
  const double t_half = sim_->time() + 0.5 * cfg_.settle_s;
  loop_->run(cfg_.settle_s, [&] {
    if (sim_->time() < t_half) return;
    for (const char* w : kWheelGeoms) lz += sim_->contactForce(w, kBoard).z();
    ++n;
  });
  lambda_z_static_ = n > 0 ? lz / n : 0.0;

  // Plan from the measured state: the sagittal plane through the torso along x.
  const Eigen::VectorXd& x0 = ctrl_->lastTrbState();
  frame_.origin_W = Eigen::Vector3d(0.0, x0[trb::kTorsoPos + 1], 0.0);
  frame_.yaw_rad = 0.0;
  ScootingProblem cycle = cfg_.cycle;
  cycle.params = params_;
  cycle.x_init = sagittalStateOf(x0, frame_);
  cycle.x_init.tail<sagittal::kNq>().setZero();
  cfg_.cycle = cycle;
  cycle_duration_s_ = cycle.duration();
  cycles_ = planScootingCycles(planner_, cycle, cfg_.cycles);
  result_.cycles = cfg_.cycles;
  if (!cycles_.plan.ok()) return;
  t_plan_ = sim_->time() + 0.05;
  s_o0_ = params_.object_axis_W.dot(sim_->bodyState(kBoard).position_W);
  const std::string why = liftScootingPlan(cycles_.plan, cycles_.problem, frame_, NmpcModel::Trbo1d,
                                           t_plan_, trajectory_);
  if (!why.empty() || !ctrl_->setTrajectory(trajectory_)) {
    cycles_.plan.status = PlannerStatus::InvalidInput;
    cycles_.plan.message = why.empty() ? "the controller refused the lifted plan" : why;
    return;
  }
  result_.planned_displacement_m = cycles_.displacement_m;
  result_.planned_total_m = cycles_.plan.displacement_m;
}

ScootingRun::~ScootingRun() = default;

void ScootingRun::sample(ScootingSample& s) const {
  s.t_s = sim_->time();
  s.lambda_measured_N.setZero();
  for (const char* w : kWheelGeoms) s.lambda_measured_N += sim_->contactForce(w, kBoard);
  s.lambda_nmpc_N = ctrl_->wbcReference().wheels[0].force + ctrl_->wbcReference().wheels[1].force;
  const BodyState b = sim_->bodyState(kBoard);
  const Eigen::Vector3d& e = params_.object_axis_W;
  s.x_o_measured_m = e.dot(b.position_W) - s_o0_;
  s.v_o_measured_mps = e.dot(b.velocity_W);
  const TorsoMotion tm = torsoMotion(loop_->state().q, loop_->state().v);
  s.torso_height_m = tm.position_W.z();
  s.torso_pitch_rad = tm.rpy.y();
  s.torso_speed_mps = tm.forward_speed_mps;
  s.planned_slip = false;
  s.lambda_planned_N.setConstant(NAN);
  s.x_o_planned_m = NAN;
  s.cycle = 0;
  if (trajectory_.empty()) return;
  double a = 0.0;
  const int k = intervalAt(trajectory_, s.t_s, &a);
  const bool inside = s.t_s >= trajectory_.startTime() && s.t_s < trajectory_.endTime();
  const Eigen::VectorXd& u = trajectory_.u[k];
  if (!inside) return;
  s.planned_slip = trajectory_.modes[k].object == ObjectMode::Slip;
  s.lambda_planned_N = u.segment<3>(trb::grf(0)) + u.segment<3>(trb::grf(1));
  const double so = (1.0 - a) * trajectory_.x[k][trbo1d::kObjectPos] +
                    a * trajectory_.x[k + 1][trbo1d::kObjectPos];
  s.x_o_planned_m = so - s_o0_;
  if (s.t_s >= t_plan_)
    s.cycle = std::min(cfg_.cycles + 1,
                       1 + static_cast<int>(std::floor((s.t_s - t_plan_) / cycle_duration_s_)));
}

bool ScootingRun::replan(int next_cycle) {
  // One cycle from the measured state (at rest to the planner), warm-started from that cycle
  // of the first plan; it replaces the trajectory from now on.
  ScootingProblem c = cfg_.cycle;
  const Eigen::VectorXd& x0 = ctrl_->lastTrbState();
  c.x_init = sagittalStateOf(x0, frame_);
  c.x_init.tail<sagittal::kNq>().setZero();
  const int n = c.numIntervals();
  ScootingPlan warm;
  warm.status = PlannerStatus::Solved;
  const int k0 = (next_cycle - 1) * n;
  warm.t = cycles_.plan.t.segment(k0, n + 1).array() - cycles_.plan.t[k0];
  warm.x = cycles_.plan.x.middleCols(k0, n + 1);
  warm.u = cycles_.plan.u.middleCols(k0, n);
  const auto t0 = std::chrono::steady_clock::now();
  const ScootingPlan p = planner_.plan(c, &warm);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++result_.replans;
  result_.replan_time_max_s = std::max(result_.replan_time_max_s, dt);
  if (!p.ok()) {
    ++result_.replan_failures;
    return false;
  }
  NmpcTrajectory tr;
  if (!liftScootingPlan(p, c, frame_, NmpcModel::Trbo1d, sim_->time(), tr).empty() ||
      !ctrl_->setTrajectory(tr)) {
    ++result_.replan_failures;
    return false;
  }
  // Keep the sampled reference in step with what the controller tracks.
  trajectory_ = tr;
  return true;
}

const ScootingResult& ScootingRun::run(
    const std::function<void(const ScootingSample&)>& each,
    const std::function<void(int, const ScootingResult&)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double t_start = sim_->time();
  const bool planned = cycles_.plan.ok() && !trajectory_.empty();
  const double t_end =
      planned ? t_plan_ + cfg_.cycles * cycle_duration_s_ + cfg_.tail_s : t_start + cfg_.tail_s;
  const Eigen::Vector3d& e = params_.object_axis_W;
  double next_sample = t_start, next_boundary = t_plan_;
  int boundary = 0;  // cycle boundaries passed (0: before the plan)
  double s_cycle0 = 0.0;
  ScootingSample s;
  double f_sum = 0.0, lz_brake = 0.0, lz_accel = 0.0;
  long n_brake = 0, n_accel = 0, slide_brake = 0, slide_accel = 0;
  result_.displacement_m.clear();
  result_.total_displacement_m = 0.0;
  const mjModel* m = sim_->model();
  const int board_geom = mj_name2id(m, mjOBJ_GEOM, kBoard);
  const double half_x = m->geom_size[3 * board_geom], half_y = m->geom_size[3 * board_geom + 1];
  result_.wheel_edge_margin_min_m = 1e9;
  loop_->run(t_end - t_start, [&] {
    const double t = sim_->time();
    const Eigen::VectorXd& q = loop_->state().q;
    const double tilt =
        Eigen::AngleAxisd(Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized()).angle();
    if (tilt > 0.6 || q[2] < 0.5) result_.fell = true;
    const Eigen::Vector3d board = sim_->bodyState(kBoard).position_W;
    for (const char* site : {"wheel_L_centre", "wheel_R_centre"}) {
      const Eigen::Vector3d d = sim_->sitePosition(site) - board;  // board stays level
      result_.wheel_edge_margin_min_m =
          std::min({result_.wheel_edge_margin_min_m, half_x - std::abs(d.x()),
                    half_y - std::abs(d.y()) - kWheelHalfWidth});
    }
    if (planned && boundary <= cfg_.cycles && t >= next_boundary) {
      const double s_now = e.dot(sim_->bodyState(kBoard).position_W);
      if (boundary == 0) {
        result_.total_displacement_m = 0.0;
      } else {
        result_.displacement_m.push_back(s_now - s_cycle0);
        result_.total_displacement_m = s_now - s_o0_;
        if (progress) progress(boundary, result_);
      }
      s_cycle0 = s_now;
      if (cfg_.replan_each_cycle && boundary >= 1 && boundary < cfg_.cycles) replan(boundary + 1);
      ++boundary;
      next_boundary = t_plan_ + boundary * cycle_duration_s_;
    }
    if (t < next_sample) return;
    next_sample += 1.0 / cfg_.sample_rate_hz;
    sample(s);
    if (planned && s.cycle >= 1 && s.cycle <= cfg_.cycles) {
      const bool sliding = std::abs(s.v_o_measured_mps) > kSlidingSpeed;
      if (s.planned_slip) {
        const double forward = -e.dot(s.lambda_measured_N);  // on the board, forward
        result_.brake_forward_force_peak_N = std::max(result_.brake_forward_force_peak_N, forward);
        f_sum += forward;
        lz_brake += s.lambda_measured_N.z();
        ++n_brake;
        slide_brake += sliding;
      } else {
        lz_accel += s.lambda_measured_N.z();
        ++n_accel;
        slide_accel += sliding;
      }
    }
    if (each) each(s);
  });
  result_.lambda_z_static_N = lambda_z_static_;
  if (n_brake > 0) {
    result_.brake_forward_force_mean_N = f_sum / n_brake;
    result_.lambda_z_brake_mean_N = lz_brake / n_brake;
    result_.board_sliding_fraction_in_slip = static_cast<double>(slide_brake) / n_brake;
  }
  if (n_accel > 0) {
    result_.lambda_z_accel_mean_N = lz_accel / n_accel;
    result_.board_sliding_fraction_in_stick = static_cast<double>(slide_accel) / n_accel;
  }
  result_.controller = ctrl_->stats();
  result_.sim_time_s = sim_->time() - t_start;
  result_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result_;
}

}  // namespace pedi::sim
