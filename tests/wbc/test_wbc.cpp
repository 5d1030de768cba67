// Whole-body controller: full-order dynamics, friction pyramids, torque limits, swing wheels,
// bad input, QP failure fallback, YAML config, and no heap in solve().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>

#include "common/alloc_counter.hpp"
#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"
#include "pedi/wbc/wbc.hpp"
#include "wbc/wbc_test_util.hpp"

namespace pedi {
namespace {

class WbcTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new rbd::RobotModel(rbd::RobotModel::fromUrdfFile(test::tron1UrdfPath()));
  }
  static void TearDownTestSuite() {
    delete model_;
    model_ = nullptr;
  }
  static const rbd::RobotModel& model() { return *model_; }
  static rbd::RobotModel* model_;
};
rbd::RobotModel* WbcTest::model_ = nullptr;

/// M qdd + h - S^T tau - sum J_c^T lambda, recomputed independently of the controller.
Eigen::VectorXd dynamicsResidual(const rbd::RobotModel& model, const WbcConfig& cfg,
                                 const WbcState& s, const WbcCommand& c) {
  rbd::RobotData data(model);
  rbd::update(model, data, s.q, s.v);
  Eigen::VectorXd r = data.M * c.qdd + data.nle;
  for (int j = 0; j < model.numJoints(); ++j) r[model.joints()[j].idx_v] -= c.tau[j];
  for (int i = 0; i < 2; ++i) {
    rbd::WheelContact wc(model, cfg.wheel_frames[i], cfg.wheel_radius_m);
    wc.compute(model, data, Eigen::Vector3d::UnitZ());
    r -= wc.J_point.transpose() * c.force[i];
  }
  return r;
}

