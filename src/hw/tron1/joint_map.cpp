#include "pedi/hw/tron1/joint_map.hpp"

#include <cassert>
#include <stdexcept>

namespace pedi::hw::tron1 {
namespace {

std::vector<std::string> jointNames(const rbd::RobotModel& robot) {
  std::vector<std::string> names;
  names.reserve(robot.joints().size());
  for (const rbd::Joint& j : robot.joints()) names.push_back(j.name);
  return names;
}

}  // namespace

JointMap::JointMap(const rbd::RobotModel& robot, const std::array<int, kNumMotors>& signs)
    : JointMap(jointNames(robot), signs) {}

JointMap::JointMap(const std::vector<std::string>& names,
                   const std::array<int, kNumMotors>& signs) {
  if (static_cast<int>(names.size()) != kNumMotors)
    throw std::invalid_argument("hw::tron1::JointMap: the model has " +
                                std::to_string(names.size()) + " actuated joints, Tron1 " +
                                std::to_string(kNumMotors));
  for (int i = 0; i < kNumMotors; ++i) {
    if (signs[i] != 1 && signs[i] != -1)
      throw std::invalid_argument("hw::tron1::JointMap: sign of motor " + std::to_string(i) + " (" +
                                  kMotorNames[i] + ") must be +1 or -1");
    int found = -1;
    for (int j = 0; j < kNumMotors; ++j)
      if (names[j] == kMotorNames[i]) found = j;
    if (found < 0)
      throw std::invalid_argument(std::string("hw::tron1::JointMap: the model has no joint '") +
                                  kMotorNames[i] + "' (SDK motor " + std::to_string(i) + ")");
    model_index_[i] = found;
    sdk_index_[found] = i;
    sign_[i] = signs[i];
  }
}

bool JointMap::isIdentity() const {
  for (int i = 0; i < kNumMotors; ++i)
    if (model_index_[i] != i || sign_[i] != 1) return false;
  return true;
}

void JointMap::toModel(const MotorArray& sdk, Eigen::Ref<Eigen::VectorXd> model) const {
  assert(model.size() == kNumMotors);
  for (int i = 0; i < kNumMotors; ++i)
    model[model_index_[i]] = sign_[i] * static_cast<double>(sdk[i]);
}

void JointMap::toSdk(const Eigen::Ref<const Eigen::VectorXd>& model, MotorArray& sdk) const {
  assert(model.size() == kNumMotors);
  for (int i = 0; i < kNumMotors; ++i)
    sdk[i] = static_cast<float>(sign_[i] * model[model_index_[i]]);
}

void JointMap::toSdkUnsigned(const Eigen::Ref<const Eigen::VectorXd>& model,
                             MotorArray& sdk) const {
  assert(model.size() == kNumMotors);
  for (int i = 0; i < kNumMotors; ++i) sdk[i] = static_cast<float>(model[model_index_[i]]);
}

}  // namespace pedi::hw::tron1
