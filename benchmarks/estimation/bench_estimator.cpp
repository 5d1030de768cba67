// One StateEstimator::update() step: attitude filter with its gyro bias, Kalman prediction
// (position, velocity, accelerometer bias), forward kinematics, both wheels' rolling and height
// measurements (both wheels in contact, the common case). And one ObjectObserver step with its
// input from the estimator (the right wheel on the object).
#include <benchmark/benchmark.h>

#include "common/bench_context.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "pedi/estimation/object_observer.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace {

const pedi::rbd::RobotModel& tron1() {
  static const pedi::rbd::RobotModel m = pedi::rbd::RobotModel::fromUrdfFile(
      std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf");
  return m;
}

/// A 1 kHz sequence of slowly varying sensor samples (driving, rocking).
std::vector<pedi::EstimatorInput> inputs(int n) {
  const pedi::rbd::RobotModel& m = tron1();
  std::vector<pedi::EstimatorInput> v(n);
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k, ph = 2.0 * M_PI * k / n;
    pedi::EstimatorInput& in = v[k];
    in.time_s = t;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.05 * std::sin(ph), Eigen::Vector3d::UnitY()));
    in.imu.quat_wxyz << q.w(), q.x(), q.y(), q.z();
    in.imu.gyro_radps << 0.01 * std::cos(ph), 0.05 * std::cos(ph), 0.5;
    in.imu.acc_mps2 = q.toRotationMatrix().transpose() * Eigen::Vector3d(0.1, 0.5, 9.81);
    in.joint_q = Eigen::VectorXd::Zero(m.numJoints());
    in.joint_dq = Eigen::VectorXd::Zero(m.numJoints());
    for (int i = 0; i < m.numJoints(); ++i) {
      in.joint_q[i] = 0.2 * std::sin(ph + i);
      in.joint_dq[i] = m.joints()[i].name.rfind("wheel", 0) == 0 ? 4.0 : 0.1 * std::cos(ph);
    }
  }
  return v;
}

void BM_StateEstimatorUpdate(benchmark::State& state) {
  pedi::StateEstimator est(tron1());
  std::vector<pedi::EstimatorInput> in = inputs(1000);
  long k = 0;
  double t_off = 0.0;
  for (auto _ : state) {
    pedi::EstimatorInput& x = in[k % 1000];
    x.time_s = 1e-3 * (k % 1000) + t_off;
    benchmark::DoNotOptimize(est.update(x));
    if (++k % 1000 == 0) t_off += 1.0;
  }
}
BENCHMARK(BM_StateEstimatorUpdate)->Unit(benchmark::kMicrosecond);

void BM_ObjectObserverUpdate(benchmark::State& state) {
  pedi::StateEstimator est(tron1());
  std::vector<pedi::EstimatorInput> in = inputs(1000);
  in[0].modes = {pedi::ContactMode::Ground, pedi::ContactMode::Object};
  est.update(in[0]);
  pedi::ObjectObserver obs;
  pedi::ObjectObserverInput oin;
  const Eigen::Vector3d force(-30.0, 0.0, 100.0);
  long k = 0;
  for (auto _ : state) {
    pedi::objectObserverInput(est, obs.config().axis_W, 1e-3 * ++k, 1, force, oin);
    benchmark::DoNotOptimize(obs.update(oin));
  }
}
BENCHMARK(BM_ObjectObserverUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace

PEDI_BENCHMARK_MAIN();
