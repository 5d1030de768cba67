// The lateral-slide planner (Ipopt + MUMPS): push 0.1 m away and pull 0.1 m back, 0.8 s slides,
// dt = 0.02 s (140 intervals, 3516 variables), exact Hessian vs limited-memory BFGS, cold (the
// standing guess), warm from the converged plan of the same task with its primal point only
// (warm:1) and with its multipliers too (warm:2, the default PlannerOptions::warm_start_duals).
// One solve per iteration; counters: Ipopt iterations and whether the plan was Solved.
//
//   taskset -c 1 ./build/benchmarks/planner/bench_lateral_planner
//       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>

#include "common/bench_context.hpp"
#include "pedi/planner/lateral_slide_planner.hpp"

namespace {

const pedi::LateralSlideProblem& problem() {
  static const pedi::LateralSlideProblem pr = pedi::LateralSlideProblem::pushAndPull(0.10, 0.10);
  return pr;
}

const pedi::LateralSlidePlan& converged() {
  static const pedi::LateralSlidePlan plan = pedi::LateralSlidePlanner().plan(problem());
  return plan;
}

void BM_LateralSlidePlan(benchmark::State& state) {
  const bool exact = state.range(0) != 0, warm = state.range(1) != 0;
  pedi::PlannerOptions o;
  o.exact_hessian = exact;
  o.warm_start_duals = state.range(1) == 2;
  o.max_iterations = 3000;
  const pedi::LateralSlidePlanner planner(o);
  const pedi::LateralSlidePlan* start = warm ? &converged() : nullptr;
  int iterations = 0, solved = 1;
  for (auto _ : state) {
    const pedi::LateralSlidePlan plan = planner.plan(problem(), start);
    iterations = plan.iterations;
    solved &= plan.ok() ? 1 : 0;
    benchmark::DoNotOptimize(plan.cost);
  }
  state.counters["ipopt_iterations"] = iterations;
  state.counters["solved"] = solved;
  static const char* const start_name[] = {", cold", ", warm primal", ", warm primal-dual"};
  state.SetLabel(std::string(exact ? "exact Hessian" : "L-BFGS") + start_name[state.range(1)]);
}

}  // namespace

BENCHMARK(BM_LateralSlidePlan)
    ->ArgNames({"exact", "warm"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

PEDI_BENCHMARK_MAIN()
