// Real-time factor of the closed loop: the simulated Tron1 drives a circle (0.5 m/s, 0.5 rad/s)
// under the locomotion controller, one thread, physics at 4 kHz, state 1 kHz, WBC 800 Hz, NMPC
// at 100 Hz or 175 Hz (the paper's rate), warm-started full solves or real-time iterations. One
// iteration simulates 0.5 s, continuing the same run.
// Counters: rtf (simulated seconds per wall second, the headline) and the share of the wall time
// spent in MuJoCo, the state read-out, the WBC (with its rigid-body update) and the NMPC. The
// baseline row runs the same loop with the NMPC on the Ipopt back end (exact Hessian, same OCP).
#include <benchmark/benchmark.h>

#include <memory>

#include "common/bench_context.hpp"
#include "pedi/control/locomotion_controller.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace {

struct Loop {
  pedi::rbd::RobotModel robot =
      pedi::rbd::RobotModel::fromUrdfFile(pedi::sim::sceneFile("tron1.urdf"));
  std::unique_ptr<pedi::sim::MujocoSim> sim;
  std::unique_ptr<pedi::LocomotionController> ctrl;
  std::unique_ptr<pedi::sim::ClosedLoopRunner> loop;

  Loop(double nmpc_rate_hz, pedi::ocp::SolverBackend backend, bool rti) {
    pedi::LocomotionConfig cfg = pedi::LocomotionConfig::tron1();
    cfg.nmpc_rate_hz = nmpc_rate_hz;
    cfg.use_rti = rti;
    cfg.nmpc.backend = backend;
    sim = std::make_unique<pedi::sim::MujocoSim>(pedi::sim::sceneFile("scene_flat.xml"), robot);
    sim->reset(
        pedi::sim::standingConfiguration(robot, cfg.wbc.wheel_frames[0], cfg.wbc.wheel_radius_m));
    ctrl = std::make_unique<pedi::LocomotionController>(robot, pedi::rbd::trbParamsFromUrdf(robot), cfg);
    loop = std::make_unique<pedi::sim::ClosedLoopRunner>(*sim, *ctrl);
    loop->run(1.0);  // stand up to speed before timing
    pedi::LocomotionCommand c;
    c.forward_speed_mps = 0.5;
    c.yaw_rate_radps = 0.5;
    ctrl->setCommand(c);
    loop->run(1.0);
  }
};

void run(benchmark::State& state, double rate_hz, pedi::ocp::SolverBackend backend, bool rti,
         double chunk_s) {
  Loop l(rate_hz, backend, rti);
  const pedi::sim::ClosedLoopTiming t0 = l.loop->timing();
  double simulated = 0.0;
  for (auto _ : state) {
    l.loop->run(chunk_s);
    simulated += chunk_s;
  }
  const pedi::sim::ClosedLoopTiming& t1 = l.loop->timing();
  const double total = t1.total() - t0.total();
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["physics_share"] = (t1.physics_s - t0.physics_s) / total;
  state.counters["state_share"] = (t1.state_s - t0.state_s) / total;
  state.counters["wbc_share"] = (t1.wbc_s - t0.wbc_s) / total;
  state.counters["nmpc_share"] = (t1.nmpc_s - t0.nmpc_s) / total;
  Eigen::VectorXd q(l.robot.nq()), v(l.robot.nv());
  l.sim->trueState(q, v);
  state.counters["base_z_end"] = q[2];  // ~0.9 m: still up
  state.counters["nmpc_not_used"] = static_cast<double>(l.ctrl->stats().nmpc_failures);
}

using pedi::ocp::SolverBackend;
void BM_ClosedLoop_Solve100Hz(benchmark::State& s) {
  run(s, 100.0, SolverBackend::RiccatiIpm, false, 0.5);
}
void BM_ClosedLoop_Solve175Hz(benchmark::State& s) {
  run(s, 175.0, SolverBackend::RiccatiIpm, false, 0.5);
}
void BM_ClosedLoop_Rti100Hz(benchmark::State& s) {
  run(s, 100.0, SolverBackend::RiccatiIpm, true, 0.5);
}
void BM_ClosedLoop_Rti175Hz(benchmark::State& s) {
  run(s, 175.0, SolverBackend::RiccatiIpm, true, 0.5);
}
void BM_ClosedLoop_Solve100Hz_IpoptBaseline(benchmark::State& s) {
  run(s, 100.0, SolverBackend::Ipopt, false, 0.1);
}

}  // namespace

BENCHMARK(BM_ClosedLoop_Solve100Hz)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_ClosedLoop_Solve175Hz)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_ClosedLoop_Rti100Hz)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_ClosedLoop_Rti175Hz)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_ClosedLoop_Solve100Hz_IpoptBaseline)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);

PEDI_BENCHMARK_MAIN();
