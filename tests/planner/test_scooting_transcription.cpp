// The scooting NLP's derivatives against central finite differences.
#include <gtest/gtest.h>

#include "nlp_checks.hpp"
#include "pedi/planner/scooting_transcription.hpp"

namespace {

using pedi::ScootingProblem;
using pedi::ScootingTranscription;

TEST(ScootingTranscription, SizesAndPattern) {
  const ScootingProblem pr = ScootingProblem::scootingCycle(0.2, 0.1, 0.2, 0.02);
  const ScootingTranscription tr(pr);
  EXPECT_EQ(tr.N(), 25);
  EXPECT_EQ(tr.numVariables(), 20 * 25 + 14);
  EXPECT_EQ(pedi::test::patternErrors(tr), 0);
}

TEST(ScootingTranscription, ConstraintJacobianMatchesCentralDifferences) {
  const ScootingTranscription tr(ScootingProblem::scootingCycle(0.2, 0.1, 0.2, 0.02));
  EXPECT_LT(pedi::test::jacobianError(tr, pedi::test::perturbedGuess(tr, 1, 0.05, 20.0)), 1e-6);
}

TEST(ScootingTranscription, CostGradientAndLagrangianHessianMatchFiniteDifferences) {
  const ScootingTranscription tr(ScootingProblem::scootingCycle(0.1, 0.06, 0.1, 0.02));
  const pedi::test::GradientHessianError e =
      pedi::test::gradientHessianError(tr, pedi::test::perturbedGuess(tr, 2, 0.05, 20.0), 3);
  EXPECT_LT(e.gradient, 1e-6);
  EXPECT_LT(e.hessian, 1e-5);
}

}  // namespace
