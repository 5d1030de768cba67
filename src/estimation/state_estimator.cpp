#include "pedi/estimation/state_estimator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pedi {

namespace {

/// Rotation vector of a unit quaternion (w >= 0 taken), the inverse of quatExp.
Eigen::Vector3d quatLog(const Eigen::Quaterniond& q) {
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  const double w = q.w() >= 0.0 ? q.w() : -q.w();
  const Eigen::Vector3d u =
      q.w() >= 0.0 ? Eigen::Vector3d(q.vec() / s) : Eigen::Vector3d(-q.vec() / s);
  return 2.0 * std::atan2(s, w) * u;
}

Eigen::Quaterniond quatExp(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (a < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z()).normalized();
  const Eigen::Vector3d u = std::sin(0.5 * a) / a * r;
  return Eigen::Quaterniond(std::cos(0.5 * a), u.x(), u.y(), u.z());
}

}  // namespace

StateEstimator::StateEstimator(const rbd::RobotModel& robot, const StateEstimatorConfig& config)
    : robot_(robot),
      cfg_((config.validate(), config)),
      odo_(robot, config.wheel_frames, config.wheel_radius_m) {
  robot.frameId(cfg_.base_frame);  // throws when missing
  const int nj = robot.numJoints();
  out_.state.q = robot.neutralConfiguration();
  out_.state.v = Eigen::VectorXd::Zero(robot.nv());
  q_ = out_.state.q;
  v_ = out_.state.v;
  Jrest_.setZero(3, robot.nv() - 3);
  (void)nj;
  reset();
}

void StateEstimator::reset(const Eigen::Vector3d& position_W, const Eigen::Vector3d& velocity_W) {
  x_.setZero();
  x_.head<3>() = position_W;
  x_.segment<3>(3) = velocity_W;
  P_.setZero();
  P_(2, 2) = cfg_.initial_height_std_m * cfg_.initial_height_std_m;
  P_.block<3, 3>(3, 3).diagonal().setConstant(cfg_.initial_velocity_std_mps *
                                              cfg_.initial_velocity_std_mps);
  P_.block<3, 3>(6, 6).diagonal().setConstant(cfg_.initial_accelerometer_bias_std_mps2 *
                                              cfg_.initial_accelerometer_bias_std_mps2);
  quat_ = Eigen::Vector4d(1, 0, 0, 0);
  gyro_bias_.setZero();
  started_ = false;
  t_last_ = 0.0;
  out_.status = EstimatorStatus::InvalidInput;
  out_.state.q.head<3>() = position_W;
  out_.state.v.head<3>() = velocity_W;
  out_.variance = P_.diagonal().head<6>();
  out_.gyro_bias_radps.setZero();
  out_.accelerometer_bias_mps2.setZero();
  out_.accelerometer_bias_variance = P_.diagonal().tail<3>();
  out_.contact_trust = {0.0, 0.0};
  out_.velocity_nis = {0.0, 0.0};
  out_.wheel_used = {false, false};
  out_.steps = 0;
  out_.rejected_inputs = 0;
}

bool StateEstimator::valid(const EstimatorInput& in) const {
  const int nj = robot_.numJoints();
  if (in.joint_q.size() != nj || in.joint_dq.size() != nj) return false;
  if (!std::isfinite(in.time_s) || !in.imu.quat_wxyz.allFinite() ||
      !in.imu.gyro_radps.allFinite() || !in.imu.acc_mps2.allFinite() || !in.joint_q.allFinite() ||
      !in.joint_dq.allFinite() || !in.surface_velocity_W[0].allFinite() ||
      !in.surface_velocity_W[1].allFinite())
    return false;
  const double qn = in.imu.quat_wxyz.norm();
  if (!(qn > 0.5 && qn < 1.5)) return false;
  if (started_ && !(in.time_s > t_last_)) return false;
  for (ContactMode m : in.modes)
    if (m != ContactMode::Ground && m != ContactMode::Object && m != ContactMode::Swing)
      return false;
  return true;
}