void expectLimits(const Wbc& wbc, const WbcReference& ref, const WbcCommand& c, double tol) {
  const WbcConfig& cfg = wbc.config();
  for (int j = 0; j < wbc.numJoints(); ++j) {
    EXPECT_LE(std::abs(c.tau[j]), wbc.torqueLimits()[j] + tol) << "joint " << j;
  }
  for (int i = 0; i < 2; ++i) {
    const WbcWheelReference& w = ref.wheels[i];
    if (w.mode == ContactMode::Swing) {
      EXPECT_EQ(c.force[i].norm(), 0.0) << "swing wheel " << i;
      continue;
    }
    const Eigen::Matrix3d& F = wbc.contactFrame(i);
    EXPECT_LE((F.transpose() * F - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    const Eigen::Vector3d fc = F.transpose() * c.force[i];  // (rolling, lateral, normal)
    const double mu0 = w.mode == ContactMode::Object ? cfg.friction_object : cfg.friction_ground;
    const double mu = cfg.friction_pyramid_inscribed ? mu0 / std::sqrt(2.0) : mu0;
    EXPECT_GE(fc.z(), cfg.normal_force_min_N - tol);
    EXPECT_LE(fc.z(), cfg.normal_force_max_N + tol);
    EXPECT_LE(std::abs(fc.x()), mu * fc.z() + tol) << "wheel " << i;
    EXPECT_LE(std::abs(fc.y()), mu * fc.z() + tol) << "wheel " << i;
    // Inscribed pyramid: inside the true cone.
    if (cfg.friction_pyramid_inscribed) {
      EXPECT_LE(std::hypot(fc.x(), fc.y()), mu0 * fc.z() + tol);
    }
  }
}

TEST_F(WbcTest, SatisfiesFullOrderDynamics) {
  for (const bool eliminate : {true, false}) {
    SCOPED_TRACE(eliminate ? "reduced QP" : "full QP");
    WbcConfig cfg = WbcConfig::tron1();
    cfg.eliminate_dynamics = eliminate;
    Wbc wbc(model(), cfg);
    EXPECT_EQ(wbc.qpVariables(), eliminate ? 14 : 28);
    EXPECT_EQ(wbc.qpEqualities(), eliminate ? 0 : 14);
    std::mt19937 rng(1);
    for (int trial = 0; trial < 200; ++trial) {
      SCOPED_TRACE(trial);
      const WbcState s = test::randomState(model(), rng);
      WbcReference ref = test::referenceNear(model(), cfg, s, rng);
      if (trial % 4 == 1) ref.wheels[trial % 2].mode = ContactMode::Swing;
      if (trial % 4 == 2) ref.wheels[0].mode = ContactMode::Object;
      const WbcCommand& c = wbc.solve(s, ref);
      ASSERT_EQ(c.status, WbcStatus::Solved) << toString(c.qp_status);
      EXPECT_FALSE(c.fallback);
      const Eigen::VectorXd r = dynamicsResidual(model(), cfg, s, c);
      EXPECT_LE(r.lpNorm<Eigen::Infinity>(), 1e-8);
      EXPECT_LE(c.dynamics_residual, 1e-8);
      expectLimits(wbc, ref, c, 1e-7);
    }
  }
}

TEST_F(WbcTest, ReducedAndFullQpAgree) {
  // Substituting the dynamics leaves the minimiser unchanged: both formulations give the same
  // torques, forces and accelerations.
  WbcConfig full_cfg = WbcConfig::tron1();
  full_cfg.eliminate_dynamics = false;
  Wbc reduced(model(), WbcConfig::tron1()), full(model(), full_cfg);
  std::mt19937 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    SCOPED_TRACE(trial);
    const WbcState s = test::randomState(model(), rng);
    WbcReference ref = test::referenceNear(model(), full_cfg, s, rng, 0.1);
    ref.torso_acceleration *= 20.0;  // activate constraints
    if (trial % 3 == 0) ref.wheels[trial % 2].mode = ContactMode::Swing;
    const WbcCommand a = reduced.solve(s, ref);
    const WbcCommand& b = full.solve(s, ref);
    ASSERT_EQ(a.status, WbcStatus::Solved);
    ASSERT_EQ(b.status, WbcStatus::Solved);
    EXPECT_LE((a.tau - b.tau).lpNorm<Eigen::Infinity>(), 1e-6);
    EXPECT_LE((a.qdd - b.qdd).lpNorm<Eigen::Infinity>(), 1e-6);
    EXPECT_LE((a.force[0] - b.force[0]).lpNorm<Eigen::Infinity>(), 1e-6);
    EXPECT_LE((a.force[1] - b.force[1]).lpNorm<Eigen::Infinity>(), 1e-6);
  }
}

TEST_F(WbcTest, StandingStillHoldsTheWeight) {
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model(), cfg);
  std::mt19937 rng(2);
  WbcState s = test::randomState(model(), rng, 0.0, 0.0);
  s.q.segment<4>(3) << 1, 0, 0, 0;
  for (const auto& j : model().joints()) s.q[j.idx_q] = 0.0;
  WbcReference ref = test::referenceNear(model(), cfg, s, rng, 0.0);
  ref.torso_velocity.setZero();
  ref.torso_acceleration.setZero();
  ref.torso_angular_velocity.setZero();
  ref.torso_angular_acceleration.setZero();
  for (auto& w : ref.wheels) w.velocity.setZero();
  const WbcCommand& c = wbc.solve(s, ref);
  ASSERT_EQ(c.status, WbcStatus::Solved);
  const double weight = model().totalMass() * 9.81;
  // Base rows of the dynamics: the total contact force equals weight + m * a_com; with all tasks
  // asking for zero acceleration, a_com is small.
  EXPECT_NEAR(c.force[0].z() + c.force[1].z(), weight, 0.02 * weight);
  // The COM sits ~2 cm ahead of the wheel axles at q = 0, so the wheeled pendulum must roll
  // forward a little to keep the torso level: small, not zero, accelerations.
  EXPECT_LE(c.qdd.lpNorm<Eigen::Infinity>(), 1.0) << c.qdd.transpose();
  EXPECT_NEAR(c.force[0].z(), c.force[1].z(), 0.1 * weight);
}

