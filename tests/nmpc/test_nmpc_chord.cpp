// Two ways of saving work that change the path, not the optimum; the closed loop with each must
// plan what it plans without it (to the solver tolerance), on every instance:
// - chord steps (RiccatiIpmOptions::chord_tol_factor): the last iteration of a warm solve reuses
//   the previous factorisation;
// - the shifted curvature (RiccatiIpmOptions::reuse_shifted_curvature): the first Newton step of
//   a shifted warm start takes the last solve's constraint curvature of stage k+1 at stage k.
#include <gtest/gtest.h>

#include "nmpc/nmpc_instances.hpp"
#include "pedi/nmpc/testing/nmpc_access.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {
// max_k |a_k - b_k|_inf relative to max_k |b_k|_inf
double relDiff(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  if (a.size() != b.size()) return 1e300;
  double d = 0.0, s = 1.0;
  for (size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, (a[k] - b[k]).lpNorm<Eigen::Infinity>());
    s = std::max(s, b[k].lpNorm<Eigen::Infinity>());
  }
  return d / s;
}

int compareChord(Instance inst) {
  NmpcConfig with = baseConfig(inst), without = with;
  without.riccati.chord_tol_factor = 0.0;
  Nmpc a(TrbParams::tron1(), with), b(TrbParams::tron1(), without);
  InstanceSetup s;
  int chords = 0;
  closedLoopPair(inst, a, b, s, 6, [&](const NmpcSolution& sa, const NmpcSolution& sb, int step) {
    EXPECT_EQ(sa.status, NmpcStatus::Solved) << name(inst) << " step " << step;
    EXPECT_EQ(sb.status, NmpcStatus::Solved) << name(inst) << " step " << step;
    EXPECT_EQ(sb.stats.chord_steps, 0);
    EXPECT_LE(sa.stats.dual_residual, sb.stats.dual_residual * 1e3 + 1e-5);
    EXPECT_LE(relDiff(sa.u, sb.u), 1e-5) << name(inst) << " step " << step;
    EXPECT_LE(relDiff(sa.x, sb.x), 1e-5) << name(inst) << " step " << step;
    chords += sa.stats.chord_steps;
  });
  return chords;
}
}  // namespace

TEST(NmpcChord, ChordStepsPlanWhatNewtonStepsPlan) {
  int chords = 0;
  for (Instance inst : kAllInstances) chords += compareChord(inst);
  EXPECT_GT(chords, 6) << "warm solves should end with a chord step";
}

namespace {
int factorisations(const NmpcSolution& s) { return s.stats.iterations - s.stats.chord_steps; }

void compareCurvatureReuse(Instance inst) {
  NmpcConfig with = baseConfig(inst), without = with;
  without.riccati.reuse_shifted_curvature = false;
  Nmpc a(TrbParams::tron1(), with), b(TrbParams::tron1(), without);
  const int N = a.horizon();
  InstanceSetup s;
  int iterations_a = 0, iterations_b = 0;
  closedLoopPair(inst, a, b, s, 6, [&](const NmpcSolution& sa, const NmpcSolution& sb, int step) {
    ASSERT_EQ(sa.status, NmpcStatus::Solved) << name(inst) << " step " << step;
    ASSERT_EQ(sb.status, NmpcStatus::Solved) << name(inst) << " step " << step;
    EXPECT_LE(relDiff(sa.u, sb.u), 1e-5) << name(inst) << " step " << step;
    EXPECT_LE(relDiff(sa.x, sb.x), 1e-5) << name(inst) << " step " << step;
    // every factorisation evaluates the curvature at all N+1 stages, except the first one of a
    // shifted warm start (step > 0), which evaluates it only at stages N-1 and N
    EXPECT_EQ(sb.stats.curvature_evaluations, factorisations(sb) * (N + 1)) << name(inst);
    const int saved = step > 0 ? N - 1 : 0;
    EXPECT_EQ(sa.stats.curvature_evaluations, factorisations(sa) * (N + 1) - saved)
        << name(inst) << " step " << step;
    if (step > 0) iterations_a += sa.stats.iterations, iterations_b += sb.stats.iterations;
  });
  // the reused curvature is nearly exact: no more iterations than with the evaluated one
  EXPECT_LE(iterations_a, iterations_b + 1) << name(inst);
}
}  // namespace

