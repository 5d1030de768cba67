#pragma once
// Controller output -> SDK command, and SDK state + IMU -> the state estimator's input
// (docs/hardware.md). None allocates (once `in`'s joint vectors have the right size) or throws;
// a size mismatch returns false and leaves the command untouched.
//
//   const pedi::hw::tron1::JointMap map(robot);
//   pedi::hw::tron1::toEstimatorInput(map, state, imu, origin_ns, est_in);   // est_in.modes: yours
//   const pedi::EstimatorOutput& est = estimator.update(est_in);
//   const pedi::WbcCommand& c = ctrl.computeTorques(est_in.time_s, est.state);
//   pedi::hw::tron1::toRobotCmd(map, c.tau, state.stamp, cmd);               // torque only
//   guard.apply(state, imu, cmd);                                            // then publish cmd
#include <Eigen/Core>
#include <cstdint>

#include "pedi/estimation/estimator_io.hpp"
#include "pedi/hw/tron1/joint_map.hpp"
#include "pedi/hw/tron1/joint_targets.hpp"
#include "pedi/hw/tron1/sdk_types.hpp"

namespace pedi::hw::tron1 {

/// Feed-forward torque and optional PD targets -> RobotCmd (mode TorquePositionHybrid on every
/// motor, stamp = stamp_ns). Empty optional vectors give zeros. False on wrong sizes.
bool toRobotCmd(const JointMap& map, const JointTargets& targets, std::uint64_t stamp_ns,
                RobotCmd& cmd) noexcept;
/// Torque only (q, dq, Kp, Kd zero): what WbcCommand::tau is.
bool toRobotCmd(const JointMap& map, const Eigen::Ref<const Eigen::VectorXd>& tau_ff,
                std::uint64_t stamp_ns, RobotCmd& cmd) noexcept;

/// RobotState + ImuData -> EstimatorInput: time_s = (state.stamp - origin_ns) 1e-9 (signed),
/// the joints in joints() order, the IMU as it comes (both use w, x, y, z and the IMU frame).
/// in.modes is left to the caller (the contact schedule). Resizes the joint vectors when their
/// size is wrong (an allocation on the first call only).
void toEstimatorInput(const JointMap& map, const RobotState& state, const ImuData& imu,
                      std::uint64_t origin_ns, EstimatorInput& in);

/// The joint readings of a RobotState in joints() order (kNumMotors entries each).
void toModelJoints(const JointMap& map, const RobotState& state, Eigen::Ref<Eigen::VectorXd> q,
                   Eigen::Ref<Eigen::VectorXd> dq) noexcept;

}  // namespace pedi::hw::tron1
