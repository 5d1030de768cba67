// NMPC timings on the four instances of tests/nmpc/nmpc_instances.hpp: the Riccati IPM's cold and
// warm full solves and its real-time iteration (prepare + feedback), Ipopt warm on the same
// instances in the same run, and a horizon sweep. Run pinned:
//   taskset -c 0,1 ./bench_nmpc   (the _2t and paired rows need both cores)
// After the Google Benchmark table a summary prints the medians, the Ipopt ratios and the speed
// targets of docs/benchmarks.md (met / MISSED) next to the paper's NMPC rate.
//
// Warm protocol (a perfect-model closed loop with a push): from the instance's cold solution
// (untimed), 8 MPC steps are timed, each with x0 = x_1 of the previous plan plus +0.01 m/s of
// torso forward velocity, the reference and the schedule shifted by one stage and the solver
// warm-started from its shifted primal-dual solution; then the episode restarts (untimed).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/bench_context.hpp"
#include "nmpc/nmpc_instances.hpp"

namespace {

using namespace pedi;
using namespace pedi::nmpc_test;

constexpr int kEpisode = 8;

struct Loop {
  std::unique_ptr<Nmpc> nmpc;
  InstanceSetup init, cur;
  int step = kEpisode;
  double iters = 0.0;
  int solves = 0;

