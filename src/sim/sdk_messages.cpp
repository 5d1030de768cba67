#include "pedi/sim/sdk_messages.hpp"

#include <cmath>

namespace pedi::sim {

void senseAsSdk(MujocoSim& sim, const hw::tron1::JointMap& map, std::uint64_t epoch_ns,
                hw::tron1::RobotState& state, hw::tron1::ImuData& imu) {
  const SensorReading& r = sim.sense();
  const auto stamp = epoch_ns + static_cast<std::uint64_t>(std::llround(r.time_s * 1e9));
  state.stamp = imu.stamp = stamp;
  map.toSdk(r.q, state.q);
  map.toSdk(r.dq, state.dq);
  map.toSdk(r.tau, state.tau);
  for (int k = 0; k < 4; ++k) imu.quat[k] = static_cast<float>(r.imu.quat_wxyz[k]);
  for (int k = 0; k < 3; ++k) {
    imu.gyro[k] = static_cast<float>(r.imu.gyro_radps[k]);
    imu.acc[k] = static_cast<float>(r.imu.acc_mps2[k]);
  }
}

void toJointCommand(const hw::tron1::JointMap& map, const hw::tron1::RobotCmd& cmd,
                    JointCommand& jc) {
  map.toModel(cmd.tau, jc.tau_ff);
  map.toModel(cmd.q, jc.q_des);
  map.toModel(cmd.dq, jc.dq_des);
  for (int i = 0; i < hw::tron1::kNumMotors; ++i) {
    jc.kp[map.modelIndex(i)] = cmd.Kp[i];
    jc.kd[map.modelIndex(i)] = cmd.Kd[i];
  }
}

}  // namespace pedi::sim
