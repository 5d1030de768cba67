// Lateral-slide task helpers (see pedi/planner/lateral_slide_problem.hpp).
#include "pedi/planner/lateral_slide_problem.hpp"

#include <algorithm>
#include <cmath>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"

namespace pedi {

int LateralSlideProblem::numIntervals() const { return pedi::numIntervals(phases); }

double LateralSlideProblem::duration() const { return pedi::duration(phases); }

Eigen::Matrix<double, 16, 1> LateralSlideProblem::standingState(const TrbParams& p,
                                                                int object_wheel,
                                                                double object_height_m,
                                                                double reach_out_m) {
  namespace fr = pedi::frontal;
  const Eigen::Matrix<double, trb::kNx, 1> s = trbStandingState(p);
  Eigen::Matrix<double, 16, 1> x = Eigen::Matrix<double, 16, 1>::Zero();
  const int ow = object_wheel == 0 ? 0 : 1;
  const double out = ow == 0 ? 1.0 : -1.0;
  for (int i = 0; i < 2; ++i) {
    x[fr::wheelY(i)] = s[trb::wheelPos(i) + 1] + (i == ow ? out * reach_out_m : 0.0);
    x[fr::wheelZ(i)] = s[trb::wheelPos(i) + 2] + (i == ow ? object_height_m : 0.0);
  }
  x[fr::kTorsoY] = 0.5 * (x[fr::wheelY(0)] + x[fr::wheelY(1)]);
  x[fr::kTorsoZ] = s[trb::kTorsoPos + 2] + 0.5 * object_height_m;
  x[fr::kRoll] = s[trb::kTorsoEuler];
  x[fr::kObjectY] = x[fr::wheelY(ow)];
  return x;
}

LateralSlideProblem LateralSlideProblem::pushAndPull(double push_m, double pull_m, double slide_s,
                                                     double dt_s) {
  LateralSlideProblem pr;
  pr.params = TrbParams::tron1();
  pr.params.object_mass_kg = 1.0;  // paper Table I, lateral sliding
  pr.object_wheel = 1;
  pr.params.wheel_on_object = {false, true};
  const int away = pr.awayDirection();
  auto n = [dt_s](double T) { return std::max(1, static_cast<int>(std::lround(T / dt_s))); };
  const double settle_s = 0.4, hold_s = 0.4;
  pr.phases.push_back(SlidePhase{settle_s, n(settle_s), false, 1, true});
  if (push_m > 0.0) {
    pr.phases.push_back(SlidePhase{slide_s, n(slide_s), true, away, true});
    pr.slide_distances_m.push_back(push_m);
    if (pull_m > 0.0) pr.phases.push_back(SlidePhase{hold_s, n(hold_s), false, 1, true});
  }
  if (pull_m > 0.0) {
    pr.phases.push_back(SlidePhase{slide_s, n(slide_s), true, -away, true});
    pr.slide_distances_m.push_back(pull_m);
  }
  pr.phases.push_back(SlidePhase{settle_s, n(settle_s), false, 1, true});
  // a pull alone starts with the wheel reached out onto the object (as after stepping onto it)
  pr.x_init = standingState(pr.params, pr.object_wheel, 0.02, push_m > 0.0 ? 0.0 : pull_m);
  return pr;
}

}  // namespace pedi