TEST_F(WbcTest, InFlightTheCentreOfMassFallsFreely) {
  // Both wheels in swing: no contact force, so whatever the tasks ask, the whole robot's COM
  // must accelerate at exactly g (Newton's law on the full-order model, checked body by body).
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model(), cfg);
  std::mt19937 rng(13);
  rbd::RobotData data(model());
  Eigen::MatrixXd J(3, model().nv());
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    const WbcState s = test::randomState(model(), rng);
    WbcReference ref = test::referenceNear(model(), cfg, s, rng, 0.1);
    for (auto& w : ref.wheels) w.mode = ContactMode::Swing;
    const WbcCommand& c = wbc.solve(s, ref);
    ASSERT_EQ(c.status, WbcStatus::Solved);
    EXPECT_EQ(c.force[0].norm() + c.force[1].norm(), 0.0);
    rbd::update(model(), data, s.q, s.v);
    Eigen::Vector3d momentum_rate = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (int b = 0; b < model().numBodies(); ++b) {
      const auto& body = model().bodies()[b];
      const Eigen::Vector3d com = data.oMb[b].act(body.inertial.com);
      rbd::pointJacobian(model(), data, b, com, J);
      const Eigen::Vector3d a = J * c.qdd + rbd::pointClassicalAcceleration(model(), data, b, com);
      momentum_rate += body.inertial.mass * a;
      mass += body.inertial.mass;
    }
    EXPECT_LE((momentum_rate / mass - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-9);
  }
}

TEST_F(WbcTest, LimitsHoldWhenTheyBind) {
  // Ask for far more than the robot can do: torque limits and friction must bind and hold.
  WbcConfig cfg = WbcConfig::tron1();
  cfg.torque_limit_scale = 0.3;
  Wbc wbc(model(), cfg);
  std::mt19937 rng(3);
  int torque_bound = 0, friction_bound = 0;
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    const WbcState s = test::randomState(model(), rng);
    WbcReference ref = test::referenceNear(model(), cfg, s, rng, 0.2);
    ref.torso_acceleration = Eigen::Vector3d(30.0, -20.0, 25.0) * (trial % 2 ? 1 : -1);
    ref.wheels[0].force = Eigen::Vector3d(300, -200, 50);
    if (trial % 3 == 0) ref.wheels[1].mode = ContactMode::Swing;
    const WbcCommand& c = wbc.solve(s, ref);
    ASSERT_EQ(c.status, WbcStatus::Solved);
    EXPECT_LE(dynamicsResidual(model(), cfg, s, c).lpNorm<Eigen::Infinity>(), 1e-8);
    expectLimits(wbc, ref, c, 1e-7);
    for (int j = 0; j < wbc.numJoints(); ++j) {
      torque_bound += std::abs(c.tau[j]) > wbc.torqueLimits()[j] - 1e-6;
    }
    const Eigen::Vector3d fc = wbc.contactFrame(0).transpose() * c.force[0];
    friction_bound += std::abs(fc.x()) > cfg.friction_ground / std::sqrt(2.0) * fc.z() - 1e-6;
  }
  EXPECT_GT(torque_bound, 10);
  EXPECT_GT(friction_bound, 10);
}

TEST_F(WbcTest, CircumscribedPyramidOption) {
  WbcConfig cfg = WbcConfig::tron1();
  cfg.friction_pyramid_inscribed = false;
  Wbc wbc(model(), cfg);
  std::mt19937 rng(4);
  const WbcState s = test::randomState(model(), rng);
  WbcReference ref = test::referenceNear(model(), cfg, s, rng);
  ref.wheels[0].force = Eigen::Vector3d(400, 0, 100);
  const WbcCommand& c = wbc.solve(s, ref);
  ASSERT_EQ(c.status, WbcStatus::Solved);
  expectLimits(wbc, ref, c, 1e-7);
  const Eigen::Vector3d fc = wbc.contactFrame(0).transpose() * c.force[0];
  EXPECT_GT(std::abs(fc.x()), cfg.friction_ground / std::sqrt(2.0) * fc.z());  // beyond inscribed
}

TEST_F(WbcTest, WarmStartReducesQpIterations) {
  const WbcConfig cfg = WbcConfig::tron1();
  WbcConfig cold_cfg = cfg;
  cold_cfg.qp_warm_start = false;
  Wbc warm(model(), cfg), cold(model(), cold_cfg);
  std::mt19937 rng(5);
  WbcState s = test::randomState(model(), rng);
  WbcReference ref = test::referenceNear(model(), cfg, s, rng, 0.1);
  ref.torso_acceleration << 20, 0, 0;  // make constraints active
  int it_warm = 0, it_cold = 0;
  for (int k = 0; k < 50; ++k) {
    s.v *= 0.99;
    ref.torso_position.x() += 1e-3;
    const WbcCommand& cw = warm.solve(s, ref);
    const WbcCommand& cc = cold.solve(s, ref);
    ASSERT_EQ(cw.status, WbcStatus::Solved);
    ASSERT_EQ(cc.status, WbcStatus::Solved);
    EXPECT_LE((cw.tau - cc.tau).lpNorm<Eigen::Infinity>(), 1e-7);
    if (k > 0) {
      it_warm += cw.qp_iterations;
      it_cold += cc.qp_iterations;
    }
  }
  EXPECT_LT(it_warm, it_cold) << "warm " << it_warm << " cold " << it_cold;
}

