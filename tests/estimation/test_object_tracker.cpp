// ObjectTracker against closed-form signals: a constant-velocity ramp is followed without lag
// once settled (the alpha-beta filter's zero steady-state error on a ramp), white noise on the
// samples is attenuated, bad samples and configurations are rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "pedi/estimation/object_tracker.hpp"

namespace pedi {
namespace {

TEST(ObjectTracker, FollowsARampWithoutLag) {
  ObjectTrackerConfig c;
  c.axis_W = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  ObjectTracker tr(c);
  const double s0 = 0.2, v = 0.3, dt = 1.0 / 250.0;
  for (int k = 0; k <= 500; ++k) {
    const double t = k * dt;
    // Motion along the axis plus an offset across it, which the projection must drop.
    const Eigen::Vector3d p = (s0 + v * t) * c.axis_W + Eigen::Vector3d(0.5, -0.5, 0.1);
    ASSERT_TRUE(tr.update(t, p));
  }
  ASSERT_TRUE(tr.valid());
  EXPECT_NEAR(tr.position(), s0 + v * 2.0, 1e-9);
  EXPECT_NEAR(tr.velocity(), v, 1e-9);
}

TEST(ObjectTracker, AttenuatesSampleNoise) {
  ObjectTracker tr({Eigen::Vector3d::UnitX()});
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1e-3);
  const double dt = 1.0 / 250.0;
  double se_s = 0.0, se_v = 0.0;
  int m = 0;
  for (int k = 0; k < 5000; ++k) {
    tr.update(k * dt, Eigen::Vector3d(n(rng), 0.0, 0.0));
    if (k < 250) continue;
    se_s += tr.position() * tr.position();
    se_v += tr.velocity() * tr.velocity();
    ++m;
  }
  // The raw samples have 1 mm rms and their finite difference sqrt(2) mm / 4 ms = 0.35 m/s.
  EXPECT_LT(std::sqrt(se_s / m), 0.8e-3);
  EXPECT_LT(std::sqrt(se_v / m), 0.05);
}

TEST(ObjectTracker, RejectsBadSamplesAndConfigurations) {
  ObjectTracker tr({Eigen::Vector3d::UnitY()});
  EXPECT_TRUE(tr.update(0.0, Eigen::Vector3d(0, 1, 0)));
  EXPECT_FALSE(tr.valid());
  EXPECT_FALSE(tr.update(0.0, Eigen::Vector3d(0, 2, 0)));  // not later
  EXPECT_FALSE(tr.update(0.01, Eigen::Vector3d(0, NAN, 0)));
  EXPECT_TRUE(tr.update(0.01, Eigen::Vector3d(0, 1.001, 0)));
  EXPECT_TRUE(tr.valid());
  EXPECT_NEAR(tr.velocity(), 0.1, 1e-9);
  // A gap restarts the filter at the sample.
  EXPECT_TRUE(tr.update(1.0, Eigen::Vector3d(0, 3, 0)));
  EXPECT_FALSE(tr.valid());
  EXPECT_DOUBLE_EQ(tr.position(), 3.0);
  EXPECT_THROW(ObjectTracker({Eigen::Vector3d(1, 1, 0)}), std::invalid_argument);
  ObjectTrackerConfig c;
  c.beta = 2.5;
  EXPECT_THROW(ObjectTracker{c}, std::invalid_argument);
}

}  // namespace
}  // namespace pedi
