#pragma once
// A scooting plan (sagittal TRBO, both wheels lumped) or a lateral-slide plan (frontal TRBO)
// lifted to a TRB / TRBO-1D NMPC reference and contact schedule (docs/planner.md, "Lifting to
// the NMPC"), and the inverse maps of a TRBO-1D state onto the planners' planar states (to
// re-plan from the measured state).
//
//   pedi::SagittalFrame frame{origin_W, yaw};                // where the plan's x-z plane lies
//   pedi::NmpcTrajectory ref;
//   if (pedi::liftScootingPlan(plan, problem, frame, pedi::NmpcModel::Trbo1d, t0, ref).empty())
//     controller.setTrajectory(ref);
//
// The planar model is the 3D model restricted to a laterally symmetric motion, so the lift
// splits every lumped quantity evenly between the two legs: leg forces, wheel torques and
// contact forces are halved, both wheels move like the lumped wheel, each at its stance
// lateral offset (from trbStandingState), roll and yaw rate are zero.
#include <Eigen/Core>
#include <string>

#include "pedi/nmpc/nmpc_config.hpp"
#include "pedi/nmpc/nmpc_trajectory.hpp"
#include "pedi/planner/lateral_slide_plan.hpp"
#include "pedi/planner/lateral_slide_problem.hpp"
#include "pedi/planner/planner_options.hpp"
#include "pedi/planner/scooting_plan.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

/// The plan's sagittal plane in the world: its x axis is the heading (cos yaw, sin yaw, 0)
/// through origin_W, its z axis the world's z; the plan's (x, z) = (0, 0) is origin_W. The
/// torso moves in the vertical plane through origin_W along the heading.
struct SagittalFrame {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;

  Eigen::Vector3d heading() const;  ///< plan x in W
  Eigen::Vector3d lateral() const;  ///< left, in W
};

/// Lifts `plan` (solved from `problem`) into `out`, its knot times shifted by t0_s. TRBO-1D:
/// s_o = e_o . origin_W + x_o, and the heading must be the slide axis
/// (problem.params.object_axis_W); wheels on the object are ContactMode::Object, off it Swing;
/// the object's stick / slip and slide direction per interval from the plan and its phases.
/// TRB: the same without the object (the board's motion is then not planned).
/// Returns an empty string, or why nothing was lifted (plan not solved, sizes, axis).
std::string liftScootingPlan(const ScootingPlan& plan, const ScootingProblem& problem,
                             const SagittalFrame& frame, NmpcModel model, double t0_s,
                             NmpcTrajectory& out);

/// The planner's sagittal state of a TRBO-1D state x (size trbo1d::kNx) seen in `frame`: torso
/// position, pitch and rates in the plane, the wheels' mean position, spin angle and rates,
/// x_o = s_o - e_o . origin_W (e_o the heading).
Eigen::Matrix<double, 14, 1> sagittalStateOf(const Eigen::Ref<const Eigen::VectorXd>& x_trbo1d,
                                             const SagittalFrame& frame);

/// Lifts a lateral-slide plan into `out`, its knot times shifted by t0_s. The plan's (y, z)
/// plane is the vertical plane through frame.origin_W across the heading: plan y along
/// frame.lateral(), z along e_z, (0, 0) at origin_W. Torso and wheels keep their stance position
/// along the heading and the stance pitch (from trbStandingState), yaw = frame.yaw_rad, roll and
/// the (y, z) motion from the plan, wheel spin and torques zero. TRBO-1D: the slide axis
/// problem.params.object_axis_W must be frame.lateral(), s_o = e_o . origin_W + y_o; the object
/// wheel is ContactMode::Object, the other one Ground; stick / slip and the slide direction per
/// interval from the plan. TRB: the same without the object.
/// Returns an empty string, or why nothing was lifted (plan not solved, sizes, axis).
std::string liftLateralSlidePlan(const LateralSlidePlan& plan, const LateralSlideProblem& problem,
                                 const SagittalFrame& frame, NmpcModel model, double t0_s,
                                 NmpcTrajectory& out);

/// Re-planning from a measured TRBO-1D state x (e.g. LocomotionController::lastTrbState()):
/// `problem.x_init` becomes x seen in the frame whose lateral axis is the slide axis
/// (problem.params.object_axis_W) and whose origin lies below the torso, its rates zeroed (the
/// slide starts at rest); the plan is solved and, when Solved, lifted to the TRBO-1D model
/// into `out` with its knots from t0_s. Returns the plan (its status and message say why
/// nothing was lifted).
LateralSlidePlan planLateralSlideFrom(const Eigen::Ref<const Eigen::VectorXd>& x_trbo1d,
                                      LateralSlideProblem problem, double t0_s, NmpcTrajectory& out,
                                      const PlannerOptions& options = {});

/// The planner's frontal state of a TRBO-1D state x (size trbo1d::kNx) seen in `frame`: torso and
/// wheel (y, z) along frame.lateral() and e_z, roll, their rates, y_o = s_o - e_o . origin_W (e_o
/// the lateral axis).
Eigen::Matrix<double, 16, 1> frontalStateOf(const Eigen::Ref<const Eigen::VectorXd>& x_trbo1d,
                                            const SagittalFrame& frame);

}  // namespace pedi
