#include "pedi/control/trb_state_mapping.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "pedi/model/trb_index.hpp"
#include "pedi/rbd/algorithms.hpp"

namespace pedi {

Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

Eigen::Matrix3d rotationFromEulerZyx(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d eulerRateToWorldOmega(const Eigen::Vector3d& rpy) {
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix3d E;
  E << cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0;
  return E;
}

TrbStateMapping::TrbStateMapping(const rbd::RobotModel& robot, const TrbParams& params,
                                 const WbcConfig& frames)
    : robot_(robot),
      data_(robot),
      params_(params),
      torso_point_in_base_(frames.torso_point_in_base) {
  base_frame_ = robot.frameId(frames.base_frame);
  for (int i = 0; i < 2; ++i) {
    wheel_frame_[i] = robot.frameId(frames.wheel_frames[i]);
    const rbd::Frame& f = robot.frames()[wheel_frame_[i]];
    const rbd::Body& b = robot.bodies()[f.body];
    if (b.type != rbd::JointType::kRevolute && b.type != rbd::JointType::kContinuous)
      throw std::invalid_argument("TrbStateMapping: wheel frame '" + frames.wheel_frames[i] +
                                  "' is not moved by a revolute joint");
    wheel_axis_body_[i] = f.placement.R.transpose() * b.axis;
  }
  const double m_trb = params.totalMass(), m_robot = robot.totalMass();
  if (!(std::abs(m_trb - m_robot) <= 1e-3 * m_robot))
    throw std::invalid_argument("TrbStateMapping: the TRB masses (" + std::to_string(m_trb) +
                                " kg) differ from the robot's (" + std::to_string(m_robot) +
                                " kg)");
}

bool TrbStateMapping::map(const WbcState& s, Eigen::Ref<Eigen::VectorXd> x) {
  if (s.q.size() != robot_.nq() || s.v.size() != robot_.nv() || x.size() != trb::kNx ||
      !s.q.allFinite() || !s.v.allFinite())
    return false;
  rbd::forwardKinematics(robot_, data_, s.q, s.v);
  // Robot COM and its velocity from the bodies (no mass matrix needed).
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero(), p = Eigen::Vector3d::Zero();
  for (int b = 0; b < robot_.numBodies(); ++b) {
    const double mb = robot_.bodies()[b].inertial.mass;
    const Eigen::Vector3d& c = data_.com_W[b];
    const rbd::Vector6d& V = data_.vel[b];  // about the world origin
    m += mb;
    h += mb * c;
    p += mb * (V.head<3>() + V.tail<3>().cross(c));
  }
  com_W_ = h / m;
  com_vel_W_ = p / m;

  const rbd::Placement X = rbd::framePlacement(robot_, data_, base_frame_);
  const Eigen::Vector3d omega_W = X.R * s.v.segment<3>(3);
  Eigen::Vector3d rpy = eulerZyxFromRotation(X.R);
  if (have_yaw_) rpy.z() = last_yaw_ + std::remainder(rpy.z() - last_yaw_, 2.0 * M_PI);
  last_yaw_ = rpy.z();
  have_yaw_ = true;
  const Eigen::Vector3d rpy_dot = eulerRateToWorldOmega(rpy).partialPivLu().solve(omega_W);

  const double mw = params_.wheel_mass_kg, mt = params_.torso_mass_kg, M = params_.totalMass();
  Eigen::Vector3d sum_pw = Eigen::Vector3d::Zero(), sum_vw = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    const rbd::Placement Xw = rbd::framePlacement(robot_, data_, wheel_frame_[i]);
    const rbd::Vector6d Vw = rbd::frameVelocity(robot_, data_, wheel_frame_[i]);
    const Eigen::Vector3d axis_W = Xw.R * wheel_axis_body_[i];
    x.segment<3>(trb::wheelPos(i)) = Xw.p;
    x.segment<3>(trb::kVel + trb::wheelPos(i)) = Vw.head<3>();
    const rbd::Joint& jt =
        robot_.joints()[robot_.bodies()[robot_.frames()[wheel_frame_[i]].body].joint];
    x[trb::wheelAngle(i)] = s.q[jt.idx_q];
    x[trb::kVel + trb::wheelAngle(i)] = Vw.tail<3>().dot(axis_W);  // absolute spin rate
    sum_pw += Xw.p;
    sum_vw += Vw.head<3>();
  }
  x.segment<3>(trb::kTorsoPos) = (M * com_W_ - mw * sum_pw) / mt;
  x.segment<3>(trb::kVel + trb::kTorsoPos) = (M * com_vel_W_ - mw * sum_vw) / mt;
  x.segment<3>(trb::kTorsoEuler) = rpy;
  x.segment<3>(trb::kVel + trb::kTorsoEuler) = rpy_dot;
  torso_offset_W_ = x.segment<3>(trb::kTorsoPos) - X.act(torso_point_in_base_);
  return true;
}

}  // namespace pedi
