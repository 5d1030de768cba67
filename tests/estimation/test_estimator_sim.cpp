// The state estimator on the MuJoCo robot. The locomotion controller drives on the true state
// while the estimator runs beside it on sense() (encoders + IMU, with SensorNoise::tron1() where
// stated); its estimate is compared with the truth. The last test closes the loop on the
// estimate (ClosedLoopConfig::use_estimator). Bounds were written before the first run.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pedi/control/locomotion_controller.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/rbd/trb_from_urdf.hpp"
#include "pedi/sim/closed_loop.hpp"
#include "sim/closed_loop_rig.hpp"

namespace pedi {
namespace {

/// Errors of the estimate against the truth over a run (from `from_s` on; the drift over the
/// whole run). The robot starts 1 mm above the ground and drops onto it in the first 15 ms, so
/// the statistics start at 0.1 s.
struct Errors {
  double rms_velocity_mps = 0.0;  ///< |v_est - v_true|, base linear velocity in W
  double rms_height_m = 0.0;
  double rms_tilt_rad = 0.0;  ///< angle between the estimated and true gravity directions
  double xy_drift_m_per_min = 0.0, yaw_drift_rad_per_min = 0.0;  ///< end error / run time
  double max_velocity_error_mps = 0.0;
  long samples = 0;
  long used[2] = {0, 0}, rejected[2] = {0, 0};  ///< steps a wheel in contact passed / failed
};

/// The shared closed-loop rig (controller on the true state) with the estimator beside it.
struct Rig : test::ClosedLoopRig {
  std::unique_ptr<StateEstimator> est;
  EstimatorInput in;

  explicit Rig(bool noise) {
    if (noise) sim_cfg.noise = sim::SensorNoise::tron1();
    start();
    est = std::make_unique<StateEstimator>(robot);
    est->reset(q.head<3>(), v.head<3>());
    in.joint_q.resize(robot.numJoints());
    in.joint_dq.resize(robot.numJoints());
  }