TEST_F(WbcTest, BadInputGivesStatusAndDampingFallback) {
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model(), cfg);
  std::mt19937 rng(6);
  const WbcState good = test::randomState(model(), rng);
  const WbcReference good_ref = test::referenceNear(model(), cfg, good, rng);
  ASSERT_EQ(wbc.solve(good, good_ref).status, WbcStatus::Solved);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expectFallback = [&](const WbcState& s, const WbcReference& r, const char* what) {
    const WbcCommand& c = wbc.solve(s, r);
    EXPECT_EQ(c.status, WbcStatus::InvalidInput) << what;
    EXPECT_TRUE(c.fallback) << what;
    ASSERT_EQ(c.tau.size(), model().numJoints());
    EXPECT_TRUE(c.tau.allFinite()) << what;
    for (int j = 0; j < model().numJoints(); ++j) {
      EXPECT_LE(std::abs(c.tau[j]), wbc.torqueLimits()[j]);
      const int iv = model().joints()[j].idx_v;
      if (s.v.size() == model().nv() && std::isfinite(s.v[iv])) {
        const double expect = std::clamp(-cfg.fallback_joint_damping * s.v[iv],
                                         -wbc.torqueLimits()[j], wbc.torqueLimits()[j]);
        EXPECT_NEAR(c.tau[j], expect, 1e-12) << what;
      }
    }
    EXPECT_EQ(c.force[0].norm() + c.force[1].norm(), 0.0);
  };
  {
    WbcState s = good;
    s.q[9] = nan;
    expectFallback(s, good_ref, "NaN in q");
  }
  {
    WbcState s = good;
    s.v[8] = nan;
    expectFallback(s, good_ref, "NaN in v");
  }
  {
    WbcState s = good;
    s.v[0] = std::numeric_limits<double>::infinity();
    expectFallback(s, good_ref, "Inf in v");
  }
  {
    WbcState s = good;
    s.q.conservativeResize(s.q.size() - 1);
    expectFallback(s, good_ref, "short q");
  }
  {
    WbcState s = good;
    s.v.conservativeResize(s.v.size() + 2);
    s.v.tail(2).setZero();
    expectFallback(s, good_ref, "long v");
  }
  expectFallback(WbcState{}, good_ref, "empty state");
  {
    WbcState s = good;
    s.q.segment<4>(3).setZero();
    expectFallback(s, good_ref, "zero quaternion");
  }
  {
    WbcReference r = good_ref;
    r.torso_position.x() = nan;
    expectFallback(good, r, "NaN torso reference");
  }
  {
    WbcReference r = good_ref;
    r.wheels[1].force.z() = nan;
    expectFallback(good, r, "NaN desired force");
  }
  {
    WbcReference r = good_ref;
    r.torso_rotation(0, 1) += 0.1;
    expectFallback(good, r, "non-orthonormal rotation");
  }
  {
    WbcReference r = good_ref;
    r.wheels[0].terrain_normal.setZero();
    expectFallback(good, r, "zero terrain normal");
  }
  {
    WbcReference r = good_ref;
    r.wheels[0].mode = static_cast<ContactMode>(7);
    expectFallback(good, r, "unknown contact mode");
  }
  // It recovers.
  EXPECT_EQ(wbc.solve(good, good_ref).status, WbcStatus::Solved);
}

TEST_F(WbcTest, QpFailureGivesFallback) {
  WbcConfig cfg = WbcConfig::tron1();
  cfg.qp_max_iterations = 1;
  Wbc wbc(model(), cfg);
  std::mt19937 rng(7);
  const WbcState s = test::randomState(model(), rng);
  WbcReference ref = test::referenceNear(model(), cfg, s, rng, 0.2);
  ref.torso_acceleration << 50, 0, 0;
  const WbcCommand& c = wbc.solve(s, ref);
  EXPECT_EQ(c.status, WbcStatus::QpFailed);
  EXPECT_EQ(c.qp_status, QpStatus::MaxIterations);
  EXPECT_TRUE(c.fallback);
  EXPECT_TRUE(c.tau.allFinite());
}

