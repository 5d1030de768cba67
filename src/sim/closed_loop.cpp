#include "pedi/sim/closed_loop.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace pedi::sim {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

ClosedLoopRunner::ClosedLoopRunner(MujocoSim& sim, LocomotionController& controller,
                                   const ClosedLoopConfig& config)
    : sim_(sim), ctrl_(controller), cfg_(config) {
  if (!(cfg_.state_rate_hz > 0.0) || !(cfg_.wbc_rate_hz > 0.0) || !(cfg_.nmpc_delay_s >= 0.0) ||
      !(cfg_.object_rate_hz > 0.0) || !(cfg_.object_position_noise_std_m >= 0.0))
    throw std::invalid_argument(
        "ClosedLoopRunner: rates must be positive, the delay and the noise >= 0");
  if (!cfg_.object_body.empty()) (void)sim.bodyState(cfg_.object_body);  // throws if absent
  const int nj = sim.numJoints();
  state_.q = Eigen::VectorXd::Zero(7 + nj);
  state_.v = Eigen::VectorXd::Zero(6 + nj);
  joint_cmd_ = JointCommand::zero(nj);
  if (cfg_.observe_object && !cfg_.use_estimator)
    throw std::invalid_argument("ClosedLoopRunner: observe_object needs use_estimator");
  const bool observer = cfg_.observe_object || cfg_.run_object_observer;
  if (cfg_.use_estimator || observer) {
    estimator_ = std::make_unique<StateEstimator>(ctrl_.robot(), cfg_.estimator);
    est_in_.joint_q = Eigen::VectorXd::Zero(nj);
    est_in_.joint_dq = Eigen::VectorXd::Zero(nj);
  }
  if (observer) {
    if (cfg_.object_state_body.empty())
      throw std::invalid_argument("ClosedLoopRunner: an object observer needs object_state_body");
    object_observer_ = std::make_unique<ObjectObserver>(cfg_.object_observer);
  }
  if (!cfg_.object_state_body.empty()) {
    cfg_.object_observer.validate();
    sim_.bodyState(cfg_.object_state_body);  // throws when the body is missing
  }
  restart();
  if (cfg_.planner_thread) ctrl_.startPlannerThread();
}

ClosedLoopRunner::~ClosedLoopRunner() {
  if (cfg_.planner_thread) ctrl_.stopPlannerThread();
}

void ClosedLoopRunner::restart() {
  t_start_ = sim_.time();
  state_ticks_ = wbc_ticks_ = nmpc_ticks_ = object_ticks_ = 0;
  next_state_ = next_wbc_ = next_nmpc_ = next_object_ = t_start_;
  object_rng_.seed(cfg_.object_noise_seed);
  activate_at_ = -1.0;
  sim_.trueState(state_.q, state_.v);
  if (estimator_) estimator_->reset(state_.q.head<3>(), state_.v.head<3>());
  updateObjectState();
  if (object_observer_) {
    object_observer_->reset(object_state_.position_m, object_state_.velocity_mps);
    object_p0_W_ = sim_.bodyState(cfg_.object_state_body).position_W;
  }
  wall_start_ = Clock::now();
}

