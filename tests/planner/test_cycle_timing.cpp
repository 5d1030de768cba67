// NLopt search over the scooting cycle's phase durations.
#include <gtest/gtest.h>

#include <numeric>

#include "pedi/planner/cycle_timing.hpp"

namespace {

using pedi::CycleTimingOptions;
using pedi::PlannerStatus;
using pedi::ScootingProblem;

TEST(CycleTiming, DoesNotDoWorseThanTheInitialTiming) {
  const ScootingProblem pr = ScootingProblem::scootingCycle(0.3, 0.12, 0.3, 0.03);
  CycleTimingOptions o;
  o.max_evaluations = 15;
  const pedi::CycleTimingResult r = pedi::optimiseCycleTiming(pr, o);
  ASSERT_EQ(r.status, PlannerStatus::Solved) << r.message;
  EXPECT_GT(r.initial_displacement_m, 0.0);
  EXPECT_GE(r.best_displacement_m, r.initial_displacement_m);
  EXPECT_LE(r.evaluations, o.max_evaluations);
  ASSERT_EQ(r.best_durations_s.size(), 3u);
  EXPECT_LE(std::accumulate(r.best_durations_s.begin(), r.best_durations_s.end(), 0.0),
            pr.duration() + 1e-6);
  for (double T : r.best_durations_s) EXPECT_GE(T, o.min_phase_s);
  EXPECT_NEAR(r.best_plan.displacement_m, r.best_displacement_m, 1e-12);
}

TEST(CycleTiming, InvalidProblemIsReported) {
  ScootingProblem pr = ScootingProblem::scootingCycle();
  pr.phases[0].duration_s = -1.0;
  EXPECT_EQ(pedi::optimiseCycleTiming(pr).status, PlannerStatus::InvalidInput);
}

}  // namespace
