// NMPC statuses and fallbacks (bad inputs, infeasible schedules, limits), warm start, the
// real-time iteration and the no-allocation guarantee of solve() / prepare() / feedback().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/alloc_counter.hpp"
#include "nmpc/nmpc_instances.hpp"
#include "nmpc/nmpc_test_utils.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {
bool allFinite(const NmpcSolution& s) {
  bool ok = s.u0.allFinite();
  for (const auto& v : s.x) ok = ok && v.allFinite();
  for (const auto& v : s.u) ok = ok && v.allFinite();
  return ok;
}

// One MPC step of a perfect-model closed loop: x0 <- x_1 of the plan (plus a push), the
// reference re-anchored at x0, the schedule shifted.
void advance(Nmpc& nmpc, InstanceSetup& s, double push, double v, double w) {
  s.x0 = nmpc.solution().x[1];
  s.x0[trb::kVel + trb::kTorsoPos] += push;
  ASSERT_TRUE(nmpc.fillVelocityReference(s.x0, v, w, s.ref));
  s.schedule.shift();
}
}  // namespace

TEST(NmpcRobustness, NanOrWrongSizeStateGivesStatusAndStanceFallback) {
  Nmpc nmpc(TrbParams::tron1());
  InstanceSetup s;
  fill(Instance::StanceForward, nmpc, s);
  Eigen::VectorXd x = s.x0;
  x[3] = std::numeric_limits<double>::quiet_NaN();
  const NmpcSolution& a = nmpc.solve(x, s.ref, s.schedule);
  EXPECT_EQ(a.status, NmpcStatus::InvalidState);
  EXPECT_TRUE(a.fallback);
  EXPECT_FALSE(a.ok());
  EXPECT_TRUE(allFinite(a));
  EXPECT_LE((a.u0 - nmpc.stanceInput()).norm(), 1e-12) << "no plan yet: the stance input";
  x = s.x0;
  x[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(nmpc.solve(x, s.ref, s.schedule).status, NmpcStatus::InvalidState);
  Eigen::VectorXd small = s.x0.head(20);
  EXPECT_EQ(nmpc.solve(small, s.ref, s.schedule).status, NmpcStatus::InvalidState);
  // a good solve still works afterwards
  EXPECT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
}

TEST(NmpcRobustness, BadReferenceGivesStatus) {
  Nmpc nmpc(TrbParams::tron1());
  InstanceSetup s;
  fill(Instance::StanceForward, nmpc, s);
  NmpcReference r = s.ref;
  r.x.pop_back();
  EXPECT_EQ(nmpc.solve(s.x0, r, s.schedule).status, NmpcStatus::InvalidReference);
  r = s.ref;
  r.u[3].resize(5);
  EXPECT_EQ(nmpc.solve(s.x0, r, s.schedule).status, NmpcStatus::InvalidReference);
  r = s.ref;
  r.x[7][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(nmpc.solve(s.x0, r, s.schedule).status, NmpcStatus::InvalidReference);
  EXPECT_TRUE(allFinite(nmpc.solution()));
}

TEST(NmpcRobustness, VelocityReferenceRejectsWrongSizes) {
  Nmpc nmpc(TrbParams::tron1());
  const Eigen::VectorXd x0 = nmpc.stanceState();
  NmpcReference ref = nmpc.makeReference();
  ASSERT_TRUE(nmpc.fillVelocityReference(x0, 0.5, 0.5, ref));
  const NmpcReference good = ref;
  auto untouched = [&](const NmpcReference& r) {
    for (int k = 0; k <= nmpc.horizon(); ++k)
      if (r.x[k] != good.x[k]) return false;
    return true;
  };
  // a wrong x0 (size, NaN) or wrong speeds: false, ref untouched
  EXPECT_FALSE(nmpc.fillVelocityReference(x0.head(20), 0.0, 0.0, ref));
  Eigen::VectorXd nan_x0 = x0;
  nan_x0[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(nmpc.fillVelocityReference(nan_x0, 0.0, 0.0, ref));
  EXPECT_FALSE(nmpc.fillVelocityReference(x0, std::numeric_limits<double>::infinity(), 0.0, ref));
  EXPECT_TRUE(untouched(ref));
  // a reference of the wrong shape: false, and nothing written
  NmpcReference short_ref = ref;
  short_ref.x.pop_back();
  EXPECT_FALSE(nmpc.fillVelocityReference(x0, 0.0, 0.0, short_ref));
  NmpcReference bad_state = ref;
  bad_state.x[3].resize(5);
  EXPECT_FALSE(nmpc.fillVelocityReference(x0, 0.0, 0.0, bad_state));
  EXPECT_EQ(bad_state.x[0], good.x[0]);
  NmpcReference bad_input = ref;
  bad_input.u[2].resize(3);
  EXPECT_FALSE(nmpc.fillVelocityReference(x0, 0.0, 0.0, bad_input));
  EXPECT_EQ(bad_input.x[1], good.x[1]);
  // a TRBO reference does not fit a TRB NMPC
  NmpcConfig trbo_cfg;
  trbo_cfg.model = NmpcModel::Trbo1d;
  const Nmpc trbo(TrbParams::tron1(), trbo_cfg);
  NmpcReference trbo_ref = trbo.makeReference();
  EXPECT_FALSE(nmpc.fillVelocityReference(x0, 0.0, 0.0, trbo_ref));
  EXPECT_TRUE(trbo.fillVelocityReference(trbo.stanceState(), 0.5, 0.0, trbo_ref));
}

TEST(NmpcRobustness, InvalidSchedulesGiveStatus) {
  Nmpc trb(TrbParams::tron1());
  InstanceSetup s;
  fill(Instance::StanceForward, trb, s);
  ContactSchedule bad(trb.horizon() - 1);
  EXPECT_EQ(trb.solve(s.x0, s.ref, bad).status, NmpcStatus::InvalidSchedule);
  bad = s.schedule;
  bad[4].wheel = {ContactMode::Swing, ContactMode::Swing};
  EXPECT_EQ(trb.solve(s.x0, s.ref, bad).status, NmpcStatus::InvalidSchedule);
  bad = s.schedule;
  bad[4].object = ObjectMode::Slip;  // no object in the TRB model
  EXPECT_EQ(trb.solve(s.x0, s.ref, bad).status, NmpcStatus::InvalidSchedule);
  EXPECT_NE(std::string(trb.solution().message), "");

  Nmpc trbo(TrbParams::tron1(), baseConfig(Instance::TrboPush));
  InstanceSetup t;
  fill(Instance::TrboPush, trbo, t);
  bad = t.schedule;
  bad[12].wheel[1] = ContactMode::Ground;  // slip, but nothing pushes the object
  EXPECT_EQ(trbo.solve(t.x0, t.ref, bad).status, NmpcStatus::InvalidSchedule);
  bad = t.schedule;
  bad[12].slide_direction = 0;
  EXPECT_EQ(trbo.solve(t.x0, t.ref, bad).status, NmpcStatus::InvalidSchedule);
  EXPECT_TRUE(allFinite(trbo.solution()));
}

TEST(NmpcRobustness, SolverInfeasibleScheduleFallsBackToTheShiftedPlan) {
  NmpcConfig c = baseConfig(Instance::TrboPush);
  c.max_iterations = 60;
  Nmpc nmpc(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(Instance::TrboPush, nmpc, s);
  ASSERT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
  const Eigen::VectorXd u1 = nmpc.solution().u[1];
  // The object moves at 5 m/s but the schedule says "stick" from the first stage: stopping it
  // within one stage needs |f_o| = 500 N > mu_o (m_o g + lambda_z_max) = 156 N. Infeasible.
  InstanceSetup bad = s;
  bad.x0[trbo1d::kVel + trbo1d::kObjectPos] = 5.0;
  for (int k = 0; k < nmpc.horizon(); ++k) bad.schedule[k].object = ObjectMode::Stick;
  const NmpcSolution& f = nmpc.solve(bad.x0, bad.ref, bad.schedule);
  std::printf("infeasible: %s (%s), %d iterations\n", toString(f.status), f.message,
              f.stats.iterations);
  EXPECT_FALSE(f.status == NmpcStatus::Solved);
  EXPECT_TRUE(f.status == NmpcStatus::Infeasible || f.status == NmpcStatus::NumericalFailure ||
              f.status == NmpcStatus::MaxIterations);
  EXPECT_TRUE(f.fallback);
  EXPECT_FALSE(f.ok());
  EXPECT_LE((f.u0 - u1).norm(), 1e-12) << "the previous plan, shifted by one stage";
  EXPECT_TRUE(allFinite(f));
  // and it recovers on a feasible problem
  EXPECT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
}

TEST(NmpcRobustness, TimeAndIterationLimitsReturnTheBestIterate) {
  NmpcConfig c = baseConfig(Instance::StanceForward);
  c.max_iterations = 3;
  Nmpc nmpc(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(Instance::StanceForward, nmpc, s);
  const NmpcSolution& a = nmpc.solve(s.x0, s.ref, s.schedule);
  EXPECT_EQ(a.status, NmpcStatus::MaxIterations);
  EXPECT_TRUE(allFinite(a));
  c.max_iterations = 100;
  c.time_limit_s = 1e-7;
  Nmpc t(TrbParams::tron1(), c);
  const NmpcSolution& b = t.solve(s.x0, s.ref, s.schedule);
  EXPECT_EQ(b.status, NmpcStatus::TimeLimit);
  // the cold start (the stance, an equilibrium) is feasible: it is the best iterate
  EXPECT_FALSE(b.fallback);
  EXPECT_LE(b.stats.primal_residual, c.accept_primal_residual);
  EXPECT_TRUE(allFinite(b));
}

TEST(NmpcWarmStart, ShiftedWarmStartNeedsFewerIterations) {
  Nmpc nmpc(TrbParams::tron1());
  InstanceSetup s;
  fill(Instance::StanceForward, nmpc, s);
  const NmpcSolution& a = nmpc.solve(s.x0, s.ref, s.schedule);
  ASSERT_EQ(a.status, NmpcStatus::Solved);
  const int cold = a.stats.iterations;
  EXPECT_FALSE(a.stats.warm_started);
  for (int step = 0; step < 5; ++step) {
    advance(nmpc, s, 0.01, 0.5, 0.0);
    const NmpcSolution& b = nmpc.solve(s.x0, s.ref, s.schedule);
    ASSERT_EQ(b.status, NmpcStatus::Solved) << step;
    EXPECT_TRUE(b.stats.warm_started);
    EXPECT_LT(b.stats.iterations, cold) << step;
    std::printf("step %d: cold %d, warm %d iterations\n", step, cold, b.stats.iterations);
  }
}

TEST(NmpcRti, PrepareFeedbackTracksTheFullSolve) {
  NmpcConfig c;
  Nmpc rti(TrbParams::tron1(), c);
  Nmpc full(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(Instance::StanceForward, rti, s);
  EXPECT_EQ(rti.feedback(s.x0).status, NmpcStatus::NotPrepared);
  ASSERT_EQ(rti.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
  for (int step = 0; step < 5; ++step) {
    InstanceSetup next = s;
    next.x0 = rti.solution().x[1];
    next.x0[trb::kVel + trb::kTorsoPos] += 0.005;
    ASSERT_TRUE(rti.fillVelocityReference(next.x0, 0.5, 0.0, next.ref));
    ASSERT_EQ(rti.prepare(next.ref, next.schedule), NmpcStatus::Solved);
    const NmpcSolution& r = rti.feedback(next.x0);
    ASSERT_EQ(r.status, NmpcStatus::RtiStep);
    EXPECT_TRUE(allFinite(r));
    const NmpcSolution& f = full.solve(next.x0, next.ref, next.schedule);
    ASSERT_EQ(f.status, NmpcStatus::Solved);
    const double du =
        (r.u0 - f.u0).lpNorm<Eigen::Infinity>() / std::max(1.0, f.u0.lpNorm<Eigen::Infinity>());
    std::printf("RTI step %d: |u0_rti - u0_full| / |u0| = %.2e\n", step, du);
    EXPECT_LE(du, 0.05) << step;
    EXPECT_EQ((r.x[0] - next.x0).norm(), 0.0);
    s = next;
  }
  // RTI needs the Riccati back end
  NmpcConfig ci;
  ci.backend = ocp::SolverBackend::Ipopt;
  Nmpc ip(TrbParams::tron1(), ci);
  EXPECT_EQ(ip.prepare(s.ref, s.schedule), NmpcStatus::NotPrepared);
  EXPECT_EQ(ip.feedback(s.x0).status, NmpcStatus::NotPrepared);
}

namespace {
// Adds the chord steps of the counted warm solve to `chords`.
void checkNoAllocation(Instance inst, int& chords, int threads = 1) {
  {
    NmpcConfig cfg = baseConfig(inst);
    cfg.riccati.num_threads = threads;
    Nmpc nmpc(TrbParams::tron1(), cfg);
    InstanceSetup s;
    fill(inst, nmpc, s);
    ASSERT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);  // warm-up
    InstanceSetup next = s;
    next.x0 = nmpc.solution().x[1];
    next.schedule.shift();
    Eigen::VectorXd bad = next.x0;
    bad[0] = std::numeric_limits<double>::quiet_NaN();
    test::AllocationCounter counter;
    const NmpcStatus st_solve = nmpc.solve(next.x0, next.ref, next.schedule).status;
    const std::size_t n_solve = counter.count();
    chords += nmpc.solution().stats.chord_steps;
    counter.reset();
    nmpc.prepare(next.ref, next.schedule);
    const NmpcStatus st_rti = nmpc.feedback(next.x0).status;
    const std::size_t n_rti = counter.count();
    counter.reset();
    nmpc.solve(bad, next.ref, next.schedule);
    const std::size_t n_bad = counter.count();
    EXPECT_EQ(st_solve, NmpcStatus::Solved) << name(inst);
    EXPECT_EQ(st_rti, NmpcStatus::RtiStep) << name(inst);
    EXPECT_EQ(n_solve, 0u) << name(inst) << " threads " << threads << ": solve() allocated";
    EXPECT_EQ(n_rti, 0u) << name(inst) << " threads " << threads
                         << ": prepare()/feedback() allocated";
    EXPECT_EQ(n_bad, 0u) << name(inst) << " threads " << threads << ": the fallback allocated";
  }
}
}  // namespace

TEST(NmpcAllocation, SolvePrepareFeedbackDoNotAllocate) {
  if (!test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting unavailable";
  int chords = 0;
  checkNoAllocation(Instance::StanceForward, chords);
  checkNoAllocation(Instance::LateralStep, chords);
  // the warm TRBO step backtracks in the line search (function-only evaluations)
  checkNoAllocation(Instance::TrboPush, chords);
  // with the helper thread (the counter sees every thread's allocations)
  checkNoAllocation(Instance::StanceForward, chords, 2);
  checkNoAllocation(Instance::TrboPush, chords, 2);
  EXPECT_GT(chords, 0) << "no counted solve took a chord step";
}
