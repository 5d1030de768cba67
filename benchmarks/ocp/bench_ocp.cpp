// OCP solver benchmarks on the TRB-size test problem (mass chain, nx = 28, nu = 14, 2-6 contact
// equalities and 20 inequalities + 28-42 bounds per stage): Riccati IPM cold / warm / RTI and
// Ipopt (cold / warm, Gauss-Newton Hessian like the fast solver) in the same run, with ratios,
// and a horizon sweep N = 10..100.
//
//   taskset -c 1 ./bench_ocp --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "ocp/ocp_test_problems.hpp"
#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

using namespace pedi::ocp;
using namespace pedi::ocp::testing;

namespace {

// A converged solution at x0 (the MPC's previous solution) and the next measured state.
struct Scenario {
  OcpProblem problem;
  OcpSolution previous;
  Eigen::VectorXd x_next;
  explicit Scenario(int N) : problem(MassChainModel::makeProblem(N)) {
    RiccatiIpmSolver s(problem);
    s.solve();
    previous = s.solution();
    x_next = previous.x[1];
    // model mismatch / disturbance: the measured state differs from the prediction
    x_next.segment(14, 14).array() += 0.02;
    // the next MPC step: the contact schedule moves one stage
    static_cast<MassChainModel&>(problem.model()).phase = 1;
  }
  // the previous solution shifted by one stage (what the MPC warm-starts from)
  OcpSolution shifted() const {
    OcpSolution g = previous;
    const int N = problem.N();
    for (int k = 0; k < N; ++k) {
      g.x[k] = previous.x[k + 1];
      g.lam[k] = previous.lam[k + 1];
      if (k + 1 < N) {
        g.u[k] = previous.u[k + 1];
        g.z_u_lb[k] = previous.z_u_lb[k + 1];
        g.z_u_ub[k] = previous.z_u_ub[k + 1];
      }
      g.z_x_lb[k] = previous.z_x_lb[k + 1];
      g.z_x_ub[k] = previous.z_x_ub[k + 1];
      if (g.mu[k].size() == previous.mu[k + 1].size()) g.mu[k] = previous.mu[k + 1];
      if (g.z[k].size() == previous.z[k + 1].size()) g.z[k] = previous.z[k + 1];
    }
    return g;
  }
};

Scenario& scenario(int N) {
  static std::map<int, std::unique_ptr<Scenario>> cache;
  auto& s = cache[N];
  if (!s) s = std::make_unique<Scenario>(N);
  return *s;
}

void report(benchmark::State& state, const SolverStats& st, long iters, long failures) {
  state.counters["iters"] = benchmark::Counter(static_cast<double>(iters) / state.iterations());
  state.counters["failed"] = static_cast<double>(failures);
  (void)st;
}

void BM_RiccatiCold(benchmark::State& state) {
  Scenario& sc = scenario(static_cast<int>(state.range(0)));
  RiccatiIpmSolver s(sc.problem);
  sc.problem.x0 = sc.x_next;
  long iters = 0, fail = 0;
  for (auto _ : state) {
    s.reset();
    fail += s.solve() != SolverStatus::Solved;
    iters += s.stats().iterations;
  }
  report(state, s.stats(), iters, fail);
}

void BM_RiccatiWarm(benchmark::State& state) {
  Scenario& sc = scenario(static_cast<int>(state.range(0)));
  RiccatiIpmSolver s(sc.problem);
  const OcpSolution guess = sc.shifted();
  sc.problem.x0 = sc.x_next;
  long iters = 0, fail = 0;
  for (auto _ : state) {
    s.setInitialGuess(guess);
    fail += s.solve() != SolverStatus::Solved;
    iters += s.stats().iterations;
  }
  report(state, s.stats(), iters, fail);
}

// One real-time iteration: prepare() (linearise + backward recursion) and feedback(x0).
void BM_RiccatiRtiStep(benchmark::State& state) {
  Scenario& sc = scenario(static_cast<int>(state.range(0)));
  RiccatiIpmSolver s(sc.problem);
  const OcpSolution guess = sc.shifted();
  long fail = 0;
  for (auto _ : state) {
    s.setInitialGuess(guess);
    fail += s.prepare() != SolverStatus::Solved;
    fail += s.feedback(sc.x_next) != SolverStatus::Solved;
  }
  report(state, s.stats(), state.iterations(), fail);
}

// feedback(x0) alone: the latency between measuring the state and having u_0.
void BM_RiccatiRtiFeedbackOnly(benchmark::State& state) {
  Scenario& sc = scenario(static_cast<int>(state.range(0)));
  RiccatiIpmSolver s(sc.problem);
  const OcpSolution guess = sc.shifted();
  long fail = 0;
  for (auto _ : state) {
    state.PauseTiming();
    s.setInitialGuess(guess);
    fail += s.prepare() != SolverStatus::Solved;
    state.ResumeTiming();
    fail += s.feedback(sc.x_next) != SolverStatus::Solved;
  }
  report(state, s.stats(), state.iterations(), fail);
}

void BM_IpoptCold(benchmark::State& state) {
  Scenario& sc = scenario(static_cast<int>(state.range(0)));
  IpoptOcpSolver s(sc.problem);
  sc.problem.x0 = sc.x_next;
  long iters = 0, fail = 0;
  for (auto _ : state) {
    s.reset();
    fail += s.solve() != SolverStatus::Solved;
    iters += s.stats().iterations;
  }
  report(state, s.stats(), iters, fail);
}

void BM_IpoptWarm(benchmark::State& state) {
  Scenario& sc = scenario(static_cast<int>(state.range(0)));
  IpoptOcpSolver s(sc.problem);
  const OcpSolution guess = sc.shifted();
  sc.problem.x0 = sc.x_next;
  long iters = 0, fail = 0;
  for (auto _ : state) {
    s.setInitialGuess(guess);
    fail += s.solve() != SolverStatus::Solved;
    iters += s.stats().iterations;
  }
  report(state, s.stats(), iters, fail);
}

BENCHMARK(BM_RiccatiCold)->Arg(25)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiccatiWarm)->Arg(25)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiccatiRtiStep)->Arg(25)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiccatiRtiFeedbackOnly)->Arg(25)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptCold)->Arg(25)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptWarm)->Arg(25)->Unit(benchmark::kMillisecond);
// horizon sweep (warm solve and RTI step)
BENCHMARK(BM_RiccatiWarm)->Arg(10)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RiccatiRtiStep)->Arg(10)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

