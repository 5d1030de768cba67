#include "pedi/planner/scooting_cycles.hpp"

#include <algorithm>
#include <string>

#include "pedi/model/trb_index.hpp"

namespace pedi {

ScootingCycles planScootingCycles(const ScootingPlanner& planner, const ScootingProblem& cycle,
                                  int cycles, const ScootingPlan* warm_start) {
  ScootingCycles out;
  out.problem = cycle;
  out.problem.phases.clear();
  if (cycles < 1) {
    out.plan.status = PlannerStatus::InvalidInput;
    out.plan.message = "cycles must be >= 1";
    return out;
  }
  ScootingProblem c = cycle;
  ScootingPlan prev;
  std::vector<ScootingPlan> plans;
  for (int i = 0; i < cycles; ++i) {
    const ScootingPlan* seed = i == 0 ? warm_start : &prev;
    ScootingPlan p = planner.plan(c, seed != nullptr && seed->ok() ? seed : nullptr);
    if (!p.ok()) {
      out.plan = p;
      out.plan.message = "cycle " + std::to_string(i + 1) + ": " + p.message;
      return out;
    }
    out.displacement_m.push_back(p.displacement_m);
    out.solve_time_s.push_back(p.solve_time_s);
    out.problem.phases.insert(out.problem.phases.end(), cycle.phases.begin(), cycle.phases.end());
    c.x_init = p.x.col(p.numIntervals());
    c.x_init.tail<sagittal::kNq>().setZero();  // at rest to the planner's tolerance
    prev = p;
    plans.push_back(std::move(p));
  }
  int K = 0;
  for (const ScootingPlan& p : plans) K += p.numIntervals();
  ScootingPlan& all = out.plan;
  all.status = PlannerStatus::Solved;
  all.t.resize(K + 1);
  all.x.resize(sagittal::kNx, K + 1);
  all.u.resize(sagittal::kNu, K);
  all.slip.clear();
  all.on_object.clear();
  int k0 = 0;
  double t0 = 0.0;
  for (const ScootingPlan& p : plans) {
    const int n = p.numIntervals();
    all.t.segment(k0, n + 1) = p.t.array() + t0;
    all.x.middleCols(k0, n + 1) = p.x;
    all.u.middleCols(k0, n) = p.u;
    all.slip.insert(all.slip.end(), p.slip.begin(), p.slip.end());
    all.on_object.insert(all.on_object.end(), p.on_object.begin(), p.on_object.end());
    all.displacement_m += p.displacement_m;
    all.cost += p.cost;
    all.max_violation = std::max(all.max_violation, p.max_violation);
    all.iterations += p.iterations;
    all.solve_time_s += p.solve_time_s;
    k0 += n;
    t0 = all.t[k0];
  }
  return out;
}

}  // namespace pedi
