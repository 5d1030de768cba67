// One full rigid-body update for Tron1 per tick: FK + CRBA + RNEA + both wheels' rolling-contact
// Jacobians and Jdot*v (WheelContact::compute), the work the WBC does every 1.25 ms.
// With MuJoCo, BM_MujocoSameQuantitiesTron1 times MuJoCo 2.2.2 on the same robot in the same run
// (it does less: no contact-point Jdot*v).
// Run pinned: taskset -c 1 ./bench_rbd --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>
#ifdef PEDI_BENCH_HAS_MUJOCO
#include <mujoco/mujoco.h>
#endif

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace {

using namespace pedi::rbd;

struct Setup {
  RobotModel model =
      RobotModel::fromUrdfFile(std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf");
  RobotData data{model};
  WheelContact left{model, "wheel_L_Link", 0.127};
  WheelContact right{model, "wheel_R_Link", 0.127};
  Eigen::VectorXd q, v;
  Setup() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q = model.neutralConfiguration();
    v = Eigen::VectorXd::Zero(model.nv());
    q(2) = 0.9;
    for (int i = 7; i < model.nq(); ++i) q(i) = 0.3 * u(rng);
    for (int i = 0; i < model.nv(); ++i) v(i) = u(rng);
  }
};

void BM_RbdFullUpdateTron1(benchmark::State& state) {
  Setup s;
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  for (auto _ : state) {
    update(s.model, s.data, s.q, s.v);
    s.left.compute(s.model, s.data, n);
    s.right.compute(s.model, s.data, n);
    benchmark::DoNotOptimize(s.data.M.data());
    benchmark::DoNotOptimize(s.data.nle.data());
    benchmark::DoNotOptimize(s.left.jdotv_point.data());
    benchmark::DoNotOptimize(s.right.J_point.data());
    benchmark::ClobberMemory();
  }
  state.counters["nv"] = s.model.nv();
}
BENCHMARK(BM_RbdFullUpdateTron1)->Unit(benchmark::kMicrosecond);

void BM_RbdForwardKinematics(benchmark::State& state) {
  Setup s;
  for (auto _ : state) {
    forwardKinematics(s.model, s.data, s.q, s.v);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RbdForwardKinematics)->Unit(benchmark::kMicrosecond);

void BM_RbdCrba(benchmark::State& state) {
  Setup s;
  forwardKinematics(s.model, s.data, s.q, s.v);
  for (auto _ : state) {
    crba(s.model, s.data);
    benchmark::DoNotOptimize(s.data.M.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RbdCrba)->Unit(benchmark::kMicrosecond);

void BM_RbdNonLinearEffects(benchmark::State& state) {
  Setup s;
  forwardKinematics(s.model, s.data, s.q, s.v);
  for (auto _ : state) {
    nonLinearEffects(s.model, s.data);
    benchmark::DoNotOptimize(s.data.nle.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RbdNonLinearEffects)->Unit(benchmark::kMicrosecond);

void BM_RbdTwoWheelContacts(benchmark::State& state) {
  Setup s;
  forwardKinematics(s.model, s.data, s.q, s.v);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  for (auto _ : state) {
    s.left.compute(s.model, s.data, n);
    s.right.compute(s.model, s.data, n);
    benchmark::DoNotOptimize(s.left.J_point.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RbdTwoWheelContacts)->Unit(benchmark::kMicrosecond);

#ifdef PEDI_BENCH_HAS_MUJOCO
// The same quantities from MuJoCo on the project MJCF (same robot): kinematics, composite
// inertia, dense mass matrix, velocities, bias forces, two wheel-centre Jacobians.
void BM_MujocoSameQuantitiesTron1(benchmark::State& state) {
  Setup s;
  char err[512] = {0};
  const std::string path = std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.xml";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  if (!m) {
    state.SkipWithError(err);
    return;
  }
  mjData* d = mj_makeData(m);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = s.q(i);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = s.v(i);
  std::vector<mjtNum> fullM(m->nv * m->nv), jacp(3 * m->nv), jacp2(3 * m->nv);
  const int wl = mj_name2id(m, mjOBJ_BODY, "wheel_L_Link");
  const int wr = mj_name2id(m, mjOBJ_BODY, "wheel_R_Link");
  for (auto _ : state) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, fullM.data(), d->qM);
    mj_comVel(m, d);
    mj_rne(m, d, 0, d->qfrc_bias);
    mj_jacBody(m, d, jacp.data(), nullptr, wl);
    mj_jacBody(m, d, jacp2.data(), nullptr, wr);
    benchmark::DoNotOptimize(fullM.data());
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(jacp2.data());
    benchmark::ClobberMemory();
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_MujocoSameQuantitiesTron1)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
#if PEDI_NATIVE_BUILD
  benchmark::AddCustomContext("pedi_native", "on (-march=native)");
#else
  benchmark::AddCustomContext("pedi_native", "off");
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
