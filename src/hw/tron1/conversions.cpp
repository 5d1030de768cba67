#include "pedi/hw/tron1/conversions.hpp"

namespace pedi::hw::tron1 {
namespace {

bool optionalOk(const Eigen::VectorXd& v) { return v.size() == 0 || v.size() == kNumMotors; }

}  // namespace

bool toRobotCmd(const JointMap& map, const JointTargets& t, std::uint64_t stamp_ns,
                RobotCmd& cmd) noexcept {
  if (t.tau_ff.size() != kNumMotors || !optionalOk(t.q_des) || !optionalOk(t.dq_des) ||
      !optionalOk(t.kp) || !optionalOk(t.kd))
    return false;
  cmd.stamp = stamp_ns;
  cmd.mode.fill(static_cast<std::uint8_t>(MotorMode::TorquePositionHybrid));
  map.toSdk(t.tau_ff, cmd.tau);
  if (t.q_des.size())
    map.toSdk(t.q_des, cmd.q);
  else
    cmd.q.fill(0.0f);
  if (t.dq_des.size())
    map.toSdk(t.dq_des, cmd.dq);
  else
    cmd.dq.fill(0.0f);
  if (t.kp.size())
    map.toSdkUnsigned(t.kp, cmd.Kp);
  else
    cmd.Kp.fill(0.0f);
  if (t.kd.size())
    map.toSdkUnsigned(t.kd, cmd.Kd);
  else
    cmd.Kd.fill(0.0f);
  return true;
}

bool toRobotCmd(const JointMap& map, const Eigen::Ref<const Eigen::VectorXd>& tau_ff,
                std::uint64_t stamp_ns, RobotCmd& cmd) noexcept {
  if (tau_ff.size() != kNumMotors) return false;
  cmd.stamp = stamp_ns;
  cmd.mode.fill(static_cast<std::uint8_t>(MotorMode::TorquePositionHybrid));
  map.toSdk(tau_ff, cmd.tau);
  cmd.q.fill(0.0f);
  cmd.dq.fill(0.0f);
  cmd.Kp.fill(0.0f);
  cmd.Kd.fill(0.0f);
  return true;
}

void toModelJoints(const JointMap& map, const RobotState& state, Eigen::Ref<Eigen::VectorXd> q,
                   Eigen::Ref<Eigen::VectorXd> dq) noexcept {
  map.toModel(state.q, q);
  map.toModel(state.dq, dq);
}

void toEstimatorInput(const JointMap& map, const RobotState& state, const ImuData& imu,
                      std::uint64_t origin_ns, EstimatorInput& in) {
  // Signed difference of the unsigned stamps, then seconds (a double holds ns exactly up to
  // 2^53 ns, about 104 days after the origin).
  const auto dt_ns = static_cast<std::int64_t>(state.stamp - origin_ns);
  in.time_s = static_cast<double>(dt_ns) * 1e-9;
  if (in.joint_q.size() != kNumMotors) in.joint_q.resize(kNumMotors);
  if (in.joint_dq.size() != kNumMotors) in.joint_dq.resize(kNumMotors);
  toModelJoints(map, state, in.joint_q, in.joint_dq);
  for (int k = 0; k < 4; ++k) in.imu.quat_wxyz[k] = imu.quat[k];
  for (int k = 0; k < 3; ++k) {
    in.imu.gyro_radps[k] = imu.gyro[k];
    in.imu.acc_mps2[k] = imu.acc[k];
  }
}

}  // namespace pedi::hw::tron1
