#pragma once
// The full-order state (floating base + joints, rbd convention) seen as the TRB state the NMPC
// plans on (docs/control.md, "State mapping").
//
//   pedi::TrbStateMapping map(robot, pedi::TrbParams::tron1(), pedi::WbcConfig::tron1());
//   Eigen::VectorXd x(pedi::trb::kNx);
//   if (map.map(state, x)) nmpc.solve(x, ref, schedule);
//
// The lumped bodies keep the robot's centre of mass and linear momentum: the wheel bodies are
// the wheel centres with the TRB wheel mass, and the TRB torso position is whatever puts the
// three bodies' COM on the robot's COM. So the NMPC balances the real COM, not a rigid point of
// the base (on Tron1 the knee links sit ahead of the axles, and the two differ by ~2 cm).
#include <Eigen/Core>
#include <array>

#include "pedi/model/trb_params.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"

namespace pedi {

class TrbStateMapping {
 public:
  /// Frames and wheel radius come from `frames` (base_frame, wheel_frames). Throws
  /// std::invalid_argument when a frame is missing or the masses disagree with the model's.
  TrbStateMapping(const rbd::RobotModel& robot, const TrbParams& params, const WbcConfig& frames);

  /// Fills x_trb (size trb::kNx) from the full state. Yaw is unwrapped against the previous
  /// call, so a robot spinning in place gets a continuous yaw. Returns false (x_trb untouched)
  /// when the state has the wrong size or is not finite. No allocation.
  bool map(const WbcState& state, Eigen::Ref<Eigen::VectorXd> x_trb);
  /// Forgets the yaw history.
  void reset() { have_yaw_ = false; }

  /// After map(): TRB torso position minus the WBC's tracked torso point (W) [m]. The plan's
  /// torso positions minus this offset are what the WBC tracks.
  const Eigen::Vector3d& torsoPointOffset() const { return torso_offset_W_; }
  /// After map(): the robot's centre of mass and its velocity (W).
  const Eigen::Vector3d& centreOfMass() const { return com_W_; }
  const Eigen::Vector3d& centreOfMassVelocity() const { return com_vel_W_; }

 private:
  const rbd::RobotModel& robot_;
  rbd::RobotData data_;
  TrbParams params_;
  int base_frame_ = -1;
  std::array<int, 2> wheel_frame_{-1, -1};
  std::array<Eigen::Vector3d, 2> wheel_axis_body_;
  Eigen::Vector3d torso_point_in_base_;
  Eigen::Vector3d torso_offset_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_W_ = Eigen::Vector3d::Zero(), com_vel_W_ = Eigen::Vector3d::Zero();
  double last_yaw_ = 0.0;
  bool have_yaw_ = false;
};

/// ZYX Euler angles [roll, pitch, yaw] of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotationFromEulerZyx(const Eigen::Vector3d& rpy);
/// omega_W = eulerRateToWorldOmega(rpy) * d(rpy)/dt.
Eigen::Matrix3d eulerRateToWorldOmega(const Eigen::Vector3d& rpy);

}  // namespace pedi
