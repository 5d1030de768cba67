// Compiled only against limxsdk-lowlevel (cmake/PediLimxSdk.cmake). Written to the SDK API of
// docs/tron1.md sec. 7: limxsdk::PointFoot::getInstance(), init(ip), getMotorNumber(),
// subscribeRobotState / subscribeImuData / subscribeDiagnosticValue (callbacks on an SDK thread,
// shared pointers to const messages), publishRobotCmd(const RobotCmd&).
#include "pedi/hw/tron1/sdk_bridge.hpp"

#include <limxsdk/pointfoot.h>

#include <atomic>
#include <mutex>
#include <stdexcept>

namespace pedi::hw::tron1 {

struct SdkBridge::Impl {
  limxsdk::PointFoot* robot = nullptr;
  mutable std::mutex mutex;
  RobotState state;
  ImuData imu;
  bool have_state = false, have_imu = false;
  std::atomic<bool> calibrated{false};
  limxsdk::RobotCmd msg{kNumMotors};
};

namespace {

template <class Vec>
void copyIn(const Vec& v, MotorArray& a) {
  for (int i = 0; i < kNumMotors && i < static_cast<int>(v.size()); ++i) a[i] = v[i];
}

}  // namespace

SdkBridge::SdkBridge(const std::string& ip) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.robot = limxsdk::PointFoot::getInstance();
  if (!im.robot || !im.robot->init(ip))
    throw std::runtime_error("hw::tron1::SdkBridge: limxsdk init(" + ip + ") failed");
  if (static_cast<int>(im.robot->getMotorNumber()) != kNumMotors)
    throw std::runtime_error("hw::tron1::SdkBridge: the robot reports " +
                             std::to_string(im.robot->getMotorNumber()) + " motors, not 8");
  for (int i = 0; i < kNumMotors; ++i) im.msg.motor_names[i] = kMotorNames[i];
  Impl* p = impl_.get();
  im.robot->subscribeRobotState([p](const limxsdk::RobotStateConstPtr& s) {
    std::lock_guard<std::mutex> lock(p->mutex);
    p->state.stamp = s->stamp;
    copyIn(s->tau, p->state.tau);
    copyIn(s->q, p->state.q);
    copyIn(s->dq, p->state.dq);
    p->have_state = true;
  });
  im.robot->subscribeImuData([p](const limxsdk::ImuDataConstPtr& d) {
    std::lock_guard<std::mutex> lock(p->mutex);
    p->imu.stamp = d->stamp;
    for (int k = 0; k < 3; ++k) {
      p->imu.acc[k] = d->acc[k];
      p->imu.gyro[k] = d->gyro[k];
    }
    for (int k = 0; k < 4; ++k) p->imu.quat[k] = d->quat[k];
    p->have_imu = true;
  });
  im.robot->subscribeDiagnosticValue([p](const limxsdk::DiagnosticValueConstPtr& d) {
    if (d->name == "calibration") p->calibrated = (d->code == 0);
  });
}

SdkBridge::~SdkBridge() = default;

bool SdkBridge::latest(RobotState& state, ImuData& imu) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_state || !impl_->have_imu) return false;
  state = impl_->state;
  imu = impl_->imu;
  return true;
}

bool SdkBridge::publish(const RobotCmd& cmd) {
  limxsdk::RobotCmd& m = impl_->msg;
  m.stamp = cmd.stamp;
  for (int i = 0; i < kNumMotors; ++i) {
    m.mode[i] = cmd.mode[i];
    m.q[i] = cmd.q[i];
    m.dq[i] = cmd.dq[i];
    m.tau[i] = cmd.tau[i];
    m.Kp[i] = cmd.Kp[i];
    m.Kd[i] = cmd.Kd[i];
  }
  return impl_->robot->publishRobotCmd(m);
}

bool SdkBridge::calibrated() const { return impl_->calibrated; }

}  // namespace pedi::hw::tron1
