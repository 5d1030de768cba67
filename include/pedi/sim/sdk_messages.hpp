#pragma once
// The MuJoCo robot in the SDK's messages, as LimX's simulators present it through the SDK:
// encoders and IMU as RobotState + ImuData (SDK order, float, ns stamps), a RobotCmd as the
// drive law's JointCommand.
#include <cstdint>

#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/hw/tron1/sdk_types.hpp"
#include "pedi/sim/mujoco_sim.hpp"

namespace pedi::sim {

/// What the simulated robot senses now, stamped epoch_ns + simulated time. No allocation.
void senseAsSdk(MujocoSim& sim, const hw::tron1::JointMap& map, std::uint64_t epoch_ns,
                hw::tron1::RobotState& state, hw::tron1::ImuData& imu);

/// A RobotCmd as the simulator's drive law takes it (joints() order; jc sized numJoints()).
/// The mode is ignored (both LimX simulators apply the hybrid law whatever the mode).
void toJointCommand(const hw::tron1::JointMap& map, const hw::tron1::RobotCmd& cmd,
                    JointCommand& jc);

}  // namespace pedi::sim
