// The scooting planner (Ipopt): one cycle cold and warm (the re-plan of the closed loop: the
// next cycle from where the previous one ended, warm-started from it), and the chained 8-cycle
// plan cold, each with the exact Hessian and with L-BFGS. Wall time per plan; the counters give
// the Ipopt iterations and the displacement, so the variants can be seen to solve the same task.
#include <benchmark/benchmark.h>

#include "common/bench_context.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/planner/scooting_cycles.hpp"
#include "pedi/planner/scooting_planner.hpp"

namespace {

pedi::ScootingPlanner planner(bool exact) {
  pedi::ScootingPlannerOptions o;
  o.exact_hessian = exact;
  o.max_iterations = 3000;
  return pedi::ScootingPlanner(o);
}

void report(benchmark::State& state, const pedi::ScootingPlan& p) {
  if (!p.ok()) state.SkipWithError(p.message.c_str());
  state.counters["iterations"] = p.iterations;
  state.counters["displacement_mm"] = 1e3 * p.displacement_m;
}

void BM_CycleCold(benchmark::State& state) {
  const pedi::ScootingPlanner pl = planner(state.range(0) != 0);
  const pedi::ScootingProblem cycle = pedi::ScootingProblem::scootingCycle();
  pedi::ScootingPlan p;
  for (auto _ : state) p = pl.plan(cycle);
  report(state, p);
}

void BM_CycleWarmReplan(benchmark::State& state) {
  const pedi::ScootingPlanner pl = planner(state.range(0) != 0);
  pedi::ScootingProblem cycle = pedi::ScootingProblem::scootingCycle();
  const pedi::ScootingPlan first = pl.plan(cycle);
  // The next cycle starts where the first ended (the board moved); warm start: the first plan.
  cycle.x_init = first.x.col(first.numIntervals());
  cycle.x_init.tail<pedi::sagittal::kNq>().setZero();
  pedi::ScootingPlan p;
  for (auto _ : state) p = pl.plan(cycle, &first);
  report(state, p);
}

void BM_EightCyclesCold(benchmark::State& state) {
  const pedi::ScootingPlanner pl = planner(state.range(0) != 0);
  const pedi::ScootingProblem cycle = pedi::ScootingProblem::scootingCycle();
  pedi::ScootingCycles c;
  for (auto _ : state) c = pedi::planScootingCycles(pl, cycle, 8);
  report(state, c.plan);
}

// Arg: 1 exact Hessian, 0 L-BFGS.
BENCHMARK(BM_CycleCold)
    ->ArgName("exact")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CycleWarmReplan)
    ->ArgName("exact")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_EightCyclesCold)
    ->ArgName("exact")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

PEDI_BENCHMARK_MAIN()
