#pragma once
// The locomotion controller: NMPC (TRB or TRBO-1D) on top, WBC on the full model below
// (docs/control.md).
//
//   pedi::LocomotionController ctrl(robot, pedi::TrbParams::tron1(), pedi::LocomotionConfig{});
//   ctrl.setCommand(cmd);                         // forward speed, yaw rate, height, pitch, a step
//   // one-thread mode, at the NMPC rate:
//   ctrl.solveNmpc(t, state);  ctrl.activatePlan();   // (a simulation may delay the activation)
//   // every WBC tick:
//   const pedi::WbcCommand& c = ctrl.computeTorques(t, state);   // c.tau, joints() order
//
// Or with the planner on its own thread: startPlannerThread(), then per tick postState() at the
// NMPC rate and computeTorques(); the latest plan is picked up without locks.
//
// With NmpcModel::Trbo1d the NMPC also plans the object's 1-D motion along
// TrbParams::object_axis_W: setObjectPose() feeds the object's measured position (a motion-capture
// stream), setTrajectory() a time-indexed reference whose stage modes say which wheels stand on
// the object and when it sticks or slides (a lifted motion plan; without one the velocity
// command holds the object where it is).
//
// No per-tick call allocates or throws. Failures fall back as documented in docs/control.md:
// an NMPC failure keeps the previous plan (still time-indexed), a WBC failure commands joint
// damping; both are counted in stats().
#include <Eigen/Core>
#include <array>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "pedi/control/trb_plan.hpp"
#include "pedi/control/trb_state_mapping.hpp"
#include "pedi/control/triple_buffer.hpp"
#include "pedi/estimation/object_tracker.hpp"
#include "pedi/model/trb_params.hpp"
#include "pedi/nmpc/nmpc.hpp"
#include "pedi/nmpc/nmpc_trajectory.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"

namespace pedi {

/// One wheel lifts at lift_time_s, moves sideways (in the torso's heading frame) and lands at
/// touchdown_time_s, on the ground or on an object.
struct StepCommand {
  int wheel = -1;  ///< 0 left, 1 right, -1 no step
  double lift_time_s = 0.0, touchdown_time_s = 0.0;
  /// Landing position of the wheel centre relative to its nominal stance position, along the
  /// heading frame's y (left) [m]; it stays there after landing until the next step.
  double lateral_offset_m = 0.0;
  ContactMode landing_mode = ContactMode::Ground;
  double lift_height_m = 0.06;  ///< apex of the wheel centre above its stance height
};

struct LocomotionCommand {
  double forward_speed_mps = 0.0;  ///< along the torso's heading
  double yaw_rate_radps = 0.0;
  double torso_height_offset_m = 0.0;   ///< relative to the stance height
  double torso_pitch_offset_rad = 0.0;  ///< relative to the balanced stance pitch
  StepCommand step;
};

struct LocomotionConfig {
  NmpcConfig nmpc;
  WbcConfig wbc = WbcConfig::tron1();
  double nmpc_rate_hz = 100.0;
  bool use_rti = false;  ///< real-time iterations (prepare + feedback) instead of full solves
  /// Before lift-off the torso reference moves over this time [s] to where the three bodies'
  /// COM is above the stance wheel, and back after touchdown (the NMPC previews it).
  double support_shift_time_s = 1.2;
  /// The COM stays over the stance wheel this long before lift-off and after touchdown [s].
  double support_hold_time_s = 0.3;
  /// What each wheel stands on at the start ([0] left): Object puts it on the object's top
  /// (NmpcLimits::object_top_height) in the velocity command's schedule until a step moves it.
  std::array<ContactMode, 2> initial_wheel_modes{ContactMode::Ground, ContactMode::Ground};
  /// TRBO-1D: the filter of the object's position samples (its axis is overwritten by
  /// TrbParams::object_axis_W).
  ObjectTrackerConfig object_tracker;

  /// Tron1 defaults: TRB NMPC warm-started without shifting (it runs faster than its dt),
  /// at most 20 iterations per solve.
  static LocomotionConfig tron1();
};

struct LocomotionStats {
  long nmpc_solves = 0;
  long nmpc_failures = 0;  ///< solves whose plan was not used (the previous plan was kept)
  long wbc_ticks = 0;
  long wbc_failures = 0;        ///< ticks on the WBC's damping fallback
  long plan_expired_ticks = 0;  ///< ticks past the end of the active plan (holding its end)
  long no_plan_ticks = 0;       ///< ticks before any plan: damping
  NmpcStatus last_nmpc_status = NmpcStatus::NotPrepared;
  int last_nmpc_iterations = 0;
  double last_nmpc_solve_time_s = 0.0;
};

class LocomotionController {
 public:
  /// Throws std::invalid_argument for an invalid configuration (construction only). The NMPC
  /// model (config.nmpc.model) is Trb or Trbo1d.
  LocomotionController(const rbd::RobotModel& robot, const TrbParams& params,
                       const LocomotionConfig& config = LocomotionConfig::tron1());
  ~LocomotionController();
  LocomotionController(const LocomotionController&) = delete;
  LocomotionController& operator=(const LocomotionController&) = delete;

