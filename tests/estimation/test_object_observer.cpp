// The object observer on synthetic inputs: its Coulomb model against the closed-form slide, a
// consistent measurement is tracked, a contact point that jumps is reported as lost after
// lost_after_steps, bad input keeps the estimate, the configuration is validated, and update()
// allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/alloc_counter.hpp"
#include "pedi/estimation/object_observer.hpp"
#include "pedi/estimation/state_estimator.hpp"

namespace pedi {
namespace {

constexpr double kDt = 1e-3;

TEST(ObjectObserver, FreeSlideStopsWhereCoulombFrictionSays) {
  ObjectObserverConfig cfg;  // 4 kg, mu 0.3
  ObjectObserver obs(cfg);
  const double v0 = 1.0, mu_g = cfg.friction_object_ground * cfg.gravity_mps2;
  obs.reset(0.2, v0);
  ObjectObserverInput in;  // no wheel on the object: the model alone
  double t_stop = -1.0;
  for (int k = 0; k <= 1000; ++k) {
    in.time_s = k * kDt;
    const ObjectObserverOutput& o = obs.update(in);
    ASSERT_EQ(o.status, ObjectObserverStatus::NoContact);
    if (t_stop < 0.0 && o.velocity_mps == 0.0) t_stop = in.time_s;
  }
  // Closed form: v = v0 - mu g t until v0 / (mu g), distance v0^2 / (2 mu g).
  EXPECT_NEAR(t_stop, v0 / mu_g, 2 * kDt);
  EXPECT_NEAR(obs.output().position_m - 0.2, v0 * v0 / (2.0 * mu_g), 2e-3);
  EXPECT_TRUE(obs.output().sticking);
}

/// The object accelerates at `a` under a known wheel push (friction mu N plus m a); the contact
/// point moves with it until `slip_at_s`, then 1 m/s faster.
struct PushRun {
  long lost_at_step = -1, slip_step = -1;
  double max_velocity_error = 0.0, end_position_error = 0.0;
};
PushRun pushedObject(double slip_at_s) {
  ObjectObserverConfig cfg;
  ObjectObserver obs(cfg);
  obs.reset(0.0, 0.0);
  const double a = 0.5, load_N = 100.0;
  const double N = cfg.object_mass_kg * cfg.gravity_mps2 + load_N;
  const double push = cfg.friction_object_ground * N + cfg.object_mass_kg * a;
  ObjectObserverInput in;
  in.wheel_on_object = true;
  in.wheel_force_W = Eigen::Vector3d(-push, 0.0, load_N);  // the object gets -lambda
  PushRun r;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * kDt;
    in.time_s = t;
    const double v = t > 0.0 ? a * t : 0.0;
    const bool slip = t >= slip_at_s;
    if (slip && r.slip_step < 0) r.slip_step = k;
    in.contact_velocity_W = Eigen::Vector3d(v + (slip ? 1.0 : 0.0), 0.0, 0.0);
    const ObjectObserverOutput& o = obs.update(in);
    if (o.status == ObjectObserverStatus::LostTrack && r.lost_at_step < 0) r.lost_at_step = k;
    if (!slip) {
      r.max_velocity_error = std::max(r.max_velocity_error, std::abs(o.velocity_mps - v));
      r.end_position_error = o.position_m - 0.5 * a * t * t;
    }
  }
  return r;
}

TEST(ObjectObserver, TracksAConsistentContactAndLosesAJump) {
  const PushRun clean = pushedObject(10.0);
  EXPECT_EQ(clean.lost_at_step, -1);
  EXPECT_LT(clean.max_velocity_error, 0.01);
  EXPECT_LT(std::abs(clean.end_position_error), 0.005);
  const PushRun slip = pushedObject(0.5);
  ASSERT_GE(slip.lost_at_step, 0);
  // lost_after_steps (10) failed steps from the jump, counting the jump's own.
  EXPECT_EQ(slip.lost_at_step - slip.slip_step, ObjectObserverConfig{}.lost_after_steps - 1);
}

TEST(ObjectObserver, BadInputKeepsTheEstimate) {
  ObjectObserver obs;
  ObjectObserverInput in;
  in.wheel_on_object = true;
  for (int k = 0; k < 10; ++k) {
    in.time_s = k * kDt;
    obs.update(in);
  }
  const ObjectObserverOutput good = obs.output();
  ObjectObserverInput bad = in;
  bad.time_s = 0.02;
  bad.contact_velocity_W.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(obs.update(bad).status, ObjectObserverStatus::InvalidInput);
  bad = in;  // time not advancing
  EXPECT_EQ(obs.update(bad).status, ObjectObserverStatus::InvalidInput);
  bad.time_s = 0.02;
  bad.wheel_force_W.z() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(obs.update(bad).status, ObjectObserverStatus::InvalidInput);
  EXPECT_EQ(obs.output().position_m, good.position_m);
  EXPECT_EQ(obs.output().velocity_mps, good.velocity_mps);
  EXPECT_EQ(obs.output().rejected_inputs, 3);
  in.time_s = 0.02;
  EXPECT_EQ(obs.update(in).status, ObjectObserverStatus::Tracking);
}

TEST(ObjectObserver, ConfigurationIsValidated) {
  auto throwsFor = [](auto edit) {
    ObjectObserverConfig c;
    edit(c);
    EXPECT_THROW(ObjectObserver{c}, std::invalid_argument);
  };
  throwsFor([](ObjectObserverConfig& c) { c.axis_W = Eigen::Vector3d(1, 1, 0); });
  throwsFor([](ObjectObserverConfig& c) { c.axis_W = Eigen::Vector3d(0, 0, 1); });
  throwsFor([](ObjectObserverConfig& c) { c.object_mass_kg = 0.0; });
  throwsFor([](ObjectObserverConfig& c) { c.friction_object_ground = -0.1; });
  throwsFor([](ObjectObserverConfig& c) { c.gate_chi2 = std::nan(""); });
  throwsFor([](ObjectObserverConfig& c) { c.lost_after_steps = 0; });
}

TEST(ObjectObserver, UpdateDoesNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  const rbd::RobotModel robot =
      rbd::RobotModel::fromUrdfFile(std::string(PEDI_SOURCE_DIR) + "/models/tron1/tron1.urdf");
  StateEstimator est(robot);
  EstimatorInput ein;
  ein.imu.acc_mps2 = Eigen::Vector3d(0.0, 0.0, 9.81);
  ein.joint_q = Eigen::VectorXd::Zero(robot.numJoints());
  ein.joint_dq = Eigen::VectorXd::Zero(robot.numJoints());
  est.update(ein);
  ObjectObserver obs;
  ObjectObserverInput in;
  test::AllocationCounter c;
  for (int k = 0; k < 300; ++k) {
    const int wheel = (k / 50) % 2 == 0 ? 1 : -1;  // on the object, then not
    objectObserverInput(est, obs.config().axis_W, k * kDt, wheel, Eigen::Vector3d(-10, 0, 90), in);
    in.contact_velocity_W.x() += k > 150 ? 1.0 : 0.0;  // tracking, contact changes, lost
    obs.update(in);
  }
  in.contact_velocity_W.x() = std::nan("");
  obs.update(in);
  EXPECT_EQ(c.count(), 0u);
}

}  // namespace
}  // namespace pedi
