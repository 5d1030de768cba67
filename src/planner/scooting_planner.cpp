// Ipopt back end of the scooting planner (see pedi/planner/scooting_planner.hpp).
#include "pedi/planner/scooting_planner.hpp"

#include <cmath>
#include <exception>

#include "pedi/model/trb_index.hpp"
#include "pedi/planner/scooting_transcription.hpp"
#include "planner/ipopt_collocation.hpp"

namespace pedi {

namespace {
bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::string ScootingPlanner::validate(const ScootingProblem& pr) {
  const std::string phases = validatePhases(pr.phases);
  if (!phases.empty()) return phases;
  try {
    pr.params.validate();
  } catch (const std::exception& e) {
    return std::string("params: ") + e.what();
  }
  if (!finite(pr.params.object_mass_kg) || pr.params.object_mass_kg <= 0.0)
    return "object mass must be positive and finite";
  if (!pr.x_init.allFinite()) return "x_init is not finite";
  if (pr.boundary == ScootingBoundary::Periodic && pr.x_init.tail<7>().norm() != 0.0)
    return "a periodic cycle starts at rest: x_init rates must be zero";
  const ScootingLimits& L = pr.limits;
  for (double v :
       {L.leg_force_max, L.wheel_torque_max, L.lambda_z_max, L.mu_wheel_object, L.pitch_max,
        L.torso_height_max, L.torso_offset_max, L.torso_speed_max, L.object_speed_max})
    if (!finite(v) || v <= 0.0) return "limits must be positive and finite";
  for (double v : {L.lambda_z_min, L.mu_object_ground, L.torso_height_min})
    if (!finite(v) || v < 0.0) return "limits must be non-negative and finite";
  if (L.lambda_z_min > L.lambda_z_max) return "lambda_z_min > lambda_z_max";
  if (L.torso_height_min > L.torso_height_max) return "torso_height_min > torso_height_max";
  const ScootingWeights& w = pr.weights;
  for (double v : {w.displacement, w.leg_force, w.wheel_torque, w.grf, w.object_force, w.input_rate,
                   w.pitch_rate})
    if (!finite(v) || v < 0.0) return "weights must be non-negative and finite";
  if (!finite(pr.target_displacement_m)) return "target displacement is not finite";
  return {};
}

ScootingPlan ScootingPlanner::plan(const ScootingProblem& problem,
                                   const ScootingPlan* warm_start) const {
  ScootingPlan plan;
  detail::runPlanner(
      plan, [&] { return validate(problem); },
      [&] {
        const ScootingLimits& L = problem.limits;
        return slipStartInfeasibility(problem.phases,
                                      problem.x_init[sagittal::kVel + sagittal::kObjectX] == 0.0,
                                      L.mu_wheel_object, L.mu_object_ground, L.lambda_z_max,
                                      problem.params.object_mass_kg * problem.params.gravity_mps2);
      },
      [&] {
        const ScootingTranscription tr(problem);
        detail::solvePlan(tr, warm_start, options_, plan);
        if (plan.x.cols() == tr.N() + 1) {
          plan.slip = tr.slip();
          plan.on_object = tr.onObject();
          plan.displacement_m = plan.x(sagittal::kObjectX, tr.N()) - plan.x(sagittal::kObjectX, 0);
        }
      });
  return plan;
}

}  // namespace pedi