TEST(NmpcCurvatureReuse, ShiftedCurvaturePlansWhatEvaluatedCurvaturePlans) {
  for (Instance inst : kAllInstances) compareCurvatureReuse(inst);
}

// Only a guess declared shifted reuses the curvature, once: shift() (or shiftCurvature() after
// setInitialGuess()); a plain setInitialGuess(), a cold start (reset()) and prepare() clear the
// declaration.
TEST(NmpcCurvatureReuse, OnlyAShiftedGuessReusesTheCurvatureOnce) {
  const Instance inst = Instance::StanceForward;
  Nmpc nmpc(TrbParams::tron1(), baseConfig(inst));
  const int N = nmpc.horizon();
  InstanceSetup s;
  fill(inst, nmpc, s);
  ASSERT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
  auto& solver = dynamic_cast<ocp::RiccatiIpmSolver&>(NmpcTestAccess::solver(nmpc));
  // each solve starts from a pushed state, so that it takes Newton steps
  auto evaluationsSaved = [&](const char* what) {
    NmpcTestAccess::problem(nmpc).x0[trb::kVel + trb::kTorsoPos] += 0.01;
    EXPECT_EQ(solver.solve(), ocp::SolverStatus::Solved) << what;
    EXPECT_GT(solver.stats().iterations, solver.stats().chord_steps) << what;
    const ocp::SolverStats& st = solver.stats();
    return (st.iterations - st.chord_steps) * (N + 1) - st.curvature_evaluations;
  };
  solver.shift();
  EXPECT_EQ(evaluationsSaved("shift"), N - 1);
  EXPECT_EQ(evaluationsSaved("solve again"), 0);
  const ocp::OcpSolution guess = solver.solution();
  solver.shift();
  solver.setInitialGuess(guess);
  EXPECT_EQ(evaluationsSaved("setInitialGuess after shift"), 0);
  solver.setInitialGuess(guess);
  solver.shiftCurvature();
  EXPECT_EQ(evaluationsSaved("setInitialGuess + shiftCurvature"), N - 1);
  solver.shift();
  solver.reset();
  EXPECT_EQ(evaluationsSaved("reset"), 0);
  // a solve whose only factorisation reused the curvature leaves only what it evaluated (stages
  // N-1 and N) to shift on: the next shifted solve reuses stage N-1's, now at N-2, and
  // evaluates the rest (a reused curvature would age one stage per solve)
  solver.shift();
  solver.options().max_iterations = 1;
  NmpcTestAccess::problem(nmpc).x0[trb::kVel + trb::kTorsoPos] += 0.01;
  solver.solve();
  EXPECT_EQ(solver.stats().iterations, 1);
  EXPECT_EQ(solver.stats().curvature_evaluations, 2);  // stages N-1 and N
  solver.options().max_iterations = 100;
  solver.shift();
  EXPECT_EQ(evaluationsSaved("shift after a solve on the reused curvature only"), 1);
  // (with the exact curvature, which the real-time iteration evaluates at the shifted point)
  solver.options().rti_exact_hessian = true;
  solver.shift();
  ASSERT_EQ(solver.prepare(), ocp::SolverStatus::Solved);
  EXPECT_EQ(solver.stats().curvature_evaluations, N + 1);
  EXPECT_EQ(evaluationsSaved("prepare"), 0);
  // a Gauss-Newton real-time iteration leaves no curvature to shift: the next shift() reuses
  // nothing (the stored curvature would be a solve older)
  solver.options().rti_exact_hessian = false;
  solver.shift();
  ASSERT_EQ(solver.prepare(), ocp::SolverStatus::Solved);
  EXPECT_EQ(solver.stats().curvature_evaluations, 0);
  ASSERT_EQ(solver.feedback(NmpcTestAccess::problem(nmpc).x0), ocp::SolverStatus::Solved);
  solver.shift();
  EXPECT_EQ(evaluationsSaved("shift after a Gauss-Newton prepare"), 0);
}
