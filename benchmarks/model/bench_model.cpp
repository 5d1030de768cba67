// Generated TRB code vs finite differences of the hand-written reference implementation.
// Run: taskset -c 1 build/benchmarks/model/bench_model --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "common/bench_context.hpp"
#include "model/sampling.hpp"
#include "model/trb_reference.hpp"
#include "pedi/generated/trb.hpp"
#include "pedi/model/trb_model.hpp"

namespace {

using namespace pedi;

struct Fixture {
  TrbParams params = TrbParams::tron1();
  double p[generated::kNumParams];
  Eigen::Matrix<double, 28, 1> x;
  Eigen::Matrix<double, 14, 1> u;
  Fixture() {
    params.toArray(p);
    test::Sampler s(42);
    x = s.trbState(params);
    u = s.trbInput();
  }
};

void BM_TrbQdd(benchmark::State& st) {
  Fixture f;
  double qdd[14];
  for (auto _ : st) {
    generated::trb_qdd(f.x.data(), f.u.data(), f.p, qdd);
    benchmark::DoNotOptimize(qdd);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TrbQdd);

void BM_TrbQddJacobians(benchmark::State& st) {
  Fixture f;
  double qdd[14], jx[14 * 28], ju[14 * 14];
  for (auto _ : st) {
    generated::trb_qdd_jac(f.x.data(), f.u.data(), f.p, qdd, jx, ju);
    benchmark::DoNotOptimize(jx);
    benchmark::DoNotOptimize(ju);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TrbQddJacobians);

void BM_TrbStepJacobians(benchmark::State& st) {
  Fixture f;
  double xn[28], A[28 * 28], B[28 * 14];
  for (auto _ : st) {
    generated::trb_step_jac(f.x.data(), f.u.data(), f.p, 0.02, xn, A, B);
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TrbStepJacobians);

void BM_Trbo1dStepJacobians(benchmark::State& st) {
  Fixture f;
  Eigen::Matrix<double, 30, 1> x;
  x << f.x.head<14>(), 0.1, f.x.tail<14>(), 0.0;
  Eigen::Matrix<double, 15, 1> u;
  u << f.u, 1.0;
  double xn[30], A[30 * 30], B[30 * 15];
  for (auto _ : st) {
    generated::trbo1d_step_jac(x.data(), u.data(), f.p, 0.02, xn, A, B);
    benchmark::DoNotOptimize(A);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Trbo1dStepJacobians);

void BM_TrbContactKinematics(benchmark::State& st) {
  Fixture f;
  double out[38];
  for (auto _ : st) {
    generated::trb_contact_kinematics(f.x.data(), f.p, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TrbContactKinematics);

void BM_TrbContactAccJacobians(benchmark::State& st) {
  Fixture f;
  double out[6], jx[6 * 28], ju[6 * 14];
  for (auto _ : st) {
    generated::trb_contact_acc_jac(f.x.data(), f.u.data(), f.p, out, jx, ju);
    benchmark::DoNotOptimize(jx);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TrbContactAccJacobians);

// Baselines: the hand-written Eigen implementation (tests/model/trb_reference.hpp).
void BM_ReferenceQdd(benchmark::State& st) {
  Fixture f;
  test::TrbReference ref{f.params};
  for (auto _ : st) {
    auto a = ref.qdd(f.x, f.u);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_ReferenceQdd);

// Forward-difference Jacobians of the reference semi-implicit step: 43 evaluations.
void BM_ReferenceStepFiniteDifference(benchmark::State& st) {
  Fixture f;
  test::TrbReference ref{f.params};
  const double dt = 0.02;
  auto step = [&](const Eigen::Matrix<double, 28, 1>& x, const Eigen::Matrix<double, 14, 1>& u) {
    Eigen::Matrix<double, 28, 1> xn;
    xn.tail<14>() = x.tail<14>() + dt * ref.qdd(x, u);
    xn.head<14>() = x.head<14>() + dt * xn.tail<14>();
    return xn;
  };
  Eigen::Matrix<double, 28, 28> A;
  Eigen::Matrix<double, 28, 14> B;
  for (auto _ : st) {
    const Eigen::Matrix<double, 28, 1> x0 = step(f.x, f.u);
    for (int j = 0; j < 28; ++j) {
      Eigen::Matrix<double, 28, 1> xp = f.x;
      const double h = 1e-7 * std::max(1.0, std::abs(xp(j)));
      xp(j) += h;
      A.col(j) = (step(xp, f.u) - x0) / h;
    }
    for (int j = 0; j < 14; ++j) {
      Eigen::Matrix<double, 14, 1> up = f.u;
      const double h = 1e-7 * std::max(1.0, std::abs(up(j)));
      up(j) += h;
      B.col(j) = (step(f.x, up) - x0) / h;
    }
    benchmark::DoNotOptimize(A);
    benchmark::DoNotOptimize(B);
  }
}
BENCHMARK(BM_ReferenceStepFiniteDifference);

}  // namespace

PEDI_BENCHMARK_MAIN();
