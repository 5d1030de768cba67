// The lateral-slide planner (see pedi/planner/lateral_slide_planner.hpp).
#include "pedi/planner/lateral_slide_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "pedi/model/trb_index.hpp"
#include "pedi/planner/frontal_hip_roll_torque.hpp"
#include "pedi/planner/lateral_slide_transcription.hpp"
#include "planner/ipopt_collocation.hpp"

namespace pedi {

namespace {
namespace fr = pedi::frontal;
bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::string LateralSlidePlanner::validate(const LateralSlideProblem& pr) {
  const std::string phases = validatePhases(pr.phases);
  if (!phases.empty()) return phases;
  int slips = 0;
  for (const SlidePhase& ph : pr.phases) {
    if (!ph.on_object) return "every phase needs the wheel on the object (on_object)";
    slips += ph.slip ? 1 : 0;
  }
  if (static_cast<int>(pr.slide_distances_m.size()) != slips)
    return "slide_distances_m needs one distance per slip phase";
  for (double d : pr.slide_distances_m)
    if (!finite(d) || d <= 0.0) return "slide distances must be positive and finite";
  if (pr.object_wheel != 0 && pr.object_wheel != 1) return "object_wheel must be 0 or 1";
  try {
    pr.params.validate();
  } catch (const std::exception& e) {
    return std::string("params: ") + e.what();
  }
  if (!finite(pr.params.object_mass_kg) || pr.params.object_mass_kg <= 0.0)
    return "object mass must be positive and finite";
  if (pr.params.wheel_on_object[pr.object_wheel] != true ||
      pr.params.wheel_on_object[1 - pr.object_wheel] != false)
    return "params.wheel_on_object must flag object_wheel only";
  if (!pr.x_init.allFinite()) return "x_init is not finite";
  if (pr.x_init.tail<8>().norm() != 0.0) return "the slide starts at rest: x_init rates must be 0";
  const LateralSlideLimits& L = pr.limits;
  for (double v :
       {L.leg_force_max, L.hip_roll_torque_max, L.lambda_z_max, L.mu_wheel_object,
        L.mu_wheel_ground, L.roll_max, L.torso_height_max, L.torso_speed_max, L.object_speed_max})
    if (!finite(v) || v <= 0.0) return "limits must be positive and finite";
  for (double v : {L.lambda_z_min, L.mu_object_ground, L.torso_height_min, L.wheel_reach_out_m,
                   L.wheel_reach_in_m})
    if (!finite(v) || v < 0.0) return "limits must be non-negative and finite";
  if (L.lambda_z_min > L.lambda_z_max) return "lambda_z_min > lambda_z_max";
  if (L.torso_height_min > L.torso_height_max) return "torso_height_min > torso_height_max";
  const LateralSlideWeights& w = pr.weights;
  for (double v : {w.leg_force, w.grf, w.object_force, w.input_rate, w.roll_rate})
    if (!finite(v) || v < 0.0) return "weights must be non-negative and finite";
  return {};
}

std::string LateralSlidePlanner::infeasibility(const LateralSlideProblem& pr) {
  const LateralSlideLimits& L = pr.limits;
  const std::string cannot_slide =
      slipStartInfeasibility(pr.phases, true, L.mu_wheel_object, L.mu_object_ground, L.lambda_z_max,
                             pr.params.object_mass_kg * pr.params.gravity_mps2);
  if (!cannot_slide.empty()) return cannot_slide;
  // The ground wheel stays put and the object wheel moves exactly with the object, so after each
  // slide it sits where the distances put it; the leg boxes bound it relative to the ground wheel.
  const int ow = pr.object_wheel, gw = 1 - ow;
  auto box = [&](int i, double& lo, double& hi) {
    const double sy = pr.params.wheel_centre_stance_B[i].y(), out = sy > 0.0 ? 1.0 : -1.0;
    const double a = sy + out * L.wheel_reach_out_m, b = sy - out * L.wheel_reach_in_m;
    lo = std::min(a, b);
    hi = std::max(a, b);
  };
  double lo_o, hi_o, lo_g, hi_g;
  box(ow, lo_o, hi_o);
  box(gw, lo_g, hi_g);
  const double y_g = pr.x_init[fr::wheelY(gw)];
  const double lo = y_g + lo_o - hi_g, hi = y_g + hi_o - lo_g;
  double y = pr.x_init[fr::wheelY(ow)];
  int j = 0;
  for (const SlidePhase& ph : pr.phases) {
    if (!ph.slip) continue;
    y += (ph.slip_direction >= 0 ? 1.0 : -1.0) * pr.slide_distances_m[j];
    if (y < lo - 1e-9 || y > hi + 1e-9) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "infeasible task: slide %d takes the object wheel to y = %.3f m, out of its "
                    "reach [%.3f, %.3f] m with the other wheel standing at y = %.3f m",
                    j, y, lo, hi, y_g);
      return buf;
    }
    ++j;
  }
  return {};
}

LateralSlidePlan LateralSlidePlanner::plan(const LateralSlideProblem& problem,
                                           const LateralSlidePlan* warm_start) const {
  LateralSlidePlan plan;
  plan.object_wheel = problem.object_wheel;
  detail::runPlanner(
      plan, [&] { return validate(problem); }, [&] { return infeasibility(problem); },
      [&] {
        const LateralSlideTranscription tr(problem);
        detail::solvePlan(tr, warm_start, options_, plan);
        if (plan.x.cols() == tr.N() + 1) {
          plan.slip = tr.slip();
          plan.slip_direction = tr.slipDirection();
          plan.displacement_m = plan.x(fr::kObjectY, tr.N()) - plan.x(fr::kObjectY, 0);
          plan.hip_roll_torque_Nm.resize(2, tr.N());
          for (int k = 0; k < tr.N(); ++k) {
            const Eigen::Matrix<double, 16, 1> x = plan.x.col(k);
            const Eigen::Matrix<double, 9, 1> u = plan.u.col(k);
            for (int leg = 0; leg < 2; ++leg)
              plan.hip_roll_torque_Nm(leg, k) =
                  frontalHipRollTorque(x.data(), u.data(), problem.params, leg).tau_Nm;
          }
        }
      });
  return plan;
}

}  // namespace pedi
