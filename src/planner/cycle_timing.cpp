// NLopt search over the scooting cycle's phase durations (see pedi/planner/cycle_timing.hpp).
#include "pedi/planner/cycle_timing.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <exception>
#include <numeric>

namespace pedi {

namespace {
struct Context {
  ScootingProblem problem;
  ScootingPlanner planner;
  CycleTimingResult* result;
  double max_cycle_s;
};

double objective(unsigned n, const double* T, double*, void* data) {
  Context& c = *static_cast<Context*>(data);
  ScootingProblem pr = c.problem;
  for (unsigned i = 0; i < n; ++i) pr.phases[i].duration_s = T[i];
  CycleTimingResult& r = *c.result;
  const ScootingPlan plan = c.planner.plan(pr, r.best_plan.ok() ? &r.best_plan : nullptr);
  ++r.evaluations;
  if (!plan.ok()) {
    ++r.failed_evaluations;
    return 0.0;  // no displacement: worse than any working timing
  }
  const bool within = std::accumulate(T, T + n, 0.0) <= c.max_cycle_s + 1e-6;
  if (within && (plan.displacement_m > r.best_displacement_m || !r.best_plan.ok())) {
    r.best_displacement_m = plan.displacement_m;
    r.best_durations_s.assign(T, T + n);
    r.best_plan = plan;
  }
  return -plan.displacement_m;
}

double cycleBound(unsigned n, const double* T, double*, void* data) {
  const Context& c = *static_cast<const Context*>(data);
  return std::accumulate(T, T + n, 0.0) - c.max_cycle_s;
}
}  // namespace

CycleTimingResult optimiseCycleTiming(const ScootingProblem& problem,
                                      const CycleTimingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CycleTimingResult r;
  const std::string why = ScootingPlanner::validate(problem);
  if (!why.empty() || !(options.min_phase_s > 0.0) ||
      !(options.max_phase_s >= options.min_phase_s) || options.max_evaluations < 1) {
    r.status = PlannerStatus::InvalidInput;
    r.message = "invalid input: " + (why.empty() ? std::string("timing options") : why);
    return r;
  }
  Context c{problem, ScootingPlanner(options.planner), &r,
            options.max_cycle_s > 0.0 ? options.max_cycle_s : problem.duration()};
  c.problem.target_displacement_m = 0.0;
  const unsigned n = static_cast<unsigned>(problem.phases.size());
  std::vector<double> T(n);
  for (unsigned i = 0; i < n; ++i)
    T[i] =
        std::min(std::max(problem.phases[i].duration_s, options.min_phase_s), options.max_phase_s);
  r.initial_durations_s = T;
  // the hand-set timing first: the result never does worse than it
  objective(n, T.data(), nullptr, &c);
  r.initial_displacement_m = r.best_plan.ok() ? r.best_displacement_m : 0.0;

  nlopt::algorithm alg = nlopt::LN_COBYLA;
  if (options.method == CycleTimingMethod::Bobyqa) alg = nlopt::LN_BOBYQA;
  if (options.method == CycleTimingMethod::NelderMead) alg = nlopt::LN_NELDERMEAD;
  try {
    nlopt::opt opt(alg, n);
    opt.set_lower_bounds(std::vector<double>(n, options.min_phase_s));
    opt.set_upper_bounds(std::vector<double>(n, options.max_phase_s));
    opt.set_min_objective(objective, &c);
    if (alg == nlopt::LN_COBYLA) {
      opt.add_inequality_constraint(cycleBound, &c, 1e-4);
    } else {
      // BOBYQA / Nelder-Mead take bounds only: the cycle bound becomes a penalty
      opt.set_min_objective(
          [](unsigned m, const double* x, double* g, void* d) {
            const double excess = cycleBound(m, x, g, d);
            return excess > 0.0 ? 10.0 * excess : objective(m, x, g, d);
          },
          &c);
    }
    opt.set_maxeval(options.max_evaluations - 1);
    opt.set_xtol_abs(options.xtol_s);
    opt.set_initial_step(options.initial_step_s);
    double f = 0.0;
    opt.optimize(T, f);
    r.message = "NLopt finished";
  } catch (const std::exception& e) {
    // roundoff-limited / maxeval exceptions leave the best point recorded by objective()
    r.message = std::string("NLopt stopped: ") + e.what();
  }
  if (r.best_plan.ok()) {
    r.status = PlannerStatus::Solved;
  } else {
    r.status = r.best_plan.status;
    r.message += "; no timing gave a solved plan (" + r.best_plan.message + ")";
  }
  if (r.best_durations_s.empty()) r.best_durations_s = r.initial_durations_s;
  r.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace pedi
