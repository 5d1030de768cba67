#pragma once
// The limxsdk-lowlevel connection (target pedipulation::tron1_sdk, built only where CMake finds
// the SDK: docs/hardware.md). This header does not include the SDK's.
//
//   pedi::hw::tron1::SdkBridge sdk("10.192.1.2");   // the robot; "127.0.0.1" for a simulator
//   pedi::hw::tron1::RobotState state;  pedi::hw::tron1::ImuData imu;
//   if (sdk.latest(state, imu)) { ... sdk.publish(cmd); }
#include <memory>
#include <string>

#include "pedi/hw/tron1/sdk_types.hpp"

namespace pedi::hw::tron1 {

class SdkBridge {
 public:
  /// limxsdk::PointFoot::getInstance()->init(ip) and the state, IMU and diagnostic
  /// subscriptions. Throws std::runtime_error when init fails or the robot has other than
  /// kNumMotors motors.
  explicit SdkBridge(const std::string& ip = "127.0.0.1");
  ~SdkBridge();
  SdkBridge(const SdkBridge&) = delete;
  SdkBridge& operator=(const SdkBridge&) = delete;

  /// Copies the latest state and IMU sample received on the SDK's threads (a mutex, no
  /// allocation). False until one of each has arrived.
  bool latest(RobotState& state, ImuData& imu) const;
  /// Publishes the command (no allocation: the SDK message is sized at construction).
  bool publish(const RobotCmd& cmd);
  /// The SDK's diagnostic "calibration" reported code 0 (the deployers command only then).
  bool calibrated() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedi::hw::tron1
