// Chord steps (RiccatiIpmOptions::chord_tol_factor): the last iteration of a warm solve reuses
// the previous factorisation. They change the path, not the optimum: the closed loop with chord
// steps must plan what it plans without them (to the solver tolerance), on every instance.
#include <gtest/gtest.h>

#include "nmpc/nmpc_instances.hpp"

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
  for (Instance inst :
       {Instance::StanceForward, Instance::Spin, Instance::LateralStep, Instance::TrboPush})
    chords += compareChord(inst);
  EXPECT_GT(chords, 6) << "warm solves should end with a chord step";
}