  void setCommand(const LocomotionCommand& command) { cmd_ = command; }
  const LocomotionCommand& command() const { return cmd_; }
  /// True with the TRBO-1D NMPC (object state in the plan).
  bool plansObject() const { return cfg_.nmpc.model == NmpcModel::Trbo1d; }

  /// TRBO-1D: one sample of the object's position (W) at time t, e.g. the motion-capture stream.
  /// Until two samples have arrived the NMPC reports InvalidState and the controller holds its
  /// fallback. No allocation.
  void setObjectPose(double t, const Eigen::Vector3d& p_object_W);
  const ObjectTracker& objectTracker() const { return tracker_; }

  /// A time-indexed NMPC reference (states of the NMPC's model; Trbo1d: its stage modes carry
  /// the wheels' contact and the object's stick / slip): while set, it replaces the velocity
  /// command's reference and schedule. Returns false (nothing changed) when
  /// NmpcTrajectory::check fails or a stage mode is one the NMPC rejects. Copies the
  /// trajectory (it may allocate: call it between ticks, not inside one); the planner side
  /// picks it up at its next solve, so it may be called while the planner thread runs.
  bool setTrajectory(const NmpcTrajectory& trajectory);
  /// Back to the velocity command.
  void clearTrajectory();
  const LocomotionConfig& config() const { return cfg_; }
  const rbd::RobotModel& robot() const { return robot_; }

  /// One-thread mode: runs the NMPC from `state` at time t; the plan becomes the WBC's after
  /// activatePlan(). Returns the NMPC's solution.
  const NmpcSolution& solveNmpc(double t, const WbcState& state);
  /// One-thread mode: the plan of the last solveNmpc() becomes the active one (if it succeeded).
  void activatePlan();

  /// Every WBC tick: evaluates the active plan at t and solves the WBC.
  const WbcCommand& computeTorques(double t, const WbcState& state);

  /// Threaded mode: the NMPC runs on its own thread on the states posted by postState().
  void startPlannerThread();
  void stopPlannerThread();
  /// Threaded mode: hands the state to the planner thread (call at the NMPC rate).
  void postState(double t, const WbcState& state);

  const LocomotionStats& stats() const { return stats_; }
  /// The plan the WBC evaluates (updated at the next computeTorques() after a hand-over).
  const TrbPlan& activePlan() const { return plans_->front(); }
  const WbcReference& wbcReference() const { return wbc_ref_; }
  const Nmpc& nmpc() const { return *nmpc_; }
  const Wbc& wbc() const { return *wbc_; }
  const TrbParams& params() const { return params_; }
  /// The reference and schedule of the last NMPC solve (planner side).
  const NmpcReference& nmpcReference() const { return ref_; }
  const ContactSchedule& nmpcSchedule() const { return schedule_; }
  /// The TRB state of the last NMPC solve.
  const Eigen::VectorXd& lastTrbState() const { return x0_; }

 private:
  struct ObjectState {
    bool valid = false;
    double s_m = 0.0, sdot_mps = 0.0;
  };
  struct PlannerInput {
    double t = 0.0;
    WbcState state;
    LocomotionCommand command;
    ObjectState object;
  };
  void plan(double t, const WbcState& state, const LocomotionCommand& cmd,
            const ObjectState& object);
  ObjectState objectState() const;
  void buildReference(double t, const LocomotionCommand& cmd);
  void plannerLoop();
  void holdPose(const WbcState& state);

  const rbd::RobotModel& robot_;
  TrbParams params_;
  LocomotionConfig cfg_;
  std::unique_ptr<Nmpc> nmpc_;
  std::unique_ptr<Wbc> wbc_;
  TrbStateMapping mapping_;       ///< planner side
  TrbStateMapping mapping_hold_;  ///< WBC side (before the first plan)
  LocomotionCommand cmd_;
  NmpcReference ref_;
  ContactSchedule schedule_;
  Eigen::VectorXd x0_, x_hold_;
  Eigen::VectorXd x_trb_;  ///< the mapped TRB state (TRBO-1D: before the object is inserted)
  ObjectTracker tracker_;  ///< WBC side (fed by setObjectPose)
  /// Per reference stage: what buildReference added to the torso and wheel positions.
  std::vector<Eigen::Matrix<double, 9, 1>> shift_;
  std::unique_ptr<TripleBuffer<TrbPlan>> plans_;                ///< planner -> WBC
  std::unique_ptr<TripleBuffer<PlannerInput>> inputs_;          ///< WBC tick -> planner thread
  std::unique_ptr<TripleBuffer<NmpcTrajectory>> trajectories_;  ///< caller -> planner
  bool pending_ok_ = false;
  // Where each wheel stands outside a step: lateral offset from its nominal stance position
  // (heading-frame y), height of its surface, and its mode (planner side only).
  std::array<double, 2> stance_offset_m_{0.0, 0.0};
  std::array<double, 2> stance_height_m_{0.0, 0.0};
  std::array<ContactMode, 2> stance_mode_{ContactMode::Ground, ContactMode::Ground};
  WbcReference wbc_ref_;
  LocomotionStats stats_;
  std::atomic<long> planner_solves_{0}, planner_failures_{0};
  std::atomic<int> last_status_{0}, last_iterations_{0};
  std::atomic<double> last_solve_time_s_{0.0};
  std::atomic<bool> stop_{false};
  std::thread planner_;
};

}  // namespace pedi