  /// Runs `seconds`; `each(t)` before every 1 kHz estimator step (set commands, in.modes).
  Errors run(double seconds, double from_s, const std::function<void(double)>& each) {
    Errors e;
    double se_v = 0, se_h = 0, se_t = 0;
    long step = 0;
    const double t0 = sim->time();
    loop->run(seconds, [&] {
      if (++step % 4) return;  // physics at 4 kHz, estimator at 1 kHz
      const double t = sim->time();
      for (int i = 0; i < 2; ++i) in.modes[i] = ctrl->wbcReference().wheels[i].mode;
      each(t);
      const sim::SensorReading& r = sim->sense();
      in.time_s = r.time_s;
      in.imu = {r.imu.quat_wxyz, r.imu.gyro_radps, r.imu.acc_mps2};
      in.joint_q = r.q;
      in.joint_dq = r.dq;
      const EstimatorOutput& o = est->update(in);
      sim->trueState(q, v);
      for (int i = 0; i < 2; ++i) {
        if (in.modes[i] == ContactMode::Swing || t < t0 + from_s) continue;
        ++(o.wheel_used[i] ? e.used[i] : e.rejected[i]);
      }
      const Eigen::Matrix3d Rt = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).toRotationMatrix();
      const Eigen::Matrix3d Re =
          Eigen::Quaterniond(o.state.q[3], o.state.q[4], o.state.q[5], o.state.q[6])
              .toRotationMatrix();
      const double ev = (o.state.v.head<3>() - v.head<3>()).norm();
      if (t >= t0 + from_s) {
        se_v += ev * ev;
        se_h += std::pow(o.state.q[2] - q[2], 2);
        const Eigen::Vector3d gt = Rt.row(2).transpose(), ge = Re.row(2).transpose();
        se_t += std::pow(std::atan2(gt.cross(ge).norm(), gt.dot(ge)), 2);
        e.max_velocity_error_mps = std::max(e.max_velocity_error_mps, ev);
        ++e.samples;
      }
      const double T = t - t0;
      e.xy_drift_m_per_min = (o.state.q.head<2>() - q.head<2>()).norm() / T * 60.0;
      const double dyaw = eulerZyxFromRotation(Re).z() - eulerZyxFromRotation(Rt).z();
      e.yaw_drift_rad_per_min = std::abs(std::remainder(dyaw, 2.0 * M_PI)) / T * 60.0;
    });
    e.rms_velocity_mps = std::sqrt(se_v / e.samples);
    e.rms_height_m = std::sqrt(se_h / e.samples);
    e.rms_tilt_rad = std::sqrt(se_t / e.samples);
    return e;
  }
};

void report(const char* name, const Errors& e) {
  std::printf(
      "%s: RMS velocity %.4f m/s (max %.3f), height %.4f m, roll/pitch %.4f rad; drift x-y %.3f "
      "m/min, yaw %.4f rad/min; wheel steps used %ld/%ld, rejected %ld/%ld\n",
      name, e.rms_velocity_mps, e.max_velocity_error_mps, e.rms_height_m, e.rms_tilt_rad,
      e.xy_drift_m_per_min, e.yaw_drift_rad_per_min, e.used[0], e.used[1], e.rejected[0],
      e.rejected[1]);
  ::testing::Test::RecordProperty("rms_velocity_mps", std::to_string(e.rms_velocity_mps));
  ::testing::Test::RecordProperty("rms_height_m", std::to_string(e.rms_height_m));
  ::testing::Test::RecordProperty("rms_tilt_rad", std::to_string(e.rms_tilt_rad));
  ::testing::Test::RecordProperty("xy_drift_m_per_min", std::to_string(e.xy_drift_m_per_min));
  ::testing::Test::RecordProperty("yaw_drift_rad_per_min", std::to_string(e.yaw_drift_rad_per_min));
}

/// 0.5 m/s forward and 0.5 rad/s yaw, ramped in over 1 s from t = 0.5 s.
void driveCommand(LocomotionController& ctrl, double t) {
  const double r = std::clamp((t - 0.5) / 1.0, 0.0, 1.0);
  LocomotionCommand c;
  c.forward_speed_mps = 0.5 * r;
  c.yaw_rate_radps = 0.5 * r;
  ctrl.setCommand(c);
}

TEST(EstimatorSim, StandingWithoutNoiseMatchesTheTruth) {
  Rig r(false);
  const Errors e = r.run(2.0, 0.5, [](double) {});
  report("standing, no noise", e);
  EXPECT_LT(e.rms_velocity_mps, 2e-3);
  EXPECT_LT(e.rms_height_m, 3e-3);  // MuJoCo's soft contact: the wheel sinks ~1 mm
  // MuJoCo computes the sensors at the start of a physics step, 0.25 ms before the state that
  // trueState() returns after it: a small lag, not an estimator error.
  EXPECT_LT(e.rms_tilt_rad, 1e-4);
  EXPECT_LT((r.est->output().state.q.head<2>() - r.q.head<2>()).norm(), 2e-3);
  EXPECT_EQ(r.est->output().state.q.tail(r.robot.numJoints()), r.q.tail(r.robot.numJoints()));
  EXPECT_EQ(e.rejected[0] + e.rejected[1], 0);
}

TEST(EstimatorSim, RollingVelocityEqualsTheTrueBaseVelocityWhileDriving) {
  Rig r(false);
  WheelOdometry odo(r.robot, r.cfg.wbc.wheel_frames, r.cfg.wbc.wheel_radius_m);
  // [0] straight at 0.5 m/s (2-4 s), [1] also turning at 0.5 rad/s (5.5-7 s)
  double se[2] = {0, 0}, worst[2] = {0, 0}, speed = 0.0;
  long n[2] = {0, 0};
  r.run(7.0, 0.0, [&](double t) {
    const double ramp = std::clamp((t - 0.5) / 1.0, 0.0, 1.0);
    LocomotionCommand c;
    c.forward_speed_mps = 0.5 * ramp;
    c.yaw_rate_radps = 0.5 * std::clamp(t - 4.0, 0.0, 1.0);
    r.ctrl->setCommand(c);
    const int phase = t >= 2.0 && t < 4.0 ? 0 : t >= 5.5 ? 1 : -1;
    if (phase < 0) return;
    r.sim->trueState(r.q, r.v);
    odo.compute(r.q, r.v);
    for (int i = 0; i < 2; ++i) {
      const double e = (odo.baseVelocity(i) - r.v.head<3>()).norm();
      se[phase] += e * e;
      worst[phase] = std::max(worst[phase], e);
      ++n[phase];
    }
    speed = std::max(speed, r.v.head<2>().norm());
  });
  const double rms0 = std::sqrt(se[0] / n[0]), rms1 = std::sqrt(se[1] / n[1]);
  std::printf(
      "rolling velocity vs truth: straight RMS %.4f m/s (max %.4f), turning RMS %.4f m/s "
      "(max %.4f), speed up to %.2f m/s\n",
      rms0, worst[0], rms1, worst[1], speed);
  RecordProperty("rms_straight_mps", std::to_string(rms0));
  RecordProperty("rms_turning_mps", std::to_string(rms1));
  EXPECT_GT(speed, 0.4);
  EXPECT_LT(rms0, 0.01);
  EXPECT_LT(worst[0], 0.05);
  // Turning, a 5 cm wide wheel scrubs: its edge, where MuJoCo puts the contact, moves at
  // yaw rate x half width = 0.5 x 0.025 m/s relative to the centre plane the model rolls on.
  EXPECT_LT(rms1, 0.02);
  EXPECT_LT(worst[1], 0.05);
}

TEST(EstimatorSim, DrivingWithTron1NoiseStaysCloseToTheTruth) {
  Rig r(true);
  const Errors e = r.run(10.0, 0.1, [&](double t) { driveCommand(*r.ctrl, t); });
  report("driving 0.5 m/s + 0.5 rad/s, tron1 noise", e);
  EXPECT_LT(e.rms_velocity_mps, 0.05);
  EXPECT_LT(e.rms_height_m, 0.01);
  EXPECT_LT(e.rms_tilt_rad, 0.01);
  EXPECT_LT(e.xy_drift_m_per_min, 0.5);
  EXPECT_LT(e.yaw_drift_rad_per_min, 0.05);
  EXPECT_GT(e.used[0] + e.used[1], 0.95 * (e.used[0] + e.used[1] + e.rejected[0] + e.rejected[1]));
}

TEST(EstimatorSim, OneWheelSwingLeavesTheOtherToMeasure) {
  Rig r(true);
  const Errors e = r.run(6.0, 0.1, [&](double t) {
    driveCommand(*r.ctrl, t);
    r.in.modes[0] = ContactMode::Swing;  // told the left wheel is in the air
  });
  report("left wheel scheduled as swing", e);
  EXPECT_EQ(e.used[0] + e.rejected[0], 0);
  EXPECT_EQ(r.est->output().contact_trust[0], 0.0);
  EXPECT_LT(e.rms_velocity_mps, 0.08);
  EXPECT_LT(e.rms_height_m, 0.015);
}

TEST(EstimatorSim, LateralStepWithTheScheduleKeepsTheVelocityBounded) {
  Rig r(true);
  const Errors e = r.run(5.0, 0.1, [&](double) {
    LocomotionCommand c;
    c.step.wheel = 0;
    c.step.lift_time_s = 2.0;
    c.step.touchdown_time_s = 2.3;
    c.step.lateral_offset_m = 0.08;
    r.ctrl->setCommand(c);
  });
  report("lateral step of the left wheel", e);
  EXPECT_LT(e.rms_velocity_mps, 0.05);
  EXPECT_LT(e.max_velocity_error_mps, 0.3);
  EXPECT_LT(e.rms_height_m, 0.015);
}

TEST(EstimatorSim, SlippingWheelIsRejectedAndTheVelocityStaysBounded) {
  Rig r(true);
  mjModel* m = r.sim->model();
  const int pair = mj_name2id(m, mjOBJ_PAIR, "wheel_L_ground");
  ASSERT_GE(pair, 0);
  WheelOdometry odo(r.robot, r.cfg.wbc.wheel_frames, r.cfg.wbc.wheel_radius_m);
  long rejected_slip = 0, steps_slip = 0;
  double worst_slip = 0.0;
  const Errors e = r.run(8.0, 0.1, [&](double t) {
    driveCommand(*r.ctrl, t);
    const bool slippery = t > 3.0 && t < 6.0;  // the left wheel on ice for 3 s
    m->pair_friction[5 * pair] = m->pair_friction[5 * pair + 1] = slippery ? 0.02 : 0.8;
    if (slippery) {
      ++steps_slip;
      rejected_slip += !r.est->output().wheel_used[0];
      r.sim->trueState(r.q, r.v);
      // the true slip: velocity of the left wheel's contact point
      odo.compute(r.q, r.v);
      worst_slip = std::max(worst_slip, (odo.baseVelocity(0) - r.v.head<3>()).norm());
    }
  });
  report("left wheel on ice (friction 0.02) for 3 s", e);
  std::printf("slip up to %.3f m/s; left wheel rejected in %ld of %ld steps on ice\n", worst_slip,
              rejected_slip, steps_slip);
  EXPECT_GT(worst_slip, 0.1) << "the wheel did not slip: the test proves nothing";
  EXPECT_GT(rejected_slip, 0);
  EXPECT_LT(e.rms_velocity_mps, 0.08);
  EXPECT_LT(e.max_velocity_error_mps, 0.3);
}

/// One recorded 1 kHz sample: what the estimator reads and the truth.
struct RecordedSample {
  EstimatorInput in;
  Eigen::VectorXd q, v;
  Eigen::Vector3d gyro_bias, acc_bias;
};

/// The errors of an estimator replayed on a recording (from `from_s` on).
struct ReplayErrors {
  double rms_velocity_mps = 0.0, rms_tilt_rad = 0.0;
  double gyro_bias_error_radps = 0.0, acc_bias_error_mps2 = 0.0;  ///< at the end, norms
};

ReplayErrors replay(const rbd::RobotModel& robot, const StateEstimatorConfig& cfg,
                    const std::vector<RecordedSample>& rec, double from_s) {
  StateEstimator est(robot, cfg);
  est.reset(rec.front().q.head<3>(), rec.front().v.head<3>());
  ReplayErrors e;
  double se_v = 0.0, se_t = 0.0;
  long n = 0;
  for (const RecordedSample& s : rec) {
    const EstimatorOutput& o = est.update(s.in);
    if (s.in.time_s < from_s) continue;
    se_v += (o.state.v.head<3>() - s.v.head<3>()).squaredNorm();
    const Eigen::Matrix3d Rt =
        Eigen::Quaterniond(s.q[3], s.q[4], s.q[5], s.q[6]).toRotationMatrix();
    const Eigen::Matrix3d Re =
        Eigen::Quaterniond(o.state.q[3], o.state.q[4], o.state.q[5], o.state.q[6])
            .toRotationMatrix();
    const Eigen::Vector3d gt = Rt.row(2).transpose(), ge = Re.row(2).transpose();
    se_t += std::pow(std::atan2(gt.cross(ge).norm(), gt.dot(ge)), 2);
    ++n;
  }
  e.rms_velocity_mps = std::sqrt(se_v / n);
  e.rms_tilt_rad = std::sqrt(se_t / n);
  e.gyro_bias_error_radps = (est.output().gyro_bias_radps - rec.back().gyro_bias).norm();
  e.acc_bias_error_mps2 = (est.output().accelerometer_bias_mps2 - rec.back().acc_bias).norm();
  return e;
}

TEST(EstimatorSim, ImuBiasStatesReduceTheErrorOnARecordedRun) {
  // 40 s of driving (0.5 m/s + 0.5 rad/s) on the true state with biased, walking IMU sensors,
  // recorded at 1 kHz; the estimator replayed on it with and without its bias states.
  test::ClosedLoopRig r;
  r.sim_cfg.noise = sim::SensorNoise::tron1WithImuBias();
  r.start();
  std::vector<RecordedSample> rec;
  rec.reserve(40001);
  long step = 0;
  r.loop->run(40.0, [&] {
    driveCommand(*r.ctrl, r.sim->time());
    if (++step % 4) return;
    RecordedSample s;
    const sim::SensorReading& m = r.sim->sense();
    s.in.time_s = m.time_s;
    s.in.imu = {m.imu.quat_wxyz, m.imu.gyro_radps, m.imu.acc_mps2};
    s.in.joint_q = m.q;
    s.in.joint_dq = m.dq;
    for (int i = 0; i < 2; ++i) s.in.modes[i] = r.ctrl->wbcReference().wheels[i].mode;
    s.q.resize(r.robot.nq());
    s.v.resize(r.robot.nv());
    r.sim->trueState(s.q, s.v);
    s.gyro_bias = r.sim->gyroBias();
    s.acc_bias = r.sim->accelerometerBias();
    rec.push_back(std::move(s));
  });
  ASSERT_GT(rec.back().q[2], 0.6) << "fell";
  StateEstimatorConfig off;
  off.gyro_bias_time_constant_s = 0.0;
  off.initial_accelerometer_bias_std_mps2 = 0.0;
  const double from_s = 20.0;  // after the bias states have converged (tau_b = 10 s)
  const ReplayErrors with = replay(r.robot, StateEstimatorConfig{}, rec, from_s);
  const ReplayErrors without = replay(r.robot, off, rec, from_s);
  const double gb = rec.back().gyro_bias.norm(), ab = rec.back().acc_bias.norm();
  std::printf(
      "IMU bias (gyro %.4f rad/s, acc %.3f m/s^2 at the end), 20-40 s: with bias states RMS "
      "velocity %.4f m/s, roll/pitch %.4f rad, bias errors %.4f rad/s, %.3f m/s^2; without RMS "
      "velocity %.4f m/s, roll/pitch %.4f rad\n",
      gb, ab, with.rms_velocity_mps, with.rms_tilt_rad, with.gyro_bias_error_radps,
      with.acc_bias_error_mps2, without.rms_velocity_mps, without.rms_tilt_rad);
  RecordProperty("with_rms_velocity_mps", std::to_string(with.rms_velocity_mps));
  RecordProperty("without_rms_velocity_mps", std::to_string(without.rms_velocity_mps));
  RecordProperty("with_rms_tilt_rad", std::to_string(with.rms_tilt_rad));
  RecordProperty("without_rms_tilt_rad", std::to_string(without.rms_tilt_rad));
  EXPECT_LT(with.gyro_bias_error_radps, 0.3 * gb);
  EXPECT_LT(with.acc_bias_error_mps2, 0.3 * ab);
  EXPECT_LT(with.rms_velocity_mps, 0.8 * without.rms_velocity_mps);
  EXPECT_LT(with.rms_tilt_rad, 0.8 * without.rms_tilt_rad);
  EXPECT_LT(with.rms_velocity_mps, 0.05);
  EXPECT_LT(with.rms_tilt_rad, 0.01);
}

TEST(EstimatorSim, ClosedLoopOnTheEstimateDrives) {
  test::ClosedLoopRig r;
  r.sim_cfg.noise = sim::SensorNoise::tron1();
  r.loop_cfg.use_estimator = true;
  r.start();
  sim::MujocoSim& sim = *r.sim;
  LocomotionController& ctrl = *r.ctrl;
  sim::ClosedLoopRunner& loop = *r.loop;
  ASSERT_NE(loop.estimator(), nullptr);
  Eigen::VectorXd& q = r.q;
  Eigen::VectorXd& v = r.v;
  double se_v = 0.0, se_w = 0.0, min_z = 1.0;
  long n = 0;
  loop.run(10.0, [&] {
    const double t = sim.time();
    driveCommand(ctrl, t);
    sim.trueState(q, v);
    min_z = std::min(min_z, q[2]);
    if (t < 2.5) return;
    const sim::TorsoMotion mo = sim::torsoMotion(q, v);
    se_v += std::pow(mo.forward_speed_mps - 0.5, 2);
    se_w += std::pow(mo.omega_W.z() - 0.5, 2);
    ++n;
  });
  const double rmse_v = std::sqrt(se_v / n), rmse_w = std::sqrt(se_w / n);
  std::printf("closed loop on the estimate: RMSE forward %.3f m/s, yaw rate %.3f rad/s\n", rmse_v,
              rmse_w);
  RecordProperty("rmse_forward_mps", std::to_string(rmse_v));
  RecordProperty("rmse_yaw_radps", std::to_string(rmse_w));
  EXPECT_GT(min_z, 0.6) << "fell";
  EXPECT_LT(rmse_v, 0.1);
  EXPECT_LT(rmse_w, 0.15);
  EXPECT_EQ(ctrl.stats().wbc_failures, 0);
  EXPECT_EQ(loop.estimator()->output().rejected_inputs, 0);
}

}  // namespace
}  // namespace pedi