  Loop(Instance inst, ocp::SolverBackend be, int N, int threads = 1, bool chord = true) {
    NmpcConfig c = baseConfig(inst, N);
    c.backend = be;
    c.riccati.num_threads = threads;
    if (!chord) c.riccati.chord_tol_factor = 0.0;
    nmpc = std::make_unique<Nmpc>(TrbParams::tron1(), c);
    fill(inst, *nmpc, init);
  }
  // untimed: restart the episode when it is over, then advance the loop by one step
  void next() {
    if (step >= kEpisode) {
      cur = init;
      nmpc->reset();
      nmpc->solve(cur.x0, cur.ref, cur.schedule);
      step = 0;
    }
    advanceShifted(nmpc->solution(), 0.01, cur);
    ++step;
  }
};

// Per-call wall times of one benchmark run; report() puts their p50 and p99 into counters (ms).
struct CallTimes {
  std::vector<double> ms;
  CallTimes() { ms.reserve(1 << 16); }
  void add(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    if (ms.size() < ms.capacity())
      ms.push_back(std::chrono::duration<double, std::milli>(b - a).count());
  }
  double quantile(double q) {
    if (ms.empty()) return 0.0;
    const size_t i = std::min(ms.size() - 1, static_cast<size_t>(q * (ms.size() - 1) + 0.5));
    std::nth_element(ms.begin(), ms.begin() + i, ms.end());
    return ms[i];
  }
  void report(benchmark::State& st) {
    st.counters["p99_ms"] = quantile(0.99);
    st.counters["p50_ms"] = quantile(0.5);
  }
};

void warmSolve(benchmark::State& st, Instance inst, ocp::SolverBackend be, int N, int threads = 1,
               bool chord = true) {
  Loop L(inst, be, N, threads, chord);
  CallTimes times;
  int fails = 0, chords = 0;
  double split[3] = {0.0, 0.0, 0.0};
  for (auto _ : st) {
    st.PauseTiming();
    L.next();
    st.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const NmpcSolution& s = L.nmpc->solve(L.cur.x0, L.cur.ref, L.cur.schedule);
    times.add(t0, std::chrono::steady_clock::now());
    L.iters += s.stats.iterations;
    ++L.solves;
    fails += s.status != NmpcStatus::Solved;
    split[0] += s.stats.model_time_s;
    split[1] += s.stats.hessian_time_s;
    split[2] += s.stats.newton_time_s;
    chords += s.stats.chord_steps;
  }
  st.counters["iterations"] = L.iters / std::max(1, L.solves);
  st.counters["not_solved"] = fails;
  times.report(st);
  if (be == ocp::SolverBackend::RiccatiIpm) {
    // mean split of a solve: model values + Jacobians, curvature, Newton system
    const double n = std::max(1, L.solves);
    st.counters["model_ms"] = 1e3 * split[0] / n;
    st.counters["hess_ms"] = 1e3 * split[1] / n;
    st.counters["newton_ms"] = 1e3 * split[2] / n;
    st.counters["chords"] = chords / n;  // chord steps per solve (of `iterations`)
  }
}

// Ipopt and the two-thread Riccati IPM interleaved, each on its own copy of the same closed
// loop: one Ipopt call, then kRiccatiPerIpopt Riccati calls. The ratio of their median calls
// does not move when the machine's speed drifts between benchmarks (on the development VM by up
// to 40 % from one run to the next, Ipopt and the Riccati IPM not always alike). The first
// Riccati call after each Ipopt call finds its data evicted from the caches by Ipopt's; it is
// reported apart (`riccati_2t_after_ipopt_p50_ms`, `ratio_after_ipopt`) from the others, which
// see what a controller running alone sees.
constexpr int kRiccatiPerIpopt = 4;
void pairedRatio(benchmark::State& st, Instance inst) {
  Loop fast(inst, ocp::SolverBackend::RiccatiIpm, 25, 2), ref(inst, ocp::SolverBackend::Ipopt, 25);
  CallTimes after_ipopt, warm, ipopt;
  int fails = 0;
  auto timed = [&](Loop& L, CallTimes& t) {
    st.PauseTiming();
    L.next();
    st.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    fails += L.nmpc->solve(L.cur.x0, L.cur.ref, L.cur.schedule).status != NmpcStatus::Solved;
    t.add(t0, std::chrono::steady_clock::now());
  };
  for (auto _ : st) {
    timed(ref, ipopt);
    for (int j = 0; j < kRiccatiPerIpopt; ++j) timed(fast, j == 0 ? after_ipopt : warm);
  }
  const double w = warm.quantile(0.5), c = after_ipopt.quantile(0.5), r = ipopt.quantile(0.5);
  st.counters["riccati_2t_p50_ms"] = w;
  st.counters["riccati_2t_after_ipopt_p50_ms"] = c;
  st.counters["ipopt_p50_ms"] = r;
  st.counters["ratio"] = w > 0.0 ? r / w : 0.0;
  st.counters["ratio_after_ipopt"] = c > 0.0 ? r / c : 0.0;
  st.counters["not_solved"] = fails;
}

void coldSolve(benchmark::State& st, Instance inst, ocp::SolverBackend be) {
  Loop L(inst, be, 25);
  int fails = 0;
  for (auto _ : st) {
    L.nmpc->reset();
    const NmpcSolution& s = L.nmpc->solve(L.init.x0, L.init.ref, L.init.schedule);
    L.iters += s.stats.iterations;
    ++L.solves;
    fails += s.status != NmpcStatus::Solved;
  }
  st.counters["iterations"] = L.iters / std::max(1, L.solves);
  st.counters["not_solved"] = fails;
}

void rtiStep(benchmark::State& st, Instance inst, int threads = 1) {
  Loop L(inst, ocp::SolverBackend::RiccatiIpm, 25, threads);
  int fails = 0;
  double feedback_s = 0.0;
  CallTimes times;
  for (auto _ : st) {
    st.PauseTiming();
    L.next();
    st.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const NmpcStatus p = L.nmpc->prepare(L.cur.ref, L.cur.schedule);
    const NmpcSolution& s = L.nmpc->feedback(L.cur.x0);
    times.add(t0, std::chrono::steady_clock::now());
    feedback_s += s.stats.solve_time_s;
    ++L.solves;
    fails += p != NmpcStatus::Solved || s.status != NmpcStatus::RtiStep;
  }
  st.counters["feedback_us"] = 1e6 * feedback_s / std::max(1, L.solves);
  times.report(st);
  st.counters["not_rti"] = fails;
}

std::string key(const char* what, Instance i, const char* be) {
  return std::string(what) + "/" + name(i) + "/" + be;
}

void registerAll() {
  using B = ocp::SolverBackend;
  for (Instance i : kAllInstances) {
    benchmark::RegisterBenchmark(key("cold", i, "riccati").c_str(), [i](benchmark::State& s) {
      coldSolve(s, i, B::RiccatiIpm);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(key("warm", i, "riccati").c_str(), [i](benchmark::State& s) {
      warmSolve(s, i, B::RiccatiIpm, 25);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(key("rti", i, "riccati").c_str(), [i](benchmark::State& s) {
      rtiStep(s, i);
    })->Unit(benchmark::kMillisecond);
    // with the helper thread (RiccatiIpmOptions::num_threads = 2): real time is what counts,
    // the CPU time column is the calling thread's only
    benchmark::RegisterBenchmark(
        key("warm", i, "riccati_2t").c_str(),
        [i](benchmark::State& s) { warmSolve(s, i, B::RiccatiIpm, 25, 2); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(key("rti", i, "riccati_2t").c_str(),
                                 [i](benchmark::State& s) { rtiStep(s, i, 2); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    // Newton steps only (RiccatiIpmOptions::chord_tol_factor = 0): what the chord steps save
    benchmark::RegisterBenchmark(
        key("warm", i, "riccati_newton").c_str(),
        [i](benchmark::State& s) { warmSolve(s, i, B::RiccatiIpm, 25, 1, false); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(key("warm", i, "ipopt").c_str(), [i](benchmark::State& s) {
      warmSolve(s, i, B::Ipopt, 25);
    })->Unit(benchmark::kMillisecond);
  }
  for (Instance i : kAllInstances)
    benchmark::RegisterBenchmark(key("paired", i, "ipopt_vs_riccati_2t").c_str(),
                                 [i](benchmark::State& s) { pairedRatio(s, i); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(3.0);
  for (int N : {10, 25, 50, 75, 100})
    benchmark::RegisterBenchmark(
        ("sweep_warm/stance_forward/riccati/N=" + std::to_string(N)).c_str(),
        [N](benchmark::State& s) { warmSolve(s, Instance::StanceForward, B::RiccatiIpm, N); })
        ->Unit(benchmark::kMillisecond);
}

// Console output plus a summary of medians (or single runs) with the Ipopt ratios.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  SummaryReporter() : ConsoleReporter(isatty(1) ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      const double unit = 1e3 / benchmark::GetTimeUnitMultiplier(r.time_unit);
      const std::string n = r.run_name.function_name;
      if (r.run_type == Run::RT_Aggregate || !real_.count(n)) {
        real_[n] = r.GetAdjustedRealTime() * unit;
        cpu_[n] = r.GetAdjustedCPUTime() * unit;
      }
      auto it = r.counters.find("iterations");
      if (it != r.counters.end()) iters_[n] = it->second.value;
      auto p99 = r.counters.find("p99_ms");
      if (p99 != r.counters.end()) p99_[n] = p99->second.value;
      auto p50 = r.counters.find("p50_ms");
      if (p50 != r.counters.end()) p50_[n] = p50->second.value;
      for (const char* c : {"riccati_2t_p50_ms", "riccati_2t_after_ipopt_p50_ms", "ipopt_p50_ms",
                            "ratio", "ratio_after_ipopt"}) {
        auto it_c = r.counters.find(c);
        if (it_c != r.counters.end()) paired_[n + "#" + c] = it_c->second.value;
      }
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nSummary [ms], ratios = Ipopt warm / this. CPU: %s\n",
                pedi::bench::cpuModel().c_str());
    // the median call is what a control loop sees most of the time, and unlike the mean it is
    // not moved by the preemptions of a shared (virtual) machine
    std::map<std::string, double> p50 = real_;
    for (const auto& [k, v] : p50_) p50[k] = v;
    std::printf("Median call (p50 of each call's wall time; cold: mean of the repetition)\n");
    table(p50);
    std::printf(
        "\nPaired: Ipopt and the Riccati IPM (2 threads) interleaved, one Ipopt call then %d "
        "Riccati calls; median calls [ms]\n",
        kRiccatiPerIpopt);
    std::printf("%-16s %11s %9s %7s %22s %9s\n", "instance", "riccati_2t", "ipopt", "ratio",
                "riccati_2t_after_ipopt", "ratio");
    for (Instance i : kAllInstances) {
      const std::string k = key("paired", i, "ipopt_vs_riccati_2t") + "#";
      std::printf("%-16s %11.3f %9.3f %6.1fx %22.3f %8.1fx\n", name(i),
                  paired_[k + "riccati_2t_p50_ms"], paired_[k + "ipopt_p50_ms"],
                  paired_[k + "ratio"], paired_[k + "riccati_2t_after_ipopt_p50_ms"],
                  paired_[k + "ratio_after_ipopt"]);
    }
    threads(p50);
    targets(p50);
    std::printf("\nMean real time (Google Benchmark's, median over repetitions)\n");
    table(real_);
    std::printf(
        "\nSame with the median CPU time (less sensitive to other processes; for the _2t runs the "
        "calling thread's only)\n");
    table(cpu_);
  }

 private:
  // Which thread count is faster here (median calls, 1t vs 2t rows), next to the default.
  void threads(const std::map<std::string, double>& p50) {
    auto get = [&](const std::string& k) {
      auto it = p50.find(k);
      return it == p50.end() ? 0.0 : it->second;
    };
    std::printf(
        "\nThreads: default RiccatiIpmOptions::num_threads = %d (NmpcConfig too); %u "
        "hardware threads here\n",
        ocp::RiccatiIpmOptions{}.num_threads, std::thread::hardware_concurrency());
    std::printf("%-16s %9s %9s %8s %9s %9s %8s\n", "instance", "warm_1t", "warm_2t", "faster",
                "rti_1t", "rti_2t", "faster");
    int faster1[2] = {0, 0}, runs[2] = {0, 0};
    for (Instance i : kAllInstances) {
      const double w1 = get(key("warm", i, "riccati")), w2 = get(key("warm", i, "riccati_2t"));
      const double r1 = get(key("rti", i, "riccati")), r2 = get(key("rti", i, "riccati_2t"));
      auto which = [](double a, double b) {
        return a <= 0.0 || b <= 0.0 ? "-" : a <= b ? "1t" : "2t";
      };
      std::printf("%-16s %9.3f %9.3f %8s %9.3f %9.3f %8s\n", name(i), w1, w2, which(w1, w2), r1, r2,
                  which(r1, r2));
      if (w1 > 0.0 && w2 > 0.0) ++runs[0], faster1[0] += w1 <= w2;
      if (r1 > 0.0 && r2 > 0.0) ++runs[1], faster1[1] += r1 <= r2;
    }
    std::printf("one thread faster on %d/%d instances warm, %d/%d RTI\n", faster1[0], runs[0],
                faster1[1], runs[1]);
  }

  // The speed targets (N = 25, two threads, median call) and the paper's rate, next to this
  // run's figures. On a VM whose speed drifts the absolute rows move with the machine; the
  // paired ratio does not.
  void targets(const std::map<std::string, double>& p50) {
    auto get = [&](const std::string& k) {
      auto it = p50.find(k);
      return it == p50.end() ? 0.0 : it->second;
    };
    // (0: not run, e.g. under a --benchmark_filter)
    auto verdict = [](double v, bool ok) { return v <= 0.0 ? "-" : ok ? "met" : "MISSED"; };
    std::printf("\nTargets (two threads, median call) and the paper's NMPC rate\n");
    std::printf("%-16s %13s %13s %17s %22s\n", "instance", "warm<=2ms", "rti<=0.5ms", "paired>=25x",
                "rate (paper 175 Hz)");
    for (Instance i : kAllInstances) {
      const double w2 = get(key("warm", i, "riccati_2t")), r2 = get(key("rti", i, "riccati_2t"));
      const double ratio = paired_[key("paired", i, "ipopt_vs_riccati_2t") + "#ratio"];
      std::printf("%-16s %6.2f %-6s %6.3f %-6s %9.1fx %-6s %13.0f Hz warm\n", name(i), w2,
                  verdict(w2, w2 <= 2.0), r2, verdict(r2, r2 <= 0.5), ratio,
                  verdict(ratio, ratio >= 25.0), w2 > 0.0 ? 1e3 / w2 : 0.0);
    }
    std::printf(
        "paper (Sec. V-B): 175 +- 11 Hz (5.7 ms per solve), CasADi + Fatrop on an i7-13700\n");
  }

  void table(const std::map<std::string, double>& m) {
    auto get = [&](const std::string& k) {
      auto it = m.find(k);
      return it == m.end() ? 0.0 : it->second;
    };
    std::printf("%-16s %7s %7s %8s %9s %7s %7s %8s %7s %10s %7s %7s %8s %11s\n", "instance", "cold",
                "warm", "warm_p99", "warm_newt", "rti", "rti_p99", "warm_2t", "rti_2t",
                "ipopt_warm", "ip/warm", "ip/rti", "ip/warm2t", "it warm/ip");
    for (Instance i : kAllInstances) {
      const double c = get(key("cold", i, "riccati")), w = get(key("warm", i, "riccati")),
                   r = get(key("rti", i, "riccati")), ip = get(key("warm", i, "ipopt")),
                   w2 = get(key("warm", i, "riccati_2t")), r2 = get(key("rti", i, "riccati_2t"));
      std::printf(
          "%-16s %7.3f %7.3f %8.3f %9.3f %7.3f %7.3f %8.3f %7.3f %10.3f %7.1f %7.1f %8.1f "
          "%5.1f/%-5.1f\n",
          name(i), c, w, p99_[key("warm", i, "riccati")], get(key("warm", i, "riccati_newton")), r,
          p99_[key("rti", i, "riccati")], w2, r2, ip, ip / w, ip / r, ip / w2,
          iters_[key("warm", i, "riccati")], iters_[key("warm", i, "ipopt")]);
    }
    std::printf("horizon sweep (warm, stance_forward):\n");
    for (int N : {10, 25, 50, 75, 100}) {
      const std::string k = "sweep_warm/stance_forward/riccati/N=" + std::to_string(N);
      std::printf("  N=%3d %9.3f ms  %7.1f us/stage  %5.1f iterations  %7.1f us/stage/iteration\n",
                  N, get(k), 1e3 * get(k) / N, iters_[k],
                  1e3 * get(k) / N / std::max(1.0, iters_[k]));
    }
  }
  std::map<std::string, double> real_, cpu_, iters_, p99_, p50_, paired_;
};

}  // namespace

int main(int argc, char** argv) {
  pedi::bench::addContext();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  registerAll();
  SummaryReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  return 0;
}