TEST_F(WbcTest, SolveDoesNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model(), cfg);
  std::mt19937 rng(8);
  std::vector<WbcState> states;
  std::vector<WbcReference> refs;
  for (int i = 0; i < 6; ++i) {
    states.push_back(test::randomState(model(), rng));
    refs.push_back(test::referenceNear(model(), cfg, states.back(), rng));
  }
  refs[2].wheels[1].mode = ContactMode::Swing;
  refs[3].wheels[0].mode = ContactMode::Object;
  refs[4].torso_position.x() = std::numeric_limits<double>::quiet_NaN();
  WbcState short_state = states[0];
  short_state.q.conservativeResize(3);
  wbc.solve(states[0], refs[0]);
  test::AllocationCounter counter;
  int ok = 0;
  for (int rep = 0; rep < 3; ++rep) {
    for (std::size_t i = 0; i < states.size(); ++i)
      ok += wbc.solve(states[i], refs[i]).status == WbcStatus::Solved;
    wbc.solve(short_state, refs[0]);
    wbc.resetWarmStart();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(ok, 15);
}

// Hostile but finite inputs (states and references up to 1e300 away): every command handed
// out is finite and inside the limits, or flagged and replaced by the fallback.
TEST_F(WbcTest, EveryCommandIsFiniteAndWithinLimits) {
  const WbcConfig cfg = WbcConfig::tron1();
  Wbc wbc(model(), cfg);
  std::mt19937 rng(11);
  int solved = 0, flagged = 0;
  for (const double big : {1e2, 1e4, 1e8, 1e20, 1e50, 1e100, 1e150, 1e200, 1e300}) {
    for (int what = 0; what < 5; ++what) {
      SCOPED_TRACE(::testing::Message() << "magnitude " << big << " case " << what);
      WbcState s = test::randomState(model(), rng);
      WbcReference ref = test::referenceNear(model(), cfg, s, rng);
      switch (what) {
        case 0:
          ref.torso_position.x() += big;
          break;
        case 1:
          ref.torso_velocity.z() -= big;
          break;
        case 2:
          s.v.tail(model().numJoints()).array() += big;
          break;
        case 3:
          ref.wheels[0].force.z() = big;
          break;
        default:
          ref.wheels[1].acceleration.y() = big;
          break;
      }
      const WbcCommand& c = wbc.solve(s, ref);
      ASSERT_TRUE(c.tau.allFinite());
      ASSERT_TRUE(c.qdd.allFinite());
      for (int j = 0; j < wbc.numJoints(); ++j) {
        EXPECT_LE(std::abs(c.tau[j]), wbc.torqueLimits()[j]) << "joint " << j;
      }
      if (c.fallback) {
        EXPECT_NE(c.status, WbcStatus::Solved);
        EXPECT_EQ(c.force[0].norm() + c.force[1].norm(), 0.0);
        ++flagged;
      } else {
        EXPECT_EQ(c.status, WbcStatus::Solved);
        expectLimits(wbc, ref, c, 1e-6 * cfg.normal_force_max_N);
        EXPECT_TRUE(std::isfinite(c.dynamics_residual));
        ++solved;
      }
    }
  }
  std::printf("hostile inputs: %d solved within limits, %d flagged with the fallback\n", solved,
              flagged);
  EXPECT_GT(solved, 0);
  EXPECT_GT(flagged, 0);
}

TEST_F(WbcTest, SetupErrorsThrow) {
  WbcConfig cfg = WbcConfig::tron1();
  cfg.wheel_frames[1] = "no_such_wheel";
  EXPECT_THROW(Wbc(model(), cfg), std::invalid_argument);
  cfg = WbcConfig::tron1();
  cfg.friction_ground = -1.0;
  EXPECT_THROW(Wbc(model(), cfg), std::invalid_argument);
  cfg = WbcConfig::tron1();
  cfg.base_frame = "knee_L_Link";
  EXPECT_THROW(Wbc(model(), cfg), std::invalid_argument);
  // the same wheel twice used to give a controller that solved as Solved
  cfg = WbcConfig::tron1();
  cfg.wheel_frames = {"wheel_L_Link", "wheel_L_Link"};
  EXPECT_THROW(Wbc(model(), cfg), std::invalid_argument);
  cfg = WbcConfig::tron1();
  cfg.wheel_frames[1] = cfg.base_frame;
  EXPECT_THROW(Wbc(model(), cfg), std::invalid_argument);
}

