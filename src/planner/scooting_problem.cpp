// Scooting task helpers (see pedi/planner/scooting_problem.hpp).
#include "pedi/planner/scooting_problem.hpp"

#include <algorithm>
#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"
#include "pedi/planner/planner_status.hpp"

namespace pedi {

const char* toString(PlannerStatus s) {
  switch (s) {
    case PlannerStatus::Solved:
      return "Solved";
    case PlannerStatus::Infeasible:
      return "Infeasible";
    case PlannerStatus::MaxIterations:
      return "MaxIterations";
    case PlannerStatus::InvalidInput:
      return "InvalidInput";
    case PlannerStatus::SolverError:
      return "SolverError";
  }
  return "?";
}

int ScootingProblem::numIntervals() const { return pedi::numIntervals(phases); }

double ScootingProblem::duration() const { return pedi::duration(phases); }

Eigen::Matrix<double, 14, 1> ScootingProblem::standingState(const TrbParams& p,
                                                            double board_height_m) {
  const Eigen::Matrix<double, trb::kNx, 1> s = trbStandingState(p);
  Eigen::Matrix<double, 14, 1> x = Eigen::Matrix<double, 14, 1>::Zero();
  x[sagittal::kTorsoX] = s[trb::kTorsoPos + 0];
  x[sagittal::kTorsoZ] = s[trb::kTorsoPos + 2] + board_height_m;
  x[sagittal::kPitch] = s[trb::kTorsoEuler + 1];
  x[sagittal::kWheelX] = 0.5 * (s[trb::wheelPos(0)] + s[trb::wheelPos(1)]);
  x[sagittal::kWheelZ] = 0.5 * (s[trb::wheelPos(0) + 2] + s[trb::wheelPos(1) + 2]) + board_height_m;
  return x;
}

ScootingProblem ScootingProblem::scootingCycle(double t_accelerate_s, double t_brake_s,
                                               double t_settle_s, double dt_s) {
  ScootingProblem pr;
  pr.params = TrbParams::tron1();
  pr.params.object_mass_kg = 4.0;  // paper Table I
  pr.params.wheel_on_object = {true, true};
  auto n = [dt_s](double T) { return std::max(1, static_cast<int>(std::lround(T / dt_s))); };
  pr.phases = {ScootingPhase{t_accelerate_s, n(t_accelerate_s), false, 1, true},
               ScootingPhase{t_brake_s, n(t_brake_s), true, 1, true},
               ScootingPhase{t_settle_s, n(t_settle_s), false, 1, true}};
  pr.x_init = standingState(pr.params, 0.0);
  pr.boundary = ScootingBoundary::Periodic;
  return pr;
}

}  // namespace pedi
