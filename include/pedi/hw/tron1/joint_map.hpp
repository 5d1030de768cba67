#pragma once
// The map between the SDK's motor order (sdk_types.hpp: abad, hip, knee, wheel; left, then right)
// and RobotModel::joints() order, by joint name, with a sign per motor (docs/hardware.md).
//
//   const pedi::hw::tron1::JointMap map(robot);        // throws if a motor's joint is missing
//   map.toModel(state.q, q_model);                     // SDK arrays -> joints() order
//   map.toSdk(tau_model, cmd.tau);                     // joints() order -> SDK arrays
//
// model value = sign * SDK value. The project URDF (models/tron1/tron1.urdf) writes the joint
// axes of the upstream URDF that the SDK's robot uses, so every sign is +1 and, as its joints()
// order equals the SDK order, the permutation is the identity; both are kept explicit so that a
// model with another order or axis convention maps the same way.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "pedi/hw/tron1/sdk_types.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi::hw::tron1 {

class JointMap {
 public:
  /// By name from the robot's joints(). Throws std::invalid_argument when a motor's joint
  /// (kMotorNames) is missing, or the robot has other than kNumMotors actuated joints.
  explicit JointMap(const rbd::RobotModel& robot,
                    const std::array<int, kNumMotors>& signs = {1, 1, 1, 1, 1, 1, 1, 1});
  /// Same from the names of the model's joints, in joints() order; signs must be +1 or -1
  /// (std::invalid_argument otherwise).
  explicit JointMap(const std::vector<std::string>& model_joint_names,
                    const std::array<int, kNumMotors>& signs = {1, 1, 1, 1, 1, 1, 1, 1});

  /// joints() index of SDK motor i.
  int modelIndex(int sdk_index) const { return model_index_[sdk_index]; }
  /// SDK motor index of joints() entry j.
  int sdkIndex(int model_index) const { return sdk_index_[model_index]; }
  /// model value = sign(i) * SDK value of motor i.
  int sign(int sdk_index) const { return sign_[sdk_index]; }
  bool isIdentity() const;

  /// SDK array -> joints() order (out must have kNumMotors entries). No allocation.
  void toModel(const MotorArray& sdk, Eigen::Ref<Eigen::VectorXd> model) const;
  /// joints() order -> SDK array (in must have kNumMotors entries). No allocation.
  void toSdk(const Eigen::Ref<const Eigen::VectorXd>& model, MotorArray& sdk) const;
  /// Gains and other magnitudes that do not change sign under the map.
  void toSdkUnsigned(const Eigen::Ref<const Eigen::VectorXd>& model, MotorArray& sdk) const;

 private:
  std::array<int, kNumMotors> model_index_{}, sdk_index_{}, sign_{};
};

}  // namespace pedi::hw::tron1
