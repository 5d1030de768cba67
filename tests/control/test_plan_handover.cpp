// The MPC-to-WBC hand-over: the plan evaluated at the stage times gives the plan's states, the
// feed-forward accelerations are the stage accelerations of the semi-implicit Euler plan, the
// end of the plan is held at rest; the triple buffer never hands out a torn value.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>

#include "pedi/control/trb_plan.hpp"
#include "pedi/control/trb_state_mapping.hpp"
#include "pedi/control/triple_buffer.hpp"
#include "pedi/model/trb_index.hpp"

namespace pedi {
namespace {

TrbPlan randomPlan(int N, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  TrbPlan p;
  p.resize(N, trb::kNx, trb::kNu);
  p.t0_s = 3.0;
  p.dt_s = 0.02;
  for (auto& x : p.x)
    for (int i = 0; i < trb::kNx; ++i) x[i] = U(rng);
  for (auto& u : p.u)
    for (int i = 0; i < trb::kNu; ++i) u[i] = U(rng);
  for (int k = 0; k < N; ++k)
    p.modes[k].wheel[1] = k % 3 ? ContactMode::Ground : ContactMode::Swing;
  p.torso_point_offset_W = Eigen::Vector3d(0.01, -0.02, 0.03);
  p.valid = true;
  return p;
}

TEST(PlanHandover, StageTimesGiveThePlansStates) {
  std::mt19937 rng(1);
  const TrbPlan p = randomPlan(10, rng);
  WbcReference r;
  for (int k = 0; k < 10; ++k) {
    wbcReferenceFromPlan(p, p.t0_s + k * p.dt_s, r);
    const Eigen::VectorXd& x = p.x[k];
    const int v = trb::kVel;
    EXPECT_LT((r.torso_position + p.torso_point_offset_W - x.segment<3>(trb::kTorsoPos)).norm(),
              1e-12);
    EXPECT_LT((r.torso_velocity - x.segment<3>(v + trb::kTorsoPos)).norm(), 1e-12);
    EXPECT_LT((r.torso_rotation - rotationFromEulerZyx(x.segment<3>(trb::kTorsoEuler))).norm(),
              1e-12);
    EXPECT_LT((r.torso_angular_velocity - eulerRateToWorldOmega(x.segment<3>(trb::kTorsoEuler)) *
                                              x.segment<3>(v + trb::kTorsoEuler))
                  .norm(),
              1e-12);
    const Eigen::Vector3d a =
        (p.x[k + 1].segment<3>(v + trb::kTorsoPos) - x.segment<3>(v + trb::kTorsoPos)) / p.dt_s;
    EXPECT_LT((r.torso_acceleration - a).norm(), 1e-9);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT((r.wheels[i].position - x.segment<3>(trb::wheelPos(i))).norm(), 1e-12);
      EXPECT_LT((r.wheels[i].velocity - x.segment<3>(v + trb::wheelPos(i))).norm(), 1e-12);
      EXPECT_LT((r.wheels[i].force - p.u[k].segment<3>(trb::grf(i))).norm(), 1e-12);
    }
    EXPECT_EQ(r.wheels[1].mode, k % 3 ? ContactMode::Ground : ContactMode::Swing);
    EXPECT_EQ(r.wheels[0].mode, ContactMode::Ground);
  }
}

TEST(PlanHandover, BetweenStagesTheVelocityFollowsTheStageAcceleration) {
  std::mt19937 rng(2);
  const TrbPlan p = randomPlan(5, rng);
  WbcReference r0, r1;
  const double t = p.t0_s + 2.3 * p.dt_s, h = 1e-4 * p.dt_s;
  wbcReferenceFromPlan(p, t - h, r0);
  wbcReferenceFromPlan(p, t + h, r1);
  EXPECT_LT(((r1.torso_velocity - r0.torso_velocity) / (2 * h) - r0.torso_acceleration).norm(),
            1e-6);
  EXPECT_LT(((r1.wheels[0].velocity - r0.wheels[0].velocity) / (2 * h) - r0.wheels[0].acceleration)
                .norm(),
            1e-6);
}

TEST(PlanHandover, PastTheEndHoldsTheLastStateAtRestAndBeforeTheStartTheFirst) {
  std::mt19937 rng(3);
  const TrbPlan p = randomPlan(6, rng);
  WbcReference r;
  wbcReferenceFromPlan(p, p.t0_s + 10.0, r);
  EXPECT_LT((r.torso_position + p.torso_point_offset_W - p.x[6].segment<3>(trb::kTorsoPos)).norm(),
            1e-12);
  EXPECT_EQ(r.torso_acceleration.norm(), 0.0);
  EXPECT_EQ(r.wheels[0].acceleration.norm(), 0.0);
  EXPECT_DOUBLE_EQ(p.remaining(p.t0_s + 10.0), 6 * p.dt_s - 10.0);
  wbcReferenceFromPlan(p, p.t0_s - 1.0, r);
  EXPECT_LT((r.torso_position + p.torso_point_offset_W - p.x[0].segment<3>(trb::kTorsoPos)).norm(),
            1e-12);
}

TEST(TripleBuffer, HandsOverTheLatestValue) {
  TripleBuffer<int> b(0);
  EXPECT_FALSE(b.fetch());
  b.back() = 1;
  b.publish();
  b.back() = 2;
  b.publish();
  EXPECT_TRUE(b.fetch());
  EXPECT_EQ(b.front(), 2);
  EXPECT_FALSE(b.fetch());
  EXPECT_EQ(b.front(), 2);
}

TEST(TripleBuffer, NoTornValuesBetweenTwoThreads) {
  // Every slot holds a counter repeated in all fields; a torn read would mix two counters.
  using Value = std::array<long, 64>;
  Value zero{};
  TripleBuffer<Value> b(zero);
  std::atomic<bool> done{false};
  const long n = 200000;
  std::thread producer([&] {
    for (long i = 1; i <= n; ++i) {
      b.back().fill(i);
      b.publish();
    }
    done = true;
  });
  long last = 0, torn = 0, fetched = 0;
  for (;;) {
    const bool finished = done.load();
    if (!b.fetch()) {
      if (finished) break;
      continue;
    }
    const Value& v = b.front();
    ++fetched;
    for (long x : v) torn += x != v[0];
    EXPECT_GE(v[0], last);  // never older than what was seen
    last = v[0];
  }
  producer.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(b.front()[0], n);
  EXPECT_GT(fetched, 0);
}

}  // namespace
}  // namespace pedi
