#pragma once
// The scooting experiment in MuJoCo (paper Sec. VI-B, Fig. 1b): Tron1 with both wheels on a
// free board (scene_scooting_board.xml), the TRBO-1D locomotion controller tracking the planner's
// accelerate-brake cycles lifted to NMPC references, the board's pose streamed as by motion
// capture (docs/planner.md, "Closed loop").
//
//   pedi::sim::ScootingRun run(robot, pedi::sim::ScootingRunConfig{});
//   if (!run.plan().ok()) return;                       // the planner's status and message
//   const pedi::sim::ScootingResult& r = run.run([](const pedi::sim::ScootingSample& s) { ... });
//   std::printf("%.3f m over %d cycles\n", r.total_displacement_m, r.cycles);
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/planner/plan_lifting.hpp"
#include "pedi/planner/scooting_cycles.hpp"
#include "pedi/planner/scooting_planner.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "pedi/sim/mujoco_sim.hpp"

namespace pedi::sim {

struct ScootingRunConfig {
  int cycles = 8;
  /// A scene with a free body "object" (a 0.03 m thick box board) and the Table I friction
  /// pairs; the board is centred under the wheels.
  std::string scene = "scene_scooting_board.xml";
  double board_mass_kg = 4.0;  ///< the scene's board gets this mass (and the plan)
  /// One cycle: phases, limits and weights (its params and x_init are filled from the robot
  /// and the measured start).
  ScootingProblem cycle = ScootingProblem::scootingCycle();
  ScootingPlannerOptions planner;
  double settle_s = 1.0;                     ///< standing on the board before the plan starts
  double tail_s = 1.0;                       ///< after the last cycle
  double object_position_noise_std_m = 0.0;  ///< of the 250 Hz board-pose stream
  /// Re-plan the remaining cycles from the measured state at every cycle start (warm-started);
  /// a failed re-plan keeps the current trajectory.
  bool replan_each_cycle = false;
  double sample_rate_hz = 250.0;                            ///< of the ScootingSample callback
  LocomotionConfig controller = LocomotionConfig::tron1();  ///< model etc. are overwritten
  ClosedLoopConfig loop;                                    ///< object stream is overwritten
};

/// One logged instant. Forces are the contact forces ON THE ROBOT'S WHEELS from the board,
/// both wheels together (W); x_o is the board's displacement along the slide axis since the
/// plan started.
struct ScootingSample {
  double t_s = 0.0;
  int cycle = 0;              ///< 1-based; 0 before the plan, cycles + 1 after it
  bool planned_slip = false;  ///< the plan's object mode at t
  Eigen::Vector3d lambda_measured_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d lambda_planned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d lambda_nmpc_N = Eigen::Vector3d::Zero();  ///< the active NMPC plan's at t
  double x_o_measured_m = 0.0, x_o_planned_m = 0.0;
  double v_o_measured_mps = 0.0;
  double torso_height_m = 0.0, torso_pitch_rad = 0.0, torso_speed_mps = 0.0;
};

struct ScootingResult {
  int cycles = 0;
  std::vector<double> displacement_m;          ///< measured, per cycle
  std::vector<double> planned_displacement_m;  ///< per cycle, as first planned
  double total_displacement_m = 0.0;
  double planned_total_m = 0.0;
  bool fell = false;  ///< torso tilt above 0.6 rad or height below 0.5 m at some point
  /// Smallest distance of a wheel's footprint (centre, half its width sideways) to the board's
  /// edge over the run [m]; negative: a wheel went over the edge.
  double wheel_edge_margin_min_m = 0.0;
  // The mechanism, from the measured forces on the wheels (both together):
  double brake_forward_force_peak_N =
      0.0;  ///< max of the force the wheels push the board forward with, in slip phases
  double brake_forward_force_mean_N = 0.0;  ///< its mean over the planned slip phases
  double lambda_z_static_N = 0.0;           ///< mean normal force while settling (before the plan)
  double lambda_z_brake_mean_N = 0.0;       ///< mean normal force over the planned slip phases
  double lambda_z_accel_mean_N = 0.0;       ///< mean normal force over the planned stick phases
  double board_sliding_fraction_in_slip = 0.0;   ///< of the slip-phase samples with |v_o| > 2 cm/s
  double board_sliding_fraction_in_stick = 0.0;  ///< same in the stick phases
  int replans = 0, replan_failures = 0;
  double replan_time_max_s = 0.0;
  LocomotionStats controller;
  double wall_time_s = 0.0, sim_time_s = 0.0;
};

class ScootingRun {
 public:
  /// Builds the scene, the controller and the runner, lets the robot settle on the board
  /// (settle_s) and plans the cycles from the measured state. `robot` must outlive the run.
  /// Throws std::invalid_argument for a bad configuration.
  ScootingRun(const rbd::RobotModel& robot, const ScootingRunConfig& config);
  ~ScootingRun();

  /// The planned cycles (status Solved or why not); run() needs a solved plan.
  const ScootingPlan& plan() const { return cycles_.plan; }
  const ScootingCycles& plannedCycles() const { return cycles_; }
  const NmpcTrajectory& trajectory() const { return trajectory_; }
  double planStartTime() const { return t_plan_; }
  double cycleDuration() const { return cycle_duration_s_; }

  /// Runs the plan in closed loop; `each` (optional) at sample_rate_hz, `progress` (optional)
  /// once per cycle with the cycle's number. Returns the figures (also result()).
  const ScootingResult& run(const std::function<void(const ScootingSample&)>& each = {},
                            const std::function<void(int, const ScootingResult&)>& progress = {});
  const ScootingResult& result() const { return result_; }
  MujocoSim& sim() { return *sim_; }
  LocomotionController& controller() { return *ctrl_; }

 private:
  void sample(ScootingSample& s) const;
  bool replan(int next_cycle);

  ScootingRunConfig cfg_;
  TrbParams params_;
  std::unique_ptr<MujocoSim> sim_;
  std::unique_ptr<LocomotionController> ctrl_;
  std::unique_ptr<ClosedLoopRunner> loop_;
  ScootingPlanner planner_;
  ScootingCycles cycles_;
  NmpcTrajectory trajectory_;
  SagittalFrame frame_;
  double t_plan_ = 0.0, cycle_duration_s_ = 0.0, s_o0_ = 0.0, lambda_z_static_ = 0.0;
  ScootingResult result_;
};

}  // namespace pedi::sim
