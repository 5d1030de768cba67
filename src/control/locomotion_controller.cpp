#include "pedi/control/locomotion_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "pedi/model/trb_index.hpp"

namespace pedi {

namespace {

/// 0 -> 1 smoothly (cubic) as s goes 0 -> 1, clamped outside.
double smoothStep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

WheelMode wheelMode(ContactMode m) {
  return m == ContactMode::Swing    ? WheelMode::Swing
         : m == ContactMode::Object ? WheelMode::Object
                                    : WheelMode::Ground;
}

}  // namespace

LocomotionConfig LocomotionConfig::tron1() {
  LocomotionConfig c;
  c.nmpc.warm_start = NmpcWarmStart::Keep;
  c.nmpc.max_iterations = 20;
  return c;
}

LocomotionController::LocomotionController(const rbd::RobotModel& robot, const TrbParams& params,
                                           const LocomotionConfig& config)
    : robot_(robot),
      params_(params),
      cfg_(config),
      mapping_(robot, params, config.wbc),
      mapping_hold_(robot, params, config.wbc) {
  if (cfg_.nmpc.model != NmpcModel::Trb)
    throw std::invalid_argument("LocomotionController: the NMPC model must be Trb");
  if (!(cfg_.nmpc_rate_hz > 0.0) || !std::isfinite(cfg_.nmpc_rate_hz))
    throw std::invalid_argument("LocomotionController: nmpc_rate_hz must be positive");
  if (!(cfg_.support_shift_time_s > 0.0) || !(cfg_.support_shift_fraction >= 0.0) ||
      !(cfg_.support_shift_fraction <= 1.0))
    throw std::invalid_argument("LocomotionController: bad support shift settings");
  nmpc_ = std::make_unique<Nmpc>(params_, cfg_.nmpc);
  wbc_ = std::make_unique<Wbc>(robot, cfg_.wbc);
  ref_ = nmpc_->makeReference();
  schedule_ = ContactSchedule::ground(cfg_.nmpc.horizon);
  x0_ = Eigen::VectorXd::Zero(nmpc_->nx());
  x_hold_ = Eigen::VectorXd::Zero(nmpc_->nx());
  TrbPlan empty;
  empty.resize(cfg_.nmpc.horizon, nmpc_->nx(), nmpc_->nu());
  plans_ = std::make_unique<TripleBuffer<TrbPlan>>(empty);
  PlannerInput in;
  in.state.q = Eigen::VectorXd::Zero(robot.nq());
  in.state.v = Eigen::VectorXd::Zero(robot.nv());
  inputs_ = std::make_unique<TripleBuffer<PlannerInput>>(in);
}

LocomotionController::~LocomotionController() { stopPlannerThread(); }

void LocomotionController::buildReference(double t, const LocomotionCommand& cmd) {
  const int N = cfg_.nmpc.horizon, nq = nmpc_->nx() / 2;
  const double dt = cfg_.nmpc.dt;
  nmpc_->fillVelocityReference(x0_, cmd.forward_speed_mps, cmd.yaw_rate_radps, ref_);
  const StepCommand& st = cmd.step;
  const bool stepping = st.wheel == 0 || st.wheel == 1;
  const double object_top = cfg_.nmpc.limits.object_top_height;
  if (stepping && t >= st.touchdown_time_s) {
    // The step is over: the wheel stays where it landed.
    stance_offset_m_[st.wheel] = st.lateral_offset_m;
    stance_height_m_[st.wheel] = st.landing_mode == ContactMode::Object ? object_top : 0.0;
    stance_mode_[st.wheel] = wheelMode(st.landing_mode);
  }
  for (int k = 0; k <= N; ++k) {
    const double tk = t + k * dt;
    Eigen::VectorXd& xr = ref_.x[k];
    const double yaw = xr[trb::kTorsoEuler + 2];
    const Eigen::Vector3d lateral(-std::sin(yaw), std::cos(yaw), 0.0);
    std::array<double, 2> offset = stance_offset_m_, height = stance_height_m_;
    std::array<WheelMode, 2> mode = stance_mode_;
    double support = 0.0;  // 0: both wheels carry, 1: the torso over the stance wheel
    if (stepping && st.touchdown_time_s > st.lift_time_s) {
      const int i = st.wheel;
      const double sigma = (tk - st.lift_time_s) / (st.touchdown_time_s - st.lift_time_s);
      const double land_h = st.landing_mode == ContactMode::Object ? object_top : 0.0;
      if (tk >= st.lift_time_s) {
        const double b = smoothStep(sigma);
        offset[i] = (1.0 - b) * stance_offset_m_[i] + b * st.lateral_offset_m;
        height[i] = (1.0 - b) * stance_height_m_[i] + b * land_h;
        if (sigma < 1.0) height[i] += st.lift_height_m * std::sin(M_PI * sigma);
        mode[i] = sigma < 1.0 ? WheelMode::Swing : wheelMode(st.landing_mode);
      }
      const double T = cfg_.support_shift_time_s;
      if (tk < st.touchdown_time_s)
        support = smoothStep((tk - (st.lift_time_s - T)) / T);
      else
        support = 1.0 - smoothStep((tk - st.touchdown_time_s) / T);
    }
    for (int i = 0; i < 2; ++i) {
      xr.segment<3>(trb::wheelPos(i)) += offset[i] * lateral;
      xr[trb::wheelPos(i) + 2] += height[i];
    }
    Eigen::Vector3d torso = xr.segment<3>(trb::kTorsoPos);
    torso += 0.5 * (offset[0] + offset[1]) * lateral;
    if (support > 0.0) {
      const int stance = 1 - st.wheel;
      const double d = (xr.segment<3>(trb::wheelPos(stance)) - torso).dot(lateral);
      torso += support * cfg_.support_shift_fraction * d * lateral;
    }
    torso.z() += cmd.torso_height_offset_m + 0.5 * (height[0] + height[1]) * (1.0 - support);
    xr.segment<3>(trb::kTorsoPos) = torso;
    xr[trb::kTorsoEuler + 1] += cmd.torso_pitch_offset_rad;
    (void)nq;
    if (k < N) {
      schedule_[k].wheel = mode;
      Eigen::VectorXd& ur = ref_.u[k];
      for (int i = 0; i < 2; ++i)
        if (mode[i] == WheelMode::Swing) ur.segment<3>(trb::grf(i)).setZero();
    }
  }
}

void LocomotionController::plan(double t, const WbcState& state, const LocomotionCommand& cmd) {
  const NmpcSolution* sol = nullptr;
  if (!mapping_.map(state, x0_)) {
    // An invalid state: the NMPC reports it and the previous plan stays.
    sol = &nmpc_->solve(x0_.setConstant(NAN), ref_, schedule_);
  } else {
    buildReference(t, cmd);
    if (cfg_.use_rti) {
      nmpc_->prepare(ref_, schedule_);
      sol = &nmpc_->feedback(x0_);
    } else {
      sol = &nmpc_->solve(x0_, ref_, schedule_);
    }
  }
  pending_ok_ = sol->ok();
  if (pending_ok_)
    plans_->back().assign(t, cfg_.nmpc.dt, *sol, schedule_, mapping_.torsoPointOffset());
  planner_solves_.fetch_add(1, std::memory_order_relaxed);
  if (!pending_ok_) planner_failures_.fetch_add(1, std::memory_order_relaxed);
  last_status_.store(static_cast<int>(sol->status), std::memory_order_relaxed);
  last_iterations_.store(sol->stats.iterations, std::memory_order_relaxed);
  last_solve_time_s_.store(sol->stats.solve_time_s, std::memory_order_relaxed);
}

const NmpcSolution& LocomotionController::solveNmpc(double t, const WbcState& state) {
  plan(t, state, cmd_);
  return nmpc_->solution();
}

void LocomotionController::activatePlan() {
  if (pending_ok_) plans_->publish();
  pending_ok_ = false;
}

void LocomotionController::holdPose(const WbcState& state) {
  // No plan yet: hold the current torso and wheel positions with the weight shared.
  if (!mapping_hold_.map(state, x_hold_)) return;
  wbc_ref_ = WbcReference{};
  wbc_ref_.torso_position =
      x_hold_.segment<3>(trb::kTorsoPos) - mapping_hold_.torsoPointOffset();
  wbc_ref_.torso_rotation = rotationFromEulerZyx(x_hold_.segment<3>(trb::kTorsoEuler));
  for (int i = 0; i < 2; ++i) {
    WbcWheelReference& w = wbc_ref_.wheels[static_cast<std::size_t>(i)];
    w.position = x_hold_.segment<3>(trb::wheelPos(i));
    w.force = Eigen::Vector3d(0.0, 0.0, 0.5 * params_.totalMass() * params_.gravity_mps2);
  }
}

const WbcCommand& LocomotionController::computeTorques(double t, const WbcState& state) {
  plans_->fetch();
  const TrbPlan& p = plans_->front();
  if (p.valid) {
    if (p.remaining(t) < 0.0) ++stats_.plan_expired_ticks;
    wbcReferenceFromPlan(p, t, params_, wbc_ref_);
  } else {
    ++stats_.no_plan_ticks;
    holdPose(state);
  }
  const WbcCommand& c = wbc_->solve(state, wbc_ref_);
  ++stats_.wbc_ticks;
  if (c.status != WbcStatus::Ok) ++stats_.wbc_failures;
  stats_.nmpc_solves = planner_solves_.load(std::memory_order_relaxed);
  stats_.nmpc_failures = planner_failures_.load(std::memory_order_relaxed);
  stats_.last_nmpc_status = static_cast<NmpcStatus>(last_status_.load(std::memory_order_relaxed));
  stats_.last_nmpc_iterations = last_iterations_.load(std::memory_order_relaxed);
  stats_.last_nmpc_solve_time_s = last_solve_time_s_.load(std::memory_order_relaxed);
  return c;
}

void LocomotionController::startPlannerThread() {
  if (planner_.joinable()) return;
  stop_.store(false);
  planner_ = std::thread([this] { plannerLoop(); });
}

void LocomotionController::stopPlannerThread() {
  if (!planner_.joinable()) return;
  stop_.store(true);
  planner_.join();
}

void LocomotionController::postState(double t, const WbcState& state) {
  PlannerInput& in = inputs_->back();
  in.t = t;
  in.state.q = state.q;
  in.state.v = state.v;
  in.command = cmd_;
  inputs_->publish();
}

void LocomotionController::plannerLoop() {
  while (!stop_.load(std::memory_order_relaxed)) {
    if (!inputs_->fetch()) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      continue;
    }
    const PlannerInput& in = inputs_->front();
    plan(in.t, in.state, in.command);
    if (pending_ok_) plans_->publish();
    pending_ok_ = false;
  }
}

}  // namespace pedi
