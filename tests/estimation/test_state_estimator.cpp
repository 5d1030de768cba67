// The state estimator on the rbd model alone: a static robot with exact sensors is estimated
// exactly, bad input keeps the last estimate, the configuration is validated, and update()
// allocates nothing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/alloc_counter.hpp"
#include "pedi/estimation/state_estimator.hpp"
#include "pedi/rbd/algorithms.hpp"

namespace pedi {
namespace {

const rbd::RobotModel& tron1() {
  static const rbd::RobotModel m =
      rbd::RobotModel::fromUrdfFile(std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf");
  return m;
}

/// Tron1 at rest on flat ground: joints bent a little, base rolled/pitched/yawed, both wheels
/// touching z = 0 (the base height is chosen so that the lower contact point is on the ground;
/// with no roll both are).
struct StaticScene {
  Eigen::VectorXd q;
  EstimatorInput in;
};

StaticScene staticScene(double pitch, double yaw) {
  const rbd::RobotModel& m = tron1();
  StaticScene s;
  s.q = m.neutralConfiguration();
  for (const auto& j : m.joints()) {  // the right leg's hip and knee axes are mirrored
    const double side = j.name.find("_R_") != std::string::npos ? -1.0 : 1.0;
    if (j.name.rfind("hip", 0) == 0) s.q[j.idx_q] = 0.3 * side;
    if (j.name.rfind("knee", 0) == 0) s.q[j.idx_q] = -0.5 * side;
  }
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  s.q.segment<4>(3) << qb.w(), qb.x(), qb.y(), qb.z();
  s.q.head<3>() << 0.3, -0.2, 0.0;
  rbd::RobotData d(m);
  rbd::WheelContact c(m, "wheel_L_Link", 0.127), cr(m, "wheel_R_Link", 0.127);
  rbd::forwardKinematics(m, d, s.q, Eigen::VectorXd::Zero(m.nv()));
  c.compute(m, d, Eigen::Vector3d::UnitZ());
  cr.compute(m, d, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(c.point_W.z(), cr.point_W.z(), 1e-12) << "both wheels must touch the ground";
  s.q[2] = -c.point_W.z();
  s.in.imu.quat_wxyz = s.q.segment<4>(3);
  s.in.imu.gyro_radps.setZero();
  s.in.imu.acc_mps2 = qb.toRotationMatrix().transpose() * Eigen::Vector3d(0, 0, 9.81);
  s.in.joint_q = s.q.tail(m.numJoints());
  s.in.joint_dq = Eigen::VectorXd::Zero(m.numJoints());
  return s;
}

TEST(StateEstimator, StaticRobotWithExactSensorsIsEstimatedExactly) {
  for (double pitch : {0.0, 0.15}) {
    StaticScene s = staticScene(pitch, 0.7);
    StateEstimator est(tron1());
    est.reset(Eigen::Vector3d(s.q[0], s.q[1], 0.0));  // height unknown (0), found from contact
    for (int k = 0; k < 1000; ++k) {
      s.in.time_s = 1e-3 * k;
      ASSERT_EQ(est.update(s.in).status, EstimatorStatus::Ok);
    }
    const EstimatorOutput& o = est.output();
    EXPECT_LT((o.state.q.head<3>() - s.q.head<3>()).norm(), 1e-6) << "pitch " << pitch;
    EXPECT_LT((o.state.q.segment<4>(3) - s.q.segment<4>(3)).norm(), 1e-12);
    EXPECT_LT((o.state.q.tail(tron1().numJoints()) - s.q.tail(tron1().numJoints())).norm(), 1e-15);
    EXPECT_LT(o.state.v.norm(), 1e-6);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(o.wheel_used[i]);
      EXPECT_GT(o.contact_trust[i], 0.99);
      EXPECT_LT(o.velocity_nis[i], 1e-6);
    }
    EXPECT_LT(o.variance[2], 1e-4);
  }
}

TEST(StateEstimator, SwingWheelsAreNotUsed) {
  StaticScene s = staticScene(0.0, 0.0);
  StateEstimator est(tron1());
  s.in.modes = {ContactMode::Swing, ContactMode::Ground};
  for (int k = 0; k < 10; ++k) {
    s.in.time_s = 1e-3 * k;
    est.update(s.in);
  }
  EXPECT_FALSE(est.output().wheel_used[0]);
  EXPECT_EQ(est.output().contact_trust[0], 0.0);
  EXPECT_TRUE(est.output().wheel_used[1]);
  s.in.modes = {ContactMode::Swing, ContactMode::Swing};
  const double var_before = est.output().variance[3];
  for (int k = 10; k < 20; ++k) {
    s.in.time_s = 1e-3 * k;
    est.update(s.in);
  }
  EXPECT_GT(est.output().variance[3], var_before) << "no wheel: the velocity variance grows";
}

TEST(StateEstimator, WheelsOnAMovingSurfaceMeasureRelativeToIt) {
  // Both wheels on an object that moves at 0.1 m/s along x, the robot still on it: the rolling
  // measurements say the base moves with the surface (the accelerometer sees no acceleration;
  // the first samples' large velocity variance lets the measurement in).
  StaticScene s = staticScene(0.0, 0.3);
  StateEstimator est(tron1());
  est.reset(Eigen::Vector3d(s.q[0], s.q[1], s.q[2]));
  s.in.modes = {ContactMode::Object, ContactMode::Object};
  s.in.surface_velocity_W = {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.1, 0, 0)};
  for (int k = 0; k < 200; ++k) {
    s.in.time_s = 1e-3 * k;
    ASSERT_EQ(est.update(s.in).status, EstimatorStatus::Ok);
  }
  EXPECT_NEAR(est.output().state.v[0], 0.1, 2e-3);
  EXPECT_NEAR(est.output().state.v[1], 0.0, 2e-3);
  s.in.time_s = 0.5;
  s.in.surface_velocity_W[1].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(est.update(s.in).status, EstimatorStatus::InvalidInput);
}

TEST(StateEstimator, BadInputKeepsTheLastEstimate) {
  StaticScene s = staticScene(0.1, 0.0);
  StateEstimator est(tron1());
  for (int k = 0; k < 100; ++k) {
    s.in.time_s = 1e-3 * k;
    est.update(s.in);
  }
  const WbcState good = est.output().state;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expectKept = [&](EstimatorInput in, const char* what) {
    const EstimatorOutput& o = est.update(in);
    EXPECT_EQ(o.status, EstimatorStatus::InvalidInput) << what;
    EXPECT_EQ(o.state.q, good.q) << what;
    EXPECT_EQ(o.state.v, good.v) << what;
  };
  EstimatorInput in = s.in;
  in.time_s = 0.2;
  EstimatorInput bad = in;
  bad.imu.gyro_radps.x() = nan;
  expectKept(bad, "NaN gyro");
  bad = in;
  bad.imu.quat_wxyz.setZero();
  expectKept(bad, "zero quaternion");
  bad = in;
  bad.imu.acc_mps2.z() = std::numeric_limits<double>::infinity();
  expectKept(bad, "inf accelerometer");
  bad = in;
  bad.joint_q.resize(3);
  expectKept(bad, "wrong joint size");
  bad = in;
  bad.joint_dq[2] = nan;
  expectKept(bad, "NaN encoder");
  bad = in;
  bad.time_s = 0.05;
  expectKept(bad, "time going back");
  EXPECT_EQ(est.output().rejected_inputs, 6);
  EXPECT_EQ(est.update(in).status, EstimatorStatus::Ok);
  EXPECT_LT((est.output().state.q - good.q).norm(), 1e-6);
}

TEST(StateEstimator, ConfigurationIsValidatedAtConstruction) {
  EXPECT_NO_THROW(StateEstimatorConfig{}.validate());
  auto throwsFor = [](auto edit) {
    StateEstimatorConfig c;
    edit(c);
    EXPECT_THROW(StateEstimator(tron1(), c), std::invalid_argument);
  };
  throwsFor([](StateEstimatorConfig& c) { c.wheel_radius_m = 0.0; });
  throwsFor([](StateEstimatorConfig& c) { c.rate_hz = -1.0; });
  throwsFor([](StateEstimatorConfig& c) { c.gyro_std_radps = -0.1; });
  throwsFor([](StateEstimatorConfig& c) { c.attitude_time_constant_s = 0.0; });
  throwsFor([](StateEstimatorConfig& c) { c.rolling_velocity_std_mps = std::nan(""); });
  throwsFor([](StateEstimatorConfig& c) { c.velocity_gate_chi2 = 0.0; });
  throwsFor([](StateEstimatorConfig& c) { c.gyro_bias_time_constant_s = -1.0; });
  throwsFor([](StateEstimatorConfig& c) { c.initial_accelerometer_bias_std_mps2 = std::nan(""); });
  throwsFor([](StateEstimatorConfig& c) { c.wheel_frames[1] = "no_such_frame"; });
  throwsFor([](StateEstimatorConfig& c) { c.base_frame = "no_such_frame"; });
  // the same wheel twice, or a wheel that is the base
  throwsFor([](StateEstimatorConfig& c) { c.wheel_frames[1] = c.wheel_frames[0]; });
  throwsFor([](StateEstimatorConfig& c) { c.wheel_frames[0] = c.base_frame; });
  StateEstimatorConfig dup;
  dup.wheel_frames[1] = dup.wheel_frames[0];
  EXPECT_THROW(dup.validate(), std::invalid_argument);
}

TEST(StateEstimator, UpdateDoesNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  StaticScene s = staticScene(0.1, 0.3);
  StateEstimator est(tron1());
  s.in.time_s = 0.0;
  est.update(s.in);
  s.in.joint_dq.setConstant(0.5);  // moving: the measurement rejects and accepts
  test::AllocationCounter c;
  for (int k = 1; k < 200; ++k) {
    s.in.time_s = 1e-3 * k;
    s.in.modes[0] = (k / 50) % 2 ? ContactMode::Swing : ContactMode::Ground;
    s.in.modes[1] = (k / 30) % 2 ? ContactMode::Object : ContactMode::Ground;
    est.update(s.in);
  }
  s.in.imu.gyro_radps.x() = std::nan("");
  est.update(s.in);
  EXPECT_EQ(c.count(), 0u);
}

}  // namespace
}  // namespace pedi