const EstimatorOutput& StateEstimator::update(const EstimatorInput& in) {
  if (!valid(in)) {
    out_.status = EstimatorStatus::InvalidInput;
    ++out_.rejected_inputs;
    return out_;
  }
  const int nj = robot_.numJoints(), nv = robot_.nv();
  const Eigen::Vector4d& qm4 = in.imu.quat_wxyz;
  Eigen::Quaterniond q_meas(qm4[0], qm4[1], qm4[2], qm4[3]);
  q_meas.normalize();
  Eigen::Quaterniond q(quat_[0], quat_[1], quat_[2], quat_[3]);
  const Eigen::Vector3d w = in.imu.gyro_radps - gyro_bias_;

  double dt = 0.0;
  if (!started_) {
    q = q_meas;
  } else {
    dt = std::min(in.time_s - t_last_, cfg_.max_dt_s);
    // Attitude: gyro integral (body frame), pulled towards the IMU orientation.
    q = q * quatExp(w * dt);
    if (q.dot(q_meas) < 0.0) q_meas.coeffs() = -q_meas.coeffs();
    const Eigen::Vector3d e_W = q.toRotationMatrix() * quatLog(q.conjugate() * q_meas);
    const double k_rp = std::min(1.0, dt / cfg_.attitude_time_constant_s);
    const double k_y =
        cfg_.yaw_time_constant_s > 0.0 ? std::min(1.0, dt / cfg_.yaw_time_constant_s) : 0.0;
    const Eigen::Vector3d corr_W(k_rp * e_W.x(), k_rp * e_W.y(), k_y * e_W.z());
    // Gyro bias: the integral of the correction (a bias makes the gyro integral run ahead, and
    // the correction pulls it back by the same rate on average).
    if (cfg_.gyro_bias_time_constant_s > 0.0) {
      gyro_bias_ -= q.toRotationMatrix().transpose() * corr_W / cfg_.gyro_bias_time_constant_s;
      gyro_bias_ =
          gyro_bias_.cwiseMax(-cfg_.max_gyro_bias_radps).cwiseMin(cfg_.max_gyro_bias_radps);
    }
    q = quatExp(corr_W) * q;
    q.normalize();
  }
  const Eigen::Matrix3d R = q.toRotationMatrix();

  // Kalman prediction with the accelerometer: a_W = R (f - b_a) + g.
  if (dt > 0.0) {
    const Eigen::Vector3d a = R * (in.imu.acc_mps2 - x_.tail<3>()) + robot_.gravity;
    x_.head<3>() += dt * x_.segment<3>(3) + 0.5 * dt * dt * a;
    x_.segment<3>(3) += dt * a;
    // P <- F P F^T with F = [I, dt I, A; 0, I, B; 0, 0, I], B = -dt R, A = dt B / 2, by blocks
    // (in place: each block row / column is updated from ones not yet changed).
    const Eigen::Matrix3d B = -dt * R, A = 0.5 * dt * B;
    P_.topRows<3>() += dt * P_.middleRows<3>(3);
    P_.topRows<3>().noalias() += A * P_.bottomRows<3>();
    P_.middleRows<3>(3).noalias() += B * P_.bottomRows<3>();
    P_.leftCols<3>() += dt * P_.middleCols<3>(3);
    P_.leftCols<3>().noalias() += P_.rightCols<3>() * A.transpose();
    P_.middleCols<3>(3).noalias() += P_.rightCols<3>() * B.transpose();
    const double s = cfg_.acceleration_process_std_mps2;
    const double gp = 0.5 * dt * dt * s, gv = dt * s;
    P_.block<3, 3>(0, 0).diagonal().array() += gp * gp;
    P_.block<3, 3>(3, 3).diagonal().array() += gv * gv;
    P_.block<3, 3>(0, 3).diagonal().array() += gp * gv;
    P_.block<3, 3>(3, 0).diagonal().array() += gp * gv;
    if (cfg_.initial_accelerometer_bias_std_mps2 > 0.0) {
      const double wb = cfg_.accelerometer_bias_walk_mps2_per_sqrt_s;
      P_.block<3, 3>(6, 6).diagonal().array() += wb * wb * dt;
    }
  }

  // Kinematics at the predicted state with the measured rates.
  q_.head<3>() = x_.head<3>();
  q_[3] = q.w(), q_[4] = q.x(), q_[5] = q.y(), q_[6] = q.z();
  q_.tail(nj) = in.joint_q;
  v_.head<3>() = x_.segment<3>(3);
  v_.segment<3>(3) = w;
  v_.tail(nj) = in.joint_dq;
  odo_.compute(q_, v_);

  const double g2 = cfg_.gyro_std_radps * cfg_.gyro_std_radps;
  const double e2 = cfg_.joint_velocity_std_radps * cfg_.joint_velocity_std_radps;
  const double alpha =
      cfg_.trust_time_constant_s > 0.0 && dt > 0.0 ? dt / (cfg_.trust_time_constant_s + dt) : 1.0;
  for (int i = 0; i < 2; ++i) {
    out_.wheel_used[i] = false;
    out_.velocity_nis[i] = 0.0;
    if (in.modes[i] == ContactMode::Swing) {
      out_.contact_trust[i] = 0.0;
      continue;
    }
    // Velocity measurement v_B = -J_rest [omega; qdot]: noise of the gyro and the encoders
    // through J_rest, plus the model error.
    const rbd::WheelContact& c = odo_.contact(i);
    Jrest_ = c.J_point.rightCols(nv - 3);
    Jrest_.leftCols<3>() *= std::sqrt(g2);
    Jrest_.rightCols(nj) *= std::sqrt(e2);
    Eigen::Matrix3d Rv;
    Rv.noalias() = Jrest_ * Jrest_.transpose();
    double sm = cfg_.rolling_velocity_std_mps;
    if (in.modes[i] == ContactMode::Object) sm *= cfg_.object_velocity_std_factor;
    Rv.diagonal().array() += sm * sm;
    Eigen::Vector3d y = odo_.baseVelocity(i) - x_.segment<3>(3);
    if (in.modes[i] == ContactMode::Object) y += in.surface_velocity_W[i];
    const Eigen::Matrix3d S = P_.block<3, 3>(3, 3) + Rv;
    const Eigen::Matrix3d Si = S.inverse();
    const double nis = y.dot(Si * y);
    out_.velocity_nis[i] = nis;
    if (!(nis <= cfg_.velocity_gate_chi2)) {
      out_.contact_trust[i] = 0.0;
      continue;
    }
    out_.wheel_used[i] = true;
    out_.contact_trust[i] += alpha * (1.0 - out_.contact_trust[i]);
    const Eigen::Matrix<double, 9, 3> K = P_.middleCols<3>(3) * Si;
    x_ += K * y;
    const Eigen::Matrix<double, 3, 9> HP = P_.middleRows<3>(3);
    P_.noalias() -= K * HP;
    // Contact height: p_B,z + (p_c - p_B)_z = ground height.
    if (in.modes[i] == ContactMode::Ground) {
      const double yh = cfg_.ground_height_m - odo_.contactOffset(i).z() - x_[2];
      const double sh = P_(2, 2) + cfg_.contact_height_std_m * cfg_.contact_height_std_m;
      const Eigen::Matrix<double, 9, 1> Kh = P_.col(2) / sh;
      x_ += Kh * yh;
      const Eigen::Matrix<double, 1, 9> hp = P_.row(2);
      P_.noalias() -= Kh * hp;
    }
  }
  P_ = 0.5 * (P_ + P_.transpose()).eval();

  quat_ = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  t_last_ = in.time_s;
  started_ = true;
  out_.status = EstimatorStatus::Ok;
  out_.state.q.head<3>() = x_.head<3>();
  out_.state.q.segment<4>(3) = quat_;
  out_.state.q.tail(nj) = in.joint_q;
  out_.state.v.head<3>() = x_.segment<3>(3);
  out_.state.v.segment<3>(3) = w;
  out_.state.v.tail(nj) = in.joint_dq;
  out_.variance = P_.diagonal().head<6>();
  out_.gyro_bias_radps = gyro_bias_;
  out_.accelerometer_bias_mps2 = x_.tail<3>();
  out_.accelerometer_bias_variance = P_.diagonal().tail<3>();
  ++out_.steps;
  return out_;
}

}  // namespace pedi