TEST(WbcConfigYaml, LoadsAndValidates) {
  const WbcConfig def = WbcConfig::tron1();
  const WbcConfig c = WbcConfig::fromYamlString(R"(
wbc:
  kp_torso_position: [50, 60, 70]
  kd_torso_position: 12
  w_torque: 0.001
  friction_ground: 0.5
  friction_pyramid_inscribed: false
  qp_max_iterations: 77
  wheel_frames: [wheel_L_Link, wheel_R_Link]
)");
  EXPECT_EQ(c.kp_torso_position, Eigen::Vector3d(50, 60, 70));
  EXPECT_EQ(c.kd_torso_position, Eigen::Vector3d::Constant(12));
  EXPECT_DOUBLE_EQ(c.w_torque, 0.001);
  EXPECT_DOUBLE_EQ(c.friction_ground, 0.5);
  EXPECT_FALSE(c.friction_pyramid_inscribed);
  EXPECT_EQ(c.qp_max_iterations, 77);
  // Untouched keys keep the Tron1 defaults.
  EXPECT_EQ(c.w_torso_position, def.w_torso_position);
  EXPECT_EQ(c.torso_point_in_base, def.torso_point_in_base);
  EXPECT_NE(def.torso_point_in_base.norm(), 0.0);
  // Empty document: defaults.
  EXPECT_EQ(WbcConfig::fromYamlString("").kp_wheel_position, def.kp_wheel_position);

  auto expectThrowMentioning = [](const std::string& yaml, const std::string& word) {
    try {
      WbcConfig::fromYamlString(yaml);
      ADD_FAILURE() << "no exception for: " << yaml;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  expectThrowMentioning("kp_torso_positon: 1", "kp_torso_positon");  // typo: unknown key
  expectThrowMentioning("kp_torso_position: [1, 2]", "kp_torso_position");
  expectThrowMentioning("w_torque: abc", "w_torque");
  expectThrowMentioning("friction_object: -1", "friction_object");
  expectThrowMentioning("qp_max_iterations: 2.5", "qp_max_iterations");
  expectThrowMentioning("kp: [1, 2", "YAML");
  // duplicate keys and frames, keys that are lists or maps, lists where a number belongs
  expectThrowMentioning("w_torque: 1\nw_torque: 2", "'w_torque': duplicate key (line 2)");
  expectThrowMentioning("wbc: {w_torque: 1}\nwbc: {w_torque: 2}", "'wbc': duplicate key");
  expectThrowMentioning("wheel_frames: [wheel_L_Link, wheel_L_Link]", "wheel_frames");
  expectThrowMentioning("wheel_frames: [base_Link, wheel_R_Link]", "wheel_frames");
  expectThrowMentioning("wheel_frames: [[a], b]", "wheel_frames");
  expectThrowMentioning("? [w_torque]\n: 1", "a key is a list or map");
  expectThrowMentioning("w_torque: [1]", "w_torque");
  expectThrowMentioning("w_torque: {a: 1}", "w_torque");
  expectThrowMentioning("w_torque: .nan", "w_torque");
  expectThrowMentioning("qp_max_iterations: 1e12", "qp_max_iterations");
  try {
    (void)WbcConfig::fromYamlString("? {a: 1}\n: 2");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not std::invalid_argument: " << e.what();
  }
  EXPECT_THROW(WbcConfig::fromYamlFile("/nonexistent/wbc.yaml"), std::invalid_argument);

  const std::string path = ::testing::TempDir() + "/wbc_test.yaml";
  {
    std::ofstream f(path);
    f << "w_force: [0.1, 0.2, 0.3]\n";
  }
  EXPECT_EQ(WbcConfig::fromYamlFile(path).w_force, Eigen::Vector3d(0.1, 0.2, 0.3));
}

}  // namespace
}  // namespace pedi
