#include "pedi/control/locomotion_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>
#include <stdexcept>

#include "pedi/model/trb_index.hpp"

namespace pedi {

namespace {

/// 0 -> 1 smoothly (cubic) as s goes 0 -> 1, clamped outside.
double smoothStep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace

LocomotionConfig LocomotionConfig::tron1() {
  LocomotionConfig c;
  c.nmpc.warm_start = NmpcWarmStart::Keep;
  c.nmpc.max_iterations = 50;
  return c;
}

LocomotionController::LocomotionController(const rbd::RobotModel& robot, const TrbParams& params,
                                           const LocomotionConfig& config)
    : robot_(robot),
      params_(params),
      cfg_(config),
      mapping_(robot, params, config.wbc),
      mapping_hold_(robot, params, config.wbc),
      tracker_([&] {
        ObjectTrackerConfig c = config.object_tracker;
        c.axis_W = params.object_axis_W;
        return c;
      }()) {
  if (cfg_.nmpc.model != NmpcModel::Trb && cfg_.nmpc.model != NmpcModel::Trbo1d)
    throw std::invalid_argument("LocomotionController: the NMPC model must be Trb or Trbo1d");
  if (!(cfg_.nmpc_rate_hz > 0.0) || !std::isfinite(cfg_.nmpc_rate_hz))
    throw std::invalid_argument("LocomotionController: nmpc_rate_hz must be positive");
  if (!(cfg_.support_shift_time_s > 0.0) || !std::isfinite(cfg_.support_shift_time_s) ||
      !(cfg_.support_hold_time_s >= 0.0) || !std::isfinite(cfg_.support_hold_time_s))
    throw std::invalid_argument("LocomotionController: support_shift_time_s must be positive");
  for (int i = 0; i < 2; ++i) {
    const ContactMode m = cfg_.initial_wheel_modes[static_cast<std::size_t>(i)];
    if (m == ContactMode::Swing)
      throw std::invalid_argument("LocomotionController: a wheel cannot start in swing");
    stance_mode_[static_cast<std::size_t>(i)] = m;
    stance_height_m_[static_cast<std::size_t>(i)] =
        m == ContactMode::Object ? cfg_.nmpc.limits.object_top_height : 0.0;
  }
  nmpc_ = std::make_unique<Nmpc>(params_, cfg_.nmpc);
  wbc_ = std::make_unique<Wbc>(robot, cfg_.wbc);
  ref_ = nmpc_->makeReference();
  schedule_ = ContactSchedule::ground(cfg_.nmpc.horizon);
  x0_ = Eigen::VectorXd::Zero(nmpc_->nx());
  x_hold_ = Eigen::VectorXd::Zero(trb::kNx);
  x_trb_ = Eigen::VectorXd::Zero(trb::kNx);
  shift_.assign(static_cast<std::size_t>(cfg_.nmpc.horizon + 1),
                Eigen::Matrix<double, 9, 1>::Zero());
  TrbPlan empty;
  empty.resize(cfg_.nmpc.horizon, nmpc_->nx(), nmpc_->nu());
  empty.object_axis_W = params_.object_axis_W;
  plans_ = std::make_unique<TripleBuffer<TrbPlan>>(empty);
  PlannerInput in;
  in.state.q = Eigen::VectorXd::Zero(robot.nq());
  in.state.v = Eigen::VectorXd::Zero(robot.nv());
  inputs_ = std::make_unique<TripleBuffer<PlannerInput>>(in);
  trajectories_ = std::make_unique<TripleBuffer<NmpcTrajectory>>();
}

LocomotionController::~LocomotionController() { stopPlannerThread(); }

void LocomotionController::buildReference(double t, const LocomotionCommand& cmd) {
  const int N = cfg_.nmpc.horizon, nq = nmpc_->nx() / 2;
  const double dt = cfg_.nmpc.dt;
  trajectories_->fetch();
  if (trajectories_->front().sample(t, dt, ref_, schedule_)) return;
  // false only for a non-finite x0_, which solve() then reports (InvalidState, fallback).
  (void)nmpc_->fillVelocityReference(x0_, cmd.forward_speed_mps, cmd.yaw_rate_radps, ref_);
  const StepCommand& st = cmd.step;
  const bool stepping = st.wheel == 0 || st.wheel == 1;
  const double object_top = cfg_.nmpc.limits.object_top_height;
  if (stepping && t >= st.touchdown_time_s) {
    // The step is over: the wheel stays where it landed.
    stance_offset_m_[st.wheel] = st.lateral_offset_m;
    stance_height_m_[st.wheel] = st.landing_mode == ContactMode::Object ? object_top : 0.0;
    stance_mode_[st.wheel] = st.landing_mode;
  }
  // Anchor the reference at the measured wheels, not at the torso: the torso's own lateral
  // shifts (over a stance wheel) must not drag the wheel references along.
  {
    const double yaw0 = ref_.x[0][trb::kTorsoEuler + 2];
    const Eigen::Vector3d lateral0(-std::sin(yaw0), std::cos(yaw0), 0.0);
    const Eigen::Vector3d mid_x0 =
        0.5 * (x0_.segment<3>(trb::wheelPos(0)) + x0_.segment<3>(trb::wheelPos(1))) -
        0.5 * (stance_offset_m_[0] + stance_offset_m_[1]) * lateral0;
    const Eigen::Vector3d mid_ref =
        0.5 * (ref_.x[0].segment<3>(trb::wheelPos(0)) + ref_.x[0].segment<3>(trb::wheelPos(1)));
    Eigen::Vector3d delta = mid_x0 - mid_ref;
    delta.z() = 0.0;
    for (int k = 0; k <= N; ++k) {
      ref_.x[k].segment<3>(trb::kTorsoPos) += delta;
      for (int i = 0; i < 2; ++i) ref_.x[k].segment<3>(trb::wheelPos(i)) += delta;
    }
  }
  for (int k = 0; k <= N; ++k) {
    const double tk = t + k * dt;
    Eigen::VectorXd& xr = ref_.x[k];
    const double yaw = xr[trb::kTorsoEuler + 2];
    const Eigen::Vector3d lateral(-std::sin(yaw), std::cos(yaw), 0.0);
    std::array<double, 2> offset = stance_offset_m_, surface = stance_height_m_, arc{0.0, 0.0};
    std::array<ContactMode, 2> mode = stance_mode_;
    double support = 0.0;  // 0: both wheels carry, 1: the COM over the stance wheel
    if (stepping && st.touchdown_time_s > st.lift_time_s) {
      const int i = st.wheel;
      const double sigma = (tk - st.lift_time_s) / (st.touchdown_time_s - st.lift_time_s);
      const double land_h = st.landing_mode == ContactMode::Object ? object_top : 0.0;
      if (tk >= st.lift_time_s) {
        const double b = smoothStep(sigma);
        offset[i] = (1.0 - b) * stance_offset_m_[i] + b * st.lateral_offset_m;
        surface[i] = (1.0 - b) * stance_height_m_[i] + b * land_h;
        if (sigma < 1.0) arc[i] = st.lift_height_m * std::sin(M_PI * sigma);
        mode[i] = sigma < 1.0 ? ContactMode::Swing : st.landing_mode;
      }
      // The COM arrives over the stance wheel support_hold before lift-off and leaves it
      // support_hold after touchdown.
      const double T = cfg_.support_shift_time_s, H = cfg_.support_hold_time_s;
      if (tk < st.touchdown_time_s)
        support = smoothStep((tk - (st.lift_time_s - H - T)) / T);
      else
        support = 1.0 - smoothStep((tk - st.touchdown_time_s - H) / T);
    }
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d d = offset[i] * lateral + Eigen::Vector3d(0, 0, surface[i] + arc[i]);
      xr.segment<3>(trb::wheelPos(i)) += d;
      shift_[k].segment<3>(3 + 3 * i) = d;
    }
    Eigen::Vector3d torso = xr.segment<3>(trb::kTorsoPos);
    const Eigen::Vector3d torso_before = torso;
    torso += 0.5 * (offset[0] + offset[1]) * lateral;
    if (support > 0.0) {
      // Where the torso puts the three bodies' COM over the stance wheel.
      const int sw = st.wheel, sn = 1 - st.wheel;
      const Eigen::Vector3d p_st = xr.segment<3>(trb::wheelPos(sn));
      const Eigen::Vector3d p_sw = xr.segment<3>(trb::wheelPos(sw));
      const double mt = params_.torso_mass_kg, mw = params_.wheel_mass_kg;
      const double target = ((mt + 2.0 * mw) * p_st - mw * (p_st + p_sw)).dot(lateral) / mt;
      torso += support * (target - torso.dot(lateral)) * lateral;
    }
    torso.z() += cmd.torso_height_offset_m + 0.5 * (surface[0] + surface[1]);
    xr.segment<3>(trb::kTorsoPos) = torso;
    shift_[k].head<3>() = torso - torso_before;
    xr[trb::kTorsoEuler + 1] += cmd.torso_pitch_offset_rad;
    if (k < N) {
      schedule_[k].wheel = mode;
      schedule_[k].object = ObjectMode::Stick;
      Eigen::VectorXd& ur = ref_.u[k];
      for (int i = 0; i < 2; ++i)
        if (mode[i] == ContactMode::Swing) ur.segment<3>(trb::grf(i)).setZero();
    }
  }
  // The velocities of the shifts, so that the reference is consistent with itself.
  for (int k = 0; k <= N; ++k) {
    const int a = std::min(k, N - 1);
    const Eigen::Matrix<double, 9, 1> rate = (shift_[a + 1] - shift_[a]) / dt;
    Eigen::VectorXd& xr = ref_.x[k];
    xr.segment<3>(nq + trb::kTorsoPos) += rate.head<3>();
    for (int i = 0; i < 2; ++i) xr.segment<3>(nq + trb::wheelPos(i)) += rate.segment<3>(3 + 3 * i);
  }
}

void LocomotionController::plan(double t, const WbcState& state, const LocomotionCommand& cmd,
                                const ObjectState& object) {
  const NmpcSolution* sol = nullptr;
  bool mapped = mapping_.map(state, x_trb_);
  if (mapped && plansObject()) {
    // TRBO-1D: [q_trb, s_o, qdot_trb, sdot_o]; without an object estimate the state is invalid.
    x0_.head<trb::kNq>() = x_trb_.head<trb::kNq>();
    x0_[trbo1d::kObjectPos] = object.s_m;
    x0_.segment<trb::kNq>(trbo1d::kVel) = x_trb_.tail<trb::kNq>();
    x0_[trbo1d::kVel + trbo1d::kObjectPos] = object.sdot_mps;
    mapped = object.valid;
  } else if (mapped) {
    x0_ = x_trb_;
  }
  if (!mapped) {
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

LocomotionController::ObjectState LocomotionController::objectState() const {
  return ObjectState{tracker_.valid(), tracker_.position(), tracker_.velocity()};
}

void LocomotionController::setObjectPose(double t, const Eigen::Vector3d& p_object_W) {
  tracker_.update(t, p_object_W);
}

bool LocomotionController::setTrajectory(const NmpcTrajectory& trajectory) {
  if (*trajectory.check(nmpc_->nx(), nmpc_->nu()) != '\0') return false;
  for (const StageMode& m : trajectory.modes)
    if (nmpc_->checkSchedule(ContactSchedule(cfg_.nmpc.horizon, m)) != NmpcStatus::Solved)
      return false;
  trajectories_->back() = trajectory;
  trajectories_->publish();
  return true;
}

void LocomotionController::clearTrajectory() {
  trajectories_->back() = NmpcTrajectory{};
  trajectories_->publish();
}

const NmpcSolution& LocomotionController::solveNmpc(double t, const WbcState& state) {
  plan(t, state, cmd_, objectState());
  return nmpc_->solution();
}

void LocomotionController::activatePlan() {
  if (pending_ok_) plans_->publish();
  pending_ok_ = false;
}

void LocomotionController::holdPose(const WbcState& state) {
  // No plan: stand balanced over the wheels where they are (the NMPC's nominal stance, moved
  // to the measured wheels' midpoint and heading), weight shared.
  if (!mapping_hold_.map(state, x_hold_)) return;
  const Eigen::VectorXd& xs = nmpc_->stanceState();
  const Eigen::Vector3d mid_s =
      0.5 * (xs.segment<3>(trb::wheelPos(0)) + xs.segment<3>(trb::wheelPos(1)));
  Eigen::Vector3d mid =
      0.5 * (x_hold_.segment<3>(trb::wheelPos(0)) + x_hold_.segment<3>(trb::wheelPos(1)));
  mid.z() = mid_s.z();
  const double yaw = x_hold_[trb::kTorsoEuler + 2] - xs[trb::kTorsoEuler + 2];
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  wbc_ref_ = WbcReference{};
  wbc_ref_.torso_position =
      mid + Rz * (xs.segment<3>(trb::kTorsoPos) - mid_s) - mapping_hold_.torsoPointOffset();
  wbc_ref_.torso_rotation = Rz * rotationFromEulerZyx(xs.segment<3>(trb::kTorsoEuler));
  for (int i = 0; i < 2; ++i) {
    WbcWheelReference& w = wbc_ref_.wheels[static_cast<std::size_t>(i)];
    w.position = mid + Rz * (xs.segment<3>(trb::wheelPos(i)) - mid_s);
    w.force = Eigen::Vector3d(0.0, 0.0, 0.5 * params_.totalMass() * params_.gravity_mps2);
  }
}

const WbcCommand& LocomotionController::computeTorques(double t, const WbcState& state) {
  plans_->fetch();
  const TrbPlan& p = plans_->front();
  if (p.valid) {
    if (p.remaining(t) < 0.0) ++stats_.plan_expired_ticks;
    wbcReferenceFromPlan(p, t, wbc_ref_);
    if (plansObject() && tracker_.valid()) {
      // A wheel on the object rolls on its measured, not its planned, motion.
      for (WbcWheelReference& w : wbc_ref_.wheels)
        if (w.mode == ContactMode::Object)
          w.surface_velocity = tracker_.velocity() * params_.object_axis_W;
    }
  } else {
    ++stats_.no_plan_ticks;
    holdPose(state);
  }
  const WbcCommand& c = wbc_->solve(state, wbc_ref_);
  ++stats_.wbc_ticks;
  if (c.status != WbcStatus::Solved) ++stats_.wbc_failures;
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
  in.object = objectState();
  inputs_->publish();
}

void LocomotionController::plannerLoop() {
  while (!stop_.load(std::memory_order_relaxed)) {
    if (!inputs_->fetch()) {
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      continue;
    }
    const PlannerInput& in = inputs_->front();
    plan(in.t, in.state, in.command, in.object);
    if (pending_ok_) plans_->publish();
    pending_ok_ = false;
  }
}

}  // namespace pedi