void ClosedLoopRunner::step() {
  const double t = sim_.time(), half = 0.5 * sim_.physicsDt();
  if (t >= next_state_ - half) {
    const auto t0 = Clock::now();
    if (estimator_) {
      const SensorReading& r = sim_.sense();
      est_in_.time_s = r.time_s;
      est_in_.imu = {r.imu.quat_wxyz, r.imu.gyro_radps, r.imu.acc_mps2};
      est_in_.joint_q = r.q;
      est_in_.joint_dq = r.dq;
      for (int i = 0; i < 2; ++i) {
        est_in_.modes[i] = ctrl_.wbcReference().wheels[i].mode;
        // A wheel on the observed object rolls on a surface moving at the observer's estimate.
        const bool on_observed =
            object_observer_ && est_in_.modes[i] == ContactMode::Object &&
            object_observer_->output().status == ObjectObserverStatus::Tracking;
        est_in_.surface_velocity_W[i] =
            on_observed ? Eigen::Vector3d(object_observer_->output().velocity_mps *
                                          cfg_.object_observer.axis_W)
                        : Eigen::Vector3d::Zero();
      }
      const EstimatorOutput& out = estimator_->update(est_in_);
      if (cfg_.use_estimator && out.status == EstimatorStatus::Ok) {
        state_.q = out.state.q;
        state_.v = out.state.v;
      }
    }
    if (!cfg_.use_estimator) sim_.trueState(state_.q, state_.v);
    updateObjectState();
    timing_.state_s += since(t0);
    next_state_ = t_start_ + static_cast<double>(++state_ticks_) / cfg_.state_rate_hz;
  }
  if (!cfg_.object_body.empty() && t >= next_object_ - half) {
    const auto t0 = Clock::now();
    Eigen::Vector3d p = sim_.bodyState(cfg_.object_body).position_W;
    if (cfg_.observe_object) {
      // The observed position along the axis; across it, where the object was at restart().
      const Eigen::Vector3d& axis = cfg_.object_observer.axis_W;
      p = object_p0_W_ + (object_state_.position_m - axis.dot(object_p0_W_)) * axis;
    } else if (cfg_.object_position_noise_std_m > 0.0)
      for (int a = 0; a < 3; ++a)
        p[a] += cfg_.object_position_noise_std_m * object_noise_(object_rng_);
    ctrl_.setObjectPose(t, p);
    timing_.state_s += since(t0);
    next_object_ = t_start_ + static_cast<double>(++object_ticks_) / cfg_.object_rate_hz;
  }
  if (activate_at_ >= 0.0 && t >= activate_at_ - half) {
    ctrl_.activatePlan();
    activate_at_ = -1.0;
  }
  if (cfg_.planner_thread && t >= next_nmpc_ - half) {
    ctrl_.postState(t, state_);
    next_nmpc_ = t_start_ + static_cast<double>(++nmpc_ticks_) / ctrl_.config().nmpc_rate_hz;
  } else if (t >= next_nmpc_ - half) {
    if (activate_at_ >= 0.0) ctrl_.activatePlan();  // a delay longer than the NMPC period
    const auto t0 = Clock::now();
    ctrl_.solveNmpc(t, state_);
    const double wall = since(t0);
    timing_.nmpc_s += wall;
    activate_at_ = t + (cfg_.delay_from_solve_time ? wall : cfg_.nmpc_delay_s);
    if (activate_at_ < t + half) {
      ctrl_.activatePlan();
      activate_at_ = -1.0;
    }
    next_nmpc_ = t_start_ + static_cast<double>(++nmpc_ticks_) / ctrl_.config().nmpc_rate_hz;
  }
  if (t >= next_wbc_ - half) {
    const auto t0 = Clock::now();
    joint_cmd_.tau_ff = ctrl_.computeTorques(t, state_).tau;
    sim_.setCommand(joint_cmd_);
    timing_.wbc_s += since(t0);
    next_wbc_ = t_start_ + static_cast<double>(++wbc_ticks_) / cfg_.wbc_rate_hz;
  }
  const auto t0 = Clock::now();
  sim_.step();
  timing_.physics_s += since(t0);
  if (cfg_.planner_thread) {  // keep simulated time on the wall clock
    const auto due = wall_start_ + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(sim_.time() - t_start_));
    while (Clock::now() < due) {
    }
  }
}

void ClosedLoopRunner::updateObjectState() {
  if (cfg_.object_state_body.empty()) return;
  const Eigen::Vector3d& axis = cfg_.object_observer.axis_W;
  if (!object_observer_ || !estimator_->output().steps) {
    objectStateFromTruth();
    return;
  }
  // The wheel on the object, measured only while the other wheel is on the ground: it ties the
  // base velocity, and so the contact point's, to the ground (both on the object: model alone).
  int wheel = -1;
  const WbcReference& ref = ctrl_.wbcReference();
  for (int i = 0; i < 2 && wheel < 0; ++i)
    if (ref.wheels[i].mode == ContactMode::Object && ref.wheels[1 - i].mode == ContactMode::Ground)
      wheel = i;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  if (wheel >= 0) force = ctrl_.wbc().command().force[wheel];
  objectObserverInput(*estimator_, axis, est_in_.time_s, wheel, force, object_in_);
  const ObjectObserverOutput& o = object_observer_->update(object_in_);
  if (cfg_.observe_object)
    object_state_ = {o.position_m, o.velocity_mps, o.status, true};
  else
    objectStateFromTruth();
}

void ClosedLoopRunner::objectStateFromTruth() {
  const Eigen::Vector3d& axis = cfg_.object_observer.axis_W;
  const BodyState b = sim_.bodyState(cfg_.object_state_body);
  object_state_ = {axis.dot(b.position_W), axis.dot(b.velocity_W), ObjectObserverStatus::Tracking,
                   false};
}

void ClosedLoopRunner::run(double seconds, const std::function<void()>& each_step) {
  const double t_end = sim_.time() + seconds - 0.5 * sim_.physicsDt();
  while (sim_.time() < t_end) {
    step();
    if (each_step) each_step();
  }
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), ncols_(columns.size()) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("CsvLog: cannot write '" + path + "'");
  for (std::size_t i = 0; i < columns.size(); ++i)
    std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fprintf(f_, "\n");
}

CsvLog::~CsvLog() {
  if (f_) std::fclose(f_);
}

void CsvLog::row(const std::vector<double>& values) {
  if (values.size() != ncols_)
    throw std::invalid_argument("CsvLog: " + std::to_string(values.size()) + " values for " +
                                std::to_string(ncols_) + " columns");
  for (std::size_t i = 0; i < values.size(); ++i)
    std::fprintf(f_, "%s%.9g", i ? "," : "", values[i]);
  std::fprintf(f_, "\n");
}

void CsvLog::flush() { std::fflush(f_); }

}  // namespace pedi::sim
