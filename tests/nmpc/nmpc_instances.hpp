#pragma once
// The four reference NMPC instances (used by tests/nmpc and benchmarks/nmpc; docs/nmpc.md):
//   stance_forward  TRB, standing still, 0.5 m/s forward reference, both wheels on the ground
//   spin            TRB, spin in place at 2 rad/s
//   lateral_step    TRB, the left wheel swings for 10 stages and lands 8 cm further left
//   trbo_push       TRBO-1D, the right wheel on the object pushes it to the right (-y):
//                   stick for 8 stages, then slip with d = -1
#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"
#include "pedi/nmpc/nmpc.hpp"

namespace pedi::nmpc_test {

enum class Instance { StanceForward, Spin, LateralStep, TrboPush };
/// The four instances, in the order the tests and the benchmark report them.
inline constexpr Instance kAllInstances[] = {Instance::StanceForward, Instance::Spin,
                                             Instance::LateralStep, Instance::TrboPush};
inline const char* name(Instance i) {
  switch (i) {
    case Instance::StanceForward:
      return "stance_forward";
    case Instance::Spin:
      return "spin";
    case Instance::LateralStep:
      return "lateral_step";
    case Instance::TrboPush:
      return "trbo_push";
  }
  return "?";
}

struct InstanceSetup {
  NmpcConfig cfg;
  Eigen::VectorXd x0;
  NmpcReference ref;
  ContactSchedule schedule;
};

inline NmpcConfig baseConfig(Instance inst, int N = 25) {
  NmpcConfig c;
  c.model = inst == Instance::TrboPush ? NmpcModel::Trbo1d : NmpcModel::Trb;
  c.horizon = N;
  return c;
}

/// Fills x0, reference and schedule for `inst` on an Nmpc built from baseConfig(inst).
inline void fill(Instance inst, const Nmpc& nmpc, InstanceSetup& s) {
  const int N = nmpc.horizon(), nq = nmpc.nx() / 2;
  s.x0 = nmpc.stanceState();
  s.ref = nmpc.makeReference();
  s.schedule = ContactSchedule::ground(N);
  const double dt = nmpc.config().dt;
  auto velocity = [&](double v, double w) {
    if (!nmpc.fillVelocityReference(s.x0, v, w, s.ref))
      throw std::logic_error("fillVelocityReference: wrong sizes");
  };
  switch (inst) {
    case Instance::StanceForward:
      velocity(0.5, 0.0);
      break;
    case Instance::Spin:
      velocity(0.0, 2.0);
      break;
    case Instance::LateralStep: {
      velocity(0.0, 0.0);
      const int a = std::min(5, N / 5), b = std::min(a + 10, N - 2);  // swing stages [a, b)
      for (int k = a; k < b; ++k) s.schedule[k].wheel[0] = ContactMode::Swing;
      const int wy = trb::wheelPos(0) + 1, wz = trb::wheelPos(0) + 2;
      const double dy = 0.08, lift = 0.05;
      for (int k = 0; k <= N; ++k) {
        const double ph = std::clamp((k - a) / double(b - a), 0.0, 1.0);
        s.ref.x[k][wy] += dy * ph;
        s.ref.x[k][trb::kTorsoPos + 1] += 0.5 * dy * ph;
        if (k > a && k < b) s.ref.x[k][wz] += lift * std::sin(M_PI * ph);
      }
      for (int k = 0; k < N; ++k)
        if (s.schedule[k].wheel[0] == ContactMode::Swing) {
          // the right wheel carries everything during the swing
          s.ref.u[k].segment<3>(trb::grf(1)) += s.ref.u[k].segment<3>(trb::grf(0));
          s.ref.u[k].segment<3>(trb::grf(0)).setZero();
        }
      (void)dt;
      break;
    }
    case Instance::TrboPush: {
      velocity(0.0, 0.0);
      const int ks = std::min(8, N / 3);
      for (int k = 0; k < N; ++k) {
        s.schedule[k].wheel[1] = ContactMode::Object;
        s.schedule[k].object = k < ks ? ObjectMode::Stick : ObjectMode::Slip;
        s.schedule[k].slide_direction = -1;
      }
      const double v = 0.15;  // desired object speed while slipping [m/s], to the right (-y)
      for (int k = 0; k <= N; ++k) {
        const double t = std::max(0, k - ks) * dt;
        s.ref.x[k][trbo1d::kObjectPos] = s.x0[trbo1d::kObjectPos] - v * t;
        s.ref.x[k][nq + trbo1d::kObjectPos] = k > ks ? -v : 0.0;
        s.ref.x[k][trb::wheelPos(1) + 1] = s.x0[trb::wheelPos(1) + 1] - v * t;
        s.ref.x[k][nq + trb::wheelPos(1) + 1] = k > ks ? -v : 0.0;
      }
      break;
    }
  }
}

/// One step of the perfect-model closed loop of the warm-start benchmark and tests: the measured
/// state is the plan's x_1 plus `push` m/s of torso forward velocity; reference and schedule move
/// one stage (their last stage repeated).
inline void advanceShifted(const NmpcSolution& plan, double push, InstanceSetup& s) {
  s.x0 = plan.x[1];
  s.x0[trb::kVel + trb::kTorsoPos] += push;
  for (size_t k = 0; k + 1 < s.ref.x.size(); ++k) s.ref.x[k] = s.ref.x[k + 1];
  for (size_t k = 0; k + 1 < s.ref.u.size(); ++k) s.ref.u[k] = s.ref.u[k + 1];
  s.schedule.shift();
}

/// Two NMPCs on instance `inst` through the same closed loop: `steps` warm solves from the
/// instance's set-up (left in `s`), each followed by check(solution_a, solution_b, step), the
/// loop advanced along b's plan (advanceShifted, 0.01 push).
template <class Check>
void closedLoopPair(Instance inst, Nmpc& a, Nmpc& b, InstanceSetup& s, int steps, Check check) {
  fill(inst, a, s);
  for (int step = 0; step < steps; ++step) {
    const NmpcSolution& sa = a.solve(s.x0, s.ref, s.schedule);
    const NmpcSolution& sb = b.solve(s.x0, s.ref, s.schedule);
    check(sa, sb, step);
    advanceShifted(sb, 0.01, s);
  }
}

}  // namespace pedi::nmpc_test
