// NmpcTrajectory::sample against hand-computed values: states interpolated linearly between
// knots at the stage times, input and mode of the interval that holds the stage time, the
// first values before the start, the last state at rest after the end; and check() refusing
// malformed trajectories.
#include <gtest/gtest.h>

#include "pedi/nmpc/nmpc_trajectory.hpp"

namespace pedi {
namespace {

// Two states, three inputs: knots at 1.0, 1.1, 1.3 s (uneven intervals).
NmpcTrajectory smallTrajectory() {
  NmpcTrajectory tr;
  tr.t = {1.0, 1.1, 1.3};
  tr.x = {Eigen::Vector4d(0, 0, 1, 2), Eigen::Vector4d(1, 10, 3, 4), Eigen::Vector4d(3, 30, 5, 6)};
  tr.u = {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2)};
  tr.modes.resize(2);
  tr.modes[1].object = ObjectMode::Slip;
  tr.modes[1].wheel = {ContactMode::Object, ContactMode::Object};
  return tr;
}

TEST(NmpcTrajectory, SamplesStatesInputsAndModesAtTheStageTimes) {
  const NmpcTrajectory tr = smallTrajectory();
  ASSERT_STREQ(tr.check(4, 3), "");
  const int N = 8;
  NmpcReference ref{std::vector<Eigen::VectorXd>(N + 1, Eigen::VectorXd::Zero(4)),
                    std::vector<Eigen::VectorXd>(N, Eigen::VectorXd::Zero(3))};
  ContactSchedule s(N);
  ASSERT_TRUE(tr.sample(0.95, 0.05, ref, s));  // stages at 0.95, 1.00, ..., 1.35
  const double t[] = {0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35};
  for (int j = 0; j <= N; ++j) {
    Eigen::Vector4d want;
    int k = 0;
    if (t[j] <= 1.0) {
      want = tr.x[0];
    } else if (t[j] < 1.1) {
      const double a = (t[j] - 1.0) / 0.1;
      want = (1 - a) * tr.x[0] + a * tr.x[1];
    } else if (t[j] < 1.3 - 1e-12) {
      const double a = (t[j] - 1.1) / 0.2;
      want = (1 - a) * tr.x[1] + a * tr.x[2];
      k = 1;
    } else {
      want = tr.x[2];
      want.tail<2>().setZero();  // at rest after the end
      k = 1;
    }
    EXPECT_LT((ref.x[j] - want).norm(), 1e-9) << "stage " << j;
    if (j < N) {
      EXPECT_DOUBLE_EQ(ref.u[j][0], k == 0 ? 1.0 : 2.0) << j;
      EXPECT_EQ(s[j].object, k == 0 ? ObjectMode::Stick : ObjectMode::Slip) << j;
    }
  }
}

TEST(NmpcTrajectory, CheckAndSampleRefuseMalformedInput) {
  NmpcTrajectory tr = smallTrajectory();
  EXPECT_STRNE(tr.check(5, 3), "");  // wrong state size
  EXPECT_STRNE(tr.check(4, 2), "");  // wrong input size
  NmpcTrajectory bad = tr;
  bad.t[2] = 1.05;  // not increasing
  EXPECT_STRNE(bad.check(4, 3), "");
  bad = tr;
  bad.x[1][0] = NAN;
  EXPECT_STRNE(bad.check(4, 3), "");
  bad = tr;
  bad.modes.pop_back();
  EXPECT_STRNE(bad.check(4, 3), "");
  EXPECT_STRNE(NmpcTrajectory{}.check(4, 3), "");
  NmpcReference ref{std::vector<Eigen::VectorXd>(3, Eigen::VectorXd::Zero(4)),
                    std::vector<Eigen::VectorXd>(2, Eigen::VectorXd::Zero(3))};
  ContactSchedule s(3);  // wrong size
  EXPECT_FALSE(tr.sample(1.0, 0.1, ref, s));
  ContactSchedule ok(2);
  EXPECT_FALSE(NmpcTrajectory{}.sample(1.0, 0.1, ref, ok));
  EXPECT_TRUE(tr.sample(1.0, 0.1, ref, ok));
}

}  // namespace
}  // namespace pedi
