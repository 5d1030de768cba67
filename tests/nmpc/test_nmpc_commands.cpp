// What the NMPC hands out (solve() and the real-time iteration's feedback()) is finite and
// inside the input limits, or flagged with a status and replaced by the fallback; checked here
// against the limits recomputed from the config, for states and errors a careless caller or a
// bad estimate produces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nmpc/nmpc_instances.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/nmpc/nmpc.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {

// Every input of the solution inside the limits of the config (leg forces and wheel torques
// up to the documented slack; u_0's contact forces inside the friction cone and below
// lambda_z_max on flat ground, a looser test than the pyramid the NMPC imposes).
void expectSafe(const Nmpc& nmpc, const NmpcSolution& sol) {
  const NmpcConfig& c = nmpc.config();
  const NmpcLimits& L = c.limits;
  const double slack = c.accept_primal_residual + 1e-6 * std::max(1.0, L.leg_force_max);
  ASSERT_TRUE(sol.u0.allFinite());
  for (const auto& x : sol.x) ASSERT_TRUE(x.allFinite());
  for (std::size_t k = 0; k < sol.u.size(); ++k) {
    const Eigen::VectorXd& u = sol.u[k];
    ASSERT_TRUE(u.allFinite()) << "stage " << k;
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(u.segment<3>(trb::legForce(i)).cwiseAbs().maxCoeff(), L.leg_force_max + slack)
          << "stage " << k << " leg " << i << " (" << toString(sol.status) << ")";
      EXPECT_LE(std::abs(u[trb::wheelTorque(i)]), L.wheel_torque_max + slack)
          << "stage " << k << " wheel " << i;
    }
  }
  EXPECT_EQ(sol.u0, sol.u[0]);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d f = sol.u0.segment<3>(trb::grf(i));
    EXPECT_LE(f.z(), L.lambda_z_max + slack) << "wheel " << i;
    EXPECT_LE(f.head<2>().norm(), L.mu_wheel_ground * f.z() + slack) << "wheel " << i;
  }
}

// A converged plan to start the real-time iteration from.
struct RtiFixture {
  Nmpc nmpc{TrbParams::tron1(), NmpcConfig{}};
  InstanceSetup s;
  RtiFixture() {
    fill(Instance::StanceForward, nmpc, s);
    EXPECT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
  }
  // prepare() at the predicted x_1, feedback() at x_1 + dx.
  const NmpcSolution& step(int index, double dx) {
    Eigen::VectorXd x1 = nmpc.solution().x[1];
    EXPECT_TRUE(nmpc.fillVelocityReference(x1, 0.5, 0.0, s.ref));
    s.schedule.shift();
    EXPECT_EQ(nmpc.prepare(s.ref, s.schedule), NmpcStatus::Solved);
    x1[index] += dx;
    return nmpc.feedback(x1);
  }
};

}  // namespace

// A state 1e300 away (a bad estimate) used to come back ok() with u0 = 7e302.
TEST(NmpcCommands, FeedbackFarFromThePreparedStateFallsBack) {
  for (const double dx : {1e300, 1e100, 1e20, 1e6}) {
    RtiFixture f;
    const NmpcSolution& r = f.step(trb::kTorsoPos, dx);
    std::printf("feedback at +%.0e m: %s (%s)\n", dx, toString(r.status), r.message);
    EXPECT_FALSE(r.ok()) << dx;
    EXPECT_TRUE(r.fallback);
    EXPECT_TRUE(r.status == NmpcStatus::CommandOutOfLimits ||
                r.status == NmpcStatus::NumericalFailure)
        << toString(r.status);
    expectSafe(f.nmpc, r);
  }
}

// A 2 m/s velocity error used to give ok() with a leg force 10 N over the 400 N limit: the step
// is either within the limits or flagged CommandOutOfLimits.
TEST(NmpcCommands, FeedbackAfterAVelocityErrorIsWithinLimits) {
  int flagged = 0;
  for (const double dv : {-3.0, -2.0, -1.0, 0.5, 1.0, 2.0, 3.0}) {
    for (const int axis : {0, 1, 2}) {
      RtiFixture f;
      const NmpcSolution& r = f.step(trb::kVel + trb::kTorsoPos + axis, dv);
      SCOPED_TRACE(::testing::Message() << "dv " << dv << " axis " << axis);
      if (r.ok()) {
        EXPECT_EQ(r.status, NmpcStatus::RtiStep);
      } else {
        EXPECT_EQ(r.status, NmpcStatus::CommandOutOfLimits) << r.message;
        ++flagged;
      }
      expectSafe(f.nmpc, r);
    }
  }
  std::printf("velocity errors: %d of 21 real-time steps flagged CommandOutOfLimits\n", flagged);
}

// The full solve: hostile initial states come back Solved within the limits, or as a fallback
// with a status; never a command outside the limits.
TEST(NmpcCommands, SolveFromHostileStatesIsWithinLimits) {
  for (const double dx : {1e300, 1e20, 10.0}) {
    for (const int index : {trb::kTorsoPos, trb::kVel + trb::kTorsoPos, trb::kVel + trb::kNq - 1}) {
      Nmpc nmpc(TrbParams::tron1(), NmpcConfig{});
      InstanceSetup s;
      fill(Instance::StanceForward, nmpc, s);
      ASSERT_EQ(nmpc.solve(s.x0, s.ref, s.schedule).status, NmpcStatus::Solved);
      Eigen::VectorXd x0 = nmpc.solution().x[1];
      x0[index] += dx;
      const NmpcSolution& r = nmpc.solve(x0, s.ref, s.schedule);
      SCOPED_TRACE(::testing::Message()
                   << "dx " << dx << " index " << index << " -> " << toString(r.status));
      EXPECT_EQ(r.ok(), !r.fallback);
      expectSafe(nmpc, r);
    }
  }
}
