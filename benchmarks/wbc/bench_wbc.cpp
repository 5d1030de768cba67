// Whole-body controller and its dense QP: per-tick solve times, cold and warm, and Ipopt on the
// same QP in the same run. The WBC benchmarks time each call and report p50/p99 counters (us).
#include <benchmark/benchmark.h>

#include "common/bench_context.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "pedi/qp/dense_qp.hpp"
#include "pedi/qp/ipopt_qp.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"
#include "qp/qp_test_problems.hpp"
#include "wbc/wbc_test_util.hpp"

namespace {

using pedi::DenseQpData;
using pedi::DenseQpSolver;
using pedi::Wbc;
using pedi::WbcConfig;
using pedi::WbcReference;
using pedi::WbcState;

const pedi::rbd::RobotModel& tron1() {
  static const pedi::rbd::RobotModel m =
      pedi::rbd::RobotModel::fromUrdfFile(pedi::test::tron1UrdfPath());
  return m;
}

/// A smooth 800 Hz tick sequence: joints, base and velocities oscillate; references are the
/// same offsets from the current state at every tick, plus an accelerating torso request that
/// keeps friction and torque constraints active part of the time.
struct Trajectory {
  std::vector<WbcState> states;
  std::vector<WbcReference> refs;
};

const Trajectory& trajectory() {
  static const Trajectory t = [] {
    Trajectory tr;
    const WbcConfig cfg = WbcConfig::tron1();
    std::mt19937 rng(42);
    const WbcState s0 = pedi::test::randomState(tron1(), rng, 0.1, 0.5);
    const int N = 400;
    for (int k = 0; k < N; ++k) {
      const double ph = 2.0 * M_PI * k / N;
      WbcState s = s0;
      for (const auto& j : tron1().joints()) {
        s.q[j.idx_q] += 0.05 * std::sin(ph + j.idx_q);
        s.v[j.idx_v] = 0.5 * std::cos(ph + j.idx_v);
      }
      s.v.head<6>() *= std::cos(ph);
      std::mt19937 same(7);  // same reference offsets at every tick
      WbcReference r = pedi::test::referenceNear(tron1(), cfg, s, same, 0.03);
      r.torso_acceleration.x() = 6.0 * std::sin(ph);
      r.wheels[0].force.x() = 80.0 * std::sin(2 * ph);
      if (k >= N / 2 && k < N / 2 + 40) r.wheels[1].mode = pedi::ContactMode::Swing;
      tr.states.push_back(s);
      tr.refs.push_back(r);
    }
    return tr;
  }();
  return t;
}

/// The WBC's own QPs along the trajectory (what the dense solver sees in the loop): the reduced
/// QP in (tau, lambda) (default) or the full one in (qdd, tau, lambda) with the dynamics rows.
const std::vector<DenseQpData>& wbcQps(bool eliminate) {
  auto make = [](bool elim) {
    std::vector<DenseQpData> out;
    WbcConfig cfg = WbcConfig::tron1();
    cfg.eliminate_dynamics = elim;
    Wbc wbc(tron1(), cfg);
    const Trajectory& tr = trajectory();
    for (std::size_t k = 0; k < tr.states.size(); ++k) {
      wbc.solve(tr.states[k], tr.refs[k]);
      out.push_back(wbc.lastQp());
    }
    return out;
  };
  static const std::vector<DenseQpData> reduced = make(true);
  static const std::vector<DenseQpData> full = make(false);
  return eliminate ? reduced : full;
}

void setPercentiles(benchmark::State& state, std::vector<double>& samples_us) {
  if (samples_us.empty()) return;
  std::sort(samples_us.begin(), samples_us.end());
  auto pct = [&](double p) {
    const std::size_t i = std::min(samples_us.size() - 1,
                                   static_cast<std::size_t>(p * (samples_us.size() - 1) + 0.5));
    return samples_us[i];
  };
  state.counters["p50_us"] = pct(0.50);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = samples_us.back();
}

// ---- the full WBC tick: rbd update + task assembly + QP -------------------------------------
void runWbc(benchmark::State& state, bool warm, bool eliminate) {
  WbcConfig cfg = WbcConfig::tron1();
  cfg.qp_warm_start = warm;
  cfg.eliminate_dynamics = eliminate;
  Wbc wbc(tron1(), cfg);
  const Trajectory& tr = trajectory();
  std::vector<double> samples;
  samples.reserve(1 << 20);
  std::size_t k = 0;
  long iters = 0, fails = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const pedi::WbcCommand& c = wbc.solve(tr.states[k], tr.refs[k]);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(c.tau.data());
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    state.SetIterationTime(us * 1e-6);
    if (samples.size() < samples.capacity()) samples.push_back(us);
    iters += c.qp_iterations;
    fails += c.status != pedi::WbcStatus::Solved;
    k = (k + 1) % tr.states.size();
  }
  setPercentiles(state, samples);
  state.counters["qp_iters"] = static_cast<double>(iters) / static_cast<double>(state.iterations());
  state.counters["failures"] = static_cast<double>(fails);
  state.SetLabel(pedi::bench::cpuModel());
}
void BM_WbcSolveWarm(benchmark::State& state) { runWbc(state, true, true); }
void BM_WbcSolveCold(benchmark::State& state) { runWbc(state, false, true); }
void BM_WbcFullQpWarm(benchmark::State& state) { runWbc(state, true, false); }
void BM_WbcFullQpCold(benchmark::State& state) { runWbc(state, false, false); }
BENCHMARK(BM_WbcSolveWarm)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WbcSolveCold)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WbcFullQpWarm)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WbcFullQpCold)->UseManualTime()->Unit(benchmark::kMicrosecond);