// Collects the median of every benchmark to print the ratio table at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_ms;
  std::map<std::string, double> iters;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      std::string name = r.run_name.function_name + "/" + r.run_name.args;
      median_ms[name] = r.GetAdjustedRealTime();
      auto it = r.counters.find("iters");
      if (it != r.counters.end()) iters[name] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("CPU: %s; -march=native: %s\n", cpuModel().c_str(), PEDI_NATIVE_BUILD ? "on" : "off");
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto get = [&](const std::string& n) {
    auto it = rep.median_ms.find(n);
    return it == rep.median_ms.end() ? -1.0 : it->second;
  };
  std::printf("\nOCP solvers, mass chain nx=28 nu=14 N=25 (median wall time, ms; GN Hessian)\n");
  std::printf("%-28s %10s %8s %14s\n", "case", "median ms", "iters", "Ipopt-warm / x");
  const double ipw = get("BM_IpoptWarm/25");
  for (const char* n : {"BM_RiccatiCold/25", "BM_RiccatiWarm/25", "BM_RiccatiRtiStep/25",
                        "BM_RiccatiRtiFeedbackOnly/25", "BM_IpoptCold/25", "BM_IpoptWarm/25"}) {
    const double t = get(n);
    if (t < 0) continue;
    std::printf("%-28s %10.3f %8.1f %14.1f\n", n, t, rep.iters.count(n) ? rep.iters[n] : 0.0,
                ipw > 0 ? ipw / t : 0.0);
  }
  std::printf("\nHorizon sweep (warm solve / RTI step, ms; per stage in us)\n");
  for (int N : {10, 25, 50, 100}) {
    const double w = get("BM_RiccatiWarm/" + std::to_string(N));
    const double r = get("BM_RiccatiRtiStep/" + std::to_string(N));
    const double it = rep.iters["BM_RiccatiWarm/" + std::to_string(N)];
    std::printf(
        "N=%-4d warm %8.3f ms (%4.1f it, %6.2f us/stage/it)   rti %8.3f ms (%6.2f us/stage)\n", N,
        w, it, it > 0 ? 1e3 * w / (N * it) : 0.0, r, 1e3 * r / N);
  }
  benchmark::Shutdown();
  return 0;
}
