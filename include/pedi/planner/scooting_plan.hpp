#pragma once
// The scooting planner's output: time-indexed sagittal robot-object states and contact-force
// profiles.
#include <vector>

#include "pedi/planner/planar_plan.hpp"

namespace pedi {

/// x: 14 x (N+1) sagittal states (pedi::sagittal indices); u: 6 x N inputs per interval
/// [f_x, f_z, tau, lambda_x, lambda_z, f_o]; displacement_m = x_o(T) - x_o(0).
struct ScootingPlan : PlanarPlan {
  std::vector<bool> on_object;  ///< contact schedule per interval
};

}  // namespace pedi