// ---- the dense QP alone, on the WBC's QPs ---------------------------------------------------
void runDense(benchmark::State& state, bool warm, bool eliminate) {
  const auto& qps = wbcQps(eliminate);
  DenseQpSolver qp(qps[0].g.size(), qps[0].b_eq.size(), qps[0].l.size());
  qp.settings().warm_start = warm;
  std::size_t k = 0;
  long iters = 0;
  for (auto _ : state) {
    const pedi::DenseQpResult& r = qp.solve(qps[k]);
    benchmark::DoNotOptimize(r.z.data());
    iters += r.iterations;
    k = (k + 1) % qps.size();
  }
  state.counters["qp_iters"] = static_cast<double>(iters) / static_cast<double>(state.iterations());
}
void BM_DenseQpWbcWarm(benchmark::State& state) { runDense(state, true, true); }
void BM_DenseQpWbcCold(benchmark::State& state) { runDense(state, false, true); }
void BM_DenseQpWbcFullWarm(benchmark::State& state) { runDense(state, true, false); }
void BM_DenseQpWbcFullCold(benchmark::State& state) { runDense(state, false, false); }
BENCHMARK(BM_DenseQpWbcWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQpWbcCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQpWbcFullWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DenseQpWbcFullCold)->Unit(benchmark::kMicrosecond);

// ---- Ipopt on the same QPs; the ratio is measured in the same benchmark ---------------------
void runIpopt(benchmark::State& state, bool eliminate) {
  const auto& qps = wbcQps(eliminate);
  const int n = static_cast<int>(qps[0].g.size()), ne = static_cast<int>(qps[0].b_eq.size()),
            ni = static_cast<int>(qps[0].l.size());
  pedi::IpoptQpSettings s;
  s.tol = 1e-8;
  pedi::IpoptQpSolver ipopt(n, ne, ni, s);
  DenseQpSolver qp(n, ne, ni);
  qp.settings().warm_start = false;
  std::size_t k = 0;
  double ipopt_s = 0.0, dense_s = 0.0, worst_gap = 0.0;
  long count = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const pedi::IpoptQpResult& r = ipopt.solve(qps[k]);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.z.data());
    state.PauseTiming();
    // The dense solver (cold) on the same QP, 20 times to beat the clock resolution.
    const auto t2 = std::chrono::steady_clock::now();
    for (int rep = 0; rep < 20; ++rep) benchmark::DoNotOptimize(qp.solve(qps[k]).z.data());
    const auto t3 = std::chrono::steady_clock::now();
    if (r.status == pedi::QpStatus::Solved) {
      worst_gap = std::max(worst_gap, (r.z - qp.result().z).lpNorm<Eigen::Infinity>());
    }
    ipopt_s += std::chrono::duration<double>(t1 - t0).count();
    dense_s += std::chrono::duration<double>(t3 - t2).count() / 20.0;
    ++count;
    state.ResumeTiming();
    k = (k + 7) % qps.size();
  }
  state.counters["ipopt_over_dense_cold"] = ipopt_s / dense_s;
  state.counters["max_z_gap"] = worst_gap;
  state.counters["ipopt_iters"] = static_cast<double>(ipopt.result().iterations);
}
void BM_IpoptWbcQp(benchmark::State& state) { runIpopt(state, true); }
void BM_IpoptWbcFullQp(benchmark::State& state) { runIpopt(state, false); }
BENCHMARK(BM_IpoptWbcQp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IpoptWbcFullQp)->Unit(benchmark::kMicrosecond);

// ---- random QPs of the WBC's size (the QP test family) --------------------------------------
void BM_DenseQpRandomCold(benchmark::State& state) {
  pedi::test::QpGenerator gen(1);
  std::vector<DenseQpData> qps;
  for (int i = 0; i < 50; ++i) qps.push_back(gen.feasible());
  DenseQpSolver qp(pedi::test::kWbcN, pedi::test::kWbcNeq, pedi::test::kWbcNineq);
  qp.settings().warm_start = false;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(qp.solve(qps[k]).z.data());
    k = (k + 1) % qps.size();
  }
}
BENCHMARK(BM_DenseQpRandomCold)->Unit(benchmark::kMicrosecond);

void BM_IpoptRandom(benchmark::State& state) {
  pedi::test::QpGenerator gen(1);
  std::vector<DenseQpData> qps;
  for (int i = 0; i < 50; ++i) qps.push_back(gen.feasible());
  pedi::IpoptQpSettings s;
  s.tol = 1e-8;
  pedi::IpoptQpSolver ipopt(pedi::test::kWbcN, pedi::test::kWbcNeq, pedi::test::kWbcNineq, s);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ipopt.solve(qps[k]).z.data());
    k = (k + 1) % qps.size();
  }
}
BENCHMARK(BM_IpoptRandom)->Unit(benchmark::kMicrosecond);

}  // namespace

PEDI_BENCHMARK_MAIN();
