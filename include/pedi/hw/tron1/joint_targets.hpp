#pragma once
// What a controller asks of the joints for one tick, in RobotModel::joints() order: a
// feed-forward torque and, optionally, PD targets (docs/hardware.md). The drive applies
//   tau = kp (q_des - q) + kd (dq_des - dq) + tau_ff.
#include <Eigen/Core>

namespace pedi::hw::tron1 {

struct JointTargets {
  Eigen::VectorXd tau_ff;  ///< [N m], required
  /// Optional: an empty vector means zeros (no PD term unless kp / kd are given).
  Eigen::VectorXd q_des, dq_des, kp, kd;
};

}  // namespace pedi::hw::tron1
