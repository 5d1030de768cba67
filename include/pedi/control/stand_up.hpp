#pragma once
// Stand-up from a crouch (docs/control.md): after power-on the locomotion controller holds the
// torso at the crouch height, then raises it to the stance height.
//
//   pedi::StandUp up;                                           // StandUpConfig{}
//   up.start(t0, pedi::crouchHeightOffset(robot, q, "wheel_L_Link"));   // at power-on
//   // every tick:
//   cmd.torso_height_offset_m = up.heightOffset(t);
//   ctrl.setCommand(cmd);
//
// The hold phase covers the safety layer's soft start (hw::tron1::SafetyConfig::soft_start_s,
// which ramps the controller's torques in): keep hold_s at least as long.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "pedi/rbd/robot_model.hpp"

namespace pedi {

struct StandUpConfig {
  double hold_s = 0.5;  ///< the crouch height is held this long from start()
  double rise_s = 2.0;  ///< then the offset goes linearly to 0 over this time
  /// The deepest crouch accepted [m] (Tron1 at hip 0.4, knee 1.2 rad: -0.265).
  double min_offset_m = -0.35;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

enum class StandUpPhase : std::uint8_t { NotStarted, Hold, Rise, Standing };
const char* toString(StandUpPhase phase);

class StandUp {
 public:
  /// Throws std::invalid_argument for an invalid configuration.
  explicit StandUp(const StandUpConfig& config = {});

  /// Starts at time t0 from `offset_m` below (negative) the stance height. A non-finite offset
  /// is taken as 0 (stand where it is), one outside [min_offset_m, 0] is clamped; both return
  /// false.
  bool start(double t0_s, double offset_m);

  /// The torso height offset at t: the start offset while holding, rising linearly to 0, then
  /// 0. Before start(): 0. No allocation, no exceptions.
  double heightOffset(double t_s) const;
  StandUpPhase phase(double t_s) const;
  const StandUpConfig& config() const { return cfg_; }

 private:
  StandUpConfig cfg_;
  bool started_ = false;
  double t0_s_ = 0.0, offset_m_ = 0.0;
};

/// The base's height above the wheel centre at q minus that at the standing pose (joints at 0):
/// the torso_height_offset_m that holds the robot where it is (negative in a crouch). A
/// start-up call: it allocates its kinematics workspace, and throws for a missing frame.
double crouchHeightOffset(const rbd::RobotModel& robot, const Eigen::VectorXd& q,
                          const std::string& wheel_frame);

}  // namespace pedi
