#include "pedi/estimation/object_observer.hpp"

#include <algorithm>
#include <cmath>

#include "common/config_checks.hpp"
#include "pedi/estimation/state_estimator.hpp"

namespace pedi {

namespace {
void require(bool ok, const char* what) { detail::require(ok, "ObjectObserverConfig", what); }
using detail::isNonNegative;
using detail::isPositive;
}  // namespace

void ObjectObserverConfig::validate() const {
  require(axis_W.allFinite() && std::abs(axis_W.norm() - 1.0) < 1e-9,
          "axis_W must be a unit vector");
  require(std::abs(axis_W.z()) < 1e-9, "axis_W must be horizontal");
  require(isPositive(object_mass_kg), "object_mass_kg must be positive");
  require(isNonNegative(friction_object_ground), "friction_object_ground must be >= 0");
  require(isPositive(gravity_mps2), "gravity_mps2 must be positive");
  require(isPositive(acceleration_process_std_mps2),
          "acceleration_process_std_mps2 must be positive");
  require(isNonNegative(disturbance_walk_mps2_per_sqrt_s),
          "disturbance_walk_mps2_per_sqrt_s must be >= 0");
  require(isNonNegative(initial_disturbance_std_mps2), "initial_disturbance_std_mps2 must be >= 0");
  require(isPositive(contact_velocity_std_mps), "contact_velocity_std_mps must be positive");
  require(isPositive(gate_chi2), "gate_chi2 must be positive");
  require(lost_after_steps >= 1, "lost_after_steps must be >= 1");
  require(regain_after_steps >= 1, "regain_after_steps must be >= 1");
  require(isPositive(lost_velocity_std_cap_mps), "lost_velocity_std_cap_mps must be positive");
  require(isNonNegative(initial_velocity_std_mps), "initial_velocity_std_mps must be >= 0");
  require(isPositive(max_dt_s), "max_dt_s must be positive");
}

const char* toString(ObjectObserverStatus status) {
  switch (status) {
    case ObjectObserverStatus::NoContact:
      return "NoContact";
    case ObjectObserverStatus::Tracking:
      return "Tracking";
    case ObjectObserverStatus::LostTrack:
      return "LostTrack";
    case ObjectObserverStatus::InvalidInput:
      return "InvalidInput";
  }
  return "unknown";
}

ObjectObserver::ObjectObserver(const ObjectObserverConfig& config)
    : cfg_((config.validate(), config)) {
  reset();
}

void ObjectObserver::reset(double position_m, double velocity_mps) {
  x_ << position_m, velocity_mps, 0.0;
  P_.setZero();
  P_(1, 1) = cfg_.initial_velocity_std_mps * cfg_.initial_velocity_std_mps;
  P_(2, 2) = cfg_.initial_disturbance_std_mps2 * cfg_.initial_disturbance_std_mps2;
  started_ = false;
  t_last_ = 0.0;
  failed_run_ = passed_run_ = 0;
  out_ = ObjectObserverOutput{};
  out_.position_m = position_m;
  out_.velocity_mps = velocity_mps;
  out_.velocity_variance = P_(1, 1);
}

void ObjectObserver::forgetDisturbance() {
  // Unmeasured, the model runs on the known forces alone: an unknown force learnt from the
  // contact no longer applies.
  x_[2] = 0.0;
  P_.row(2).setZero();
  P_.col(2).setZero();
  P_(2, 2) = cfg_.initial_disturbance_std_mps2 * cfg_.initial_disturbance_std_mps2;
}

const ObjectObserverOutput& ObjectObserver::update(const ObjectObserverInput& in) {
  const bool finite = std::isfinite(in.time_s) && in.contact_velocity_W.allFinite() &&
                      std::isfinite(in.contact_velocity_variance) &&
                      in.contact_velocity_variance >= 0.0 && in.wheel_force_W.allFinite();
  if (!finite || (started_ && !(in.time_s > t_last_))) {
    out_.status = ObjectObserverStatus::InvalidInput;
    ++out_.rejected_inputs;
    return out_;
  }
  const double dt = started_ ? std::min(in.time_s - t_last_, cfg_.max_dt_s) : 0.0;
  t_last_ = in.time_s;
  started_ = true;

  // Prediction: m sddot = F + m d + f: F = -lambda . axis the wheel's push, d the unknown
  // acceleration (a random walk), f the ground friction. Implicit Coulomb: f is what stops the
  // object within the step, if that is within mu N. The covariance propagates as the linear
  // model without friction, so that a stuck model keeps learning d from the measurements.
  const double m = cfg_.object_mass_kg;
  // A slipping wheel (LostTrack) pushes with its kinetic friction, not with the commanded
  // force: unknown, so not used.
  const bool pushes = in.wheel_on_object && out_.status != ObjectObserverStatus::LostTrack;
  const double F = pushes ? -in.wheel_force_W.dot(cfg_.axis_W) : 0.0;
  const double N =
      std::max(0.0, m * cfg_.gravity_mps2 + (in.wheel_on_object ? in.wheel_force_W.z() : 0.0));
  const double f_max = cfg_.friction_object_ground * N;
  bool stick = true;
  if (dt > 0.0) {
    const double drive = F + m * x_[2];
    const double f_stop = -m * x_[1] / dt - drive;
    stick = std::abs(f_stop) <= f_max;
    const double f = stick ? f_stop : std::copysign(f_max, f_stop);
    const double a = (drive + f) / m;
    x_[0] += dt * x_[1] + 0.5 * dt * dt * a;
    x_[1] = stick ? 0.0 : x_[1] + dt * a;
    Eigen::Matrix3d Fm;
    Fm << 1.0, dt, 0.5 * dt * dt, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
    P_ = (Fm * P_ * Fm.transpose()).eval();
    const double sa = cfg_.acceleration_process_std_mps2;
    const double gp = 0.5 * dt * dt * sa, gv = dt * sa;
    P_(0, 0) += gp * gp;
    P_(0, 1) += gp * gv;
    P_(1, 0) += gp * gv;
    P_(1, 1) += gv * gv;
    const double wd = cfg_.disturbance_walk_mps2_per_sqrt_s;
    P_(2, 2) += wd * wd * dt;
  }
  out_.sticking = stick;
  out_.measurement_used = false;
  out_.innovation_mps = 0.0;
  out_.nis = 0.0;

  if (!in.wheel_on_object) {
    out_.status = ObjectObserverStatus::NoContact;
    failed_run_ = passed_run_ = 0;
    forgetDisturbance();
  } else {
    const bool lost = out_.status == ObjectObserverStatus::LostTrack;
    const double y = cfg_.axis_W.dot(in.contact_velocity_W) - x_[1];
    const double Rm = cfg_.contact_velocity_std_mps * cfg_.contact_velocity_std_mps +
                      in.contact_velocity_variance;
    const double cap = cfg_.lost_velocity_std_cap_mps * cfg_.lost_velocity_std_cap_mps;
    const double S_gate = (lost ? std::min(P_(1, 1), cap) : P_(1, 1)) + Rm;
    const double nis = y * y / S_gate;
    out_.innovation_mps = y;
    out_.nis = nis;
    const bool pass = nis <= cfg_.gate_chi2;
    if (pass) {
      ++passed_run_;
      failed_run_ = 0;
    } else {
      ++failed_run_;
      passed_run_ = 0;
    }
    if (lost) {
      if (passed_run_ >= cfg_.regain_after_steps) out_.status = ObjectObserverStatus::Tracking;
    } else if (failed_run_ >= cfg_.lost_after_steps) {
      out_.status = ObjectObserverStatus::LostTrack;
      ++out_.lost_track_events;
      forgetDisturbance();
    } else {
      out_.status = ObjectObserverStatus::Tracking;
    }
    if (pass && out_.status == ObjectObserverStatus::Tracking) {
      const double S = P_(1, 1) + Rm;
      const Eigen::Vector3d K = P_.col(1) / S;
      x_ += K * y;
      const Eigen::RowVector3d hp = P_.row(1);
      P_.noalias() -= K * hp;
      P_ = (0.5 * (P_ + P_.transpose())).eval();
      out_.measurement_used = true;
    }
  }
  out_.position_m = x_[0];
  out_.velocity_mps = x_[1];
  out_.position_variance = P_(0, 0);
  out_.velocity_variance = P_(1, 1);
  out_.disturbance_mps2 = x_[2];
  return out_;
}

void objectObserverInput(const StateEstimator& estimator, const Eigen::Vector3d& axis_W,
                         double time_s, int wheel, const Eigen::Vector3d& wheel_force_W,
                         ObjectObserverInput& in) {
  in.time_s = time_s;
  in.wheel_on_object = wheel == 0 || wheel == 1;
  const EstimatorOutput& o = estimator.output();
  if (!in.wheel_on_object) {
    in.contact_velocity_W.setZero();
    in.contact_velocity_variance = 0.0;
    in.wheel_force_W.setZero();
    return;
  }
  // J_point v = v_B + J_rest [omega; qdot] = v_B - (the base velocity rolling would imply).
  in.contact_velocity_W = o.state.v.head<3>() - estimator.odometry().baseVelocity(wheel);
  in.contact_velocity_variance = axis_W.cwiseAbs2().dot(o.variance.tail<3>());
  in.wheel_force_W = wheel_force_W;
}

}  // namespace pedi
