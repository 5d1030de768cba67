// The NMPC on the reference instances (nmpc_instances.hpp): the Riccati IPM and Ipopt reach the
// same optimum, every constraint holds, and the solutions obey the contact physics (checked from
// the raw states and inputs, not through the stage model), incl. the TRBO Coulomb law at every
// stage.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "nmpc/nmpc_instances.hpp"
#include "nmpc/nmpc_test_utils.hpp"
#include "pedi/generated/trb.hpp"
#include "pedi/generated/trbo1d.hpp"
#include "pedi/nmpc/testing/nmpc_access.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {

struct Pair {
  std::unique_ptr<Nmpc> fast, ref;
  InstanceSetup s;
};

Pair solveBoth(Instance inst) {
  Pair p;
  NmpcConfig c = baseConfig(inst);
  c.tol = 1e-10;
  c.max_iterations = 300;
  p.fast = std::make_unique<Nmpc>(TrbParams::tron1(), c);
  c.backend = ocp::SolverBackend::Ipopt;
  p.ref = std::make_unique<Nmpc>(TrbParams::tron1(), c);
  fill(inst, *p.fast, p.s);
  const NmpcSolution& a = p.fast->solve(p.s.x0, p.s.ref, p.s.schedule);
  const NmpcSolution& b = p.ref->solve(p.s.x0, p.s.ref, p.s.schedule);
  std::printf("%s: riccati %s %d it %.1f ms obj %.10g | ipopt %s %d it %.1f ms obj %.10g\n",
              name(inst), toString(a.status), a.stats.iterations, 1e3 * a.stats.solve_time_s,
              a.stats.objective, toString(b.status), b.stats.iterations, 1e3 * b.stats.solve_time_s,
              b.stats.objective);
  return p;
}

void compare(Instance inst) {
  Pair p = solveBoth(inst);
  const NmpcSolution& a = p.fast->solution();
  const NmpcSolution& b = p.ref->solution();
  ASSERT_EQ(a.status, NmpcStatus::Solved) << name(inst);
  ASSERT_EQ(b.status, NmpcStatus::Solved) << name(inst);
  EXPECT_FALSE(a.fallback);
  const double diff = relativeDifference(a.x, a.u, b.x, b.u);
  std::printf("%s: relative trajectory difference %.2e\n", name(inst), diff);
  EXPECT_LE(diff, 1e-5) << name(inst);
  EXPECT_NEAR(a.stats.objective, b.stats.objective, 1e-7 * std::max(1.0, b.stats.objective));
  EXPECT_LE(maxViolation(*p.fast, a.x, a.u), 1e-6) << name(inst);
  EXPECT_LE(maxViolation(*p.ref, b.x, b.u), 1e-6) << name(inst);
  EXPECT_EQ(a.u0, a.u[0]);
  // same active set (by value; rows within 1e-6 of their bound count as active)
  const auto sa = activeByValue(*p.fast, a.x, a.u, 1e-6);
  const auto sb = activeByValue(*p.ref, b.x, b.u, 1e-6);
  ASSERT_EQ(sa.size(), sb.size());
  int n_active = 0, n_diff = 0;
  for (size_t i = 0; i < sa.size(); ++i) n_active += sa[i], n_diff += sa[i] != sb[i];
  std::printf("%s: %d active inequalities/bounds, %d differ\n", name(inst), n_active, n_diff);
  EXPECT_EQ(n_diff, 0) << name(inst);
}

// Friction pyramid and normal-force range, computed from u and the contact frame of the state.
void checkContactForces(const Nmpc& nmpc, const NmpcSolution& sol, const ContactSchedule& sch) {
  const NmpcLimits& L = nmpc.config().limits;
  const bool trbo = nmpc.config().model == NmpcModel::Trbo1d;
  for (int k = 0; k < nmpc.horizon(); ++k) {
    double kin[38];
    const double* p = NmpcTestAccess::stageModel(nmpc).paramArray(k);
    if (trbo)
      generated::trbo1d_contact_kinematics(sol.x[k].data(), p, kin);
    else
      generated::trb_contact_kinematics(sol.x[k].data(), p, kin);
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d lam = sol.u[k].segment<3>(trb::grf(i));
      if (sch[k].wheel[i] == ContactMode::Swing) {
        EXPECT_LE(lam.norm(), 1e-8) << "stage " << k << " wheel " << i;
        continue;
      }
      const Eigen::Matrix3d Rc = Eigen::Map<const Eigen::Matrix3d>(kin + 19 * i + 3);
      const Eigen::Vector3d l = Rc.transpose() * lam;
      const double mu0 =
          sch[k].wheel[i] == ContactMode::Object ? L.mu_wheel_object : L.mu_wheel_ground;
      const double mu = mu0 / std::sqrt(2.0);  // inscribed pyramid (default)
      EXPECT_LE(std::abs(l.x()), mu * l.z() + 1e-6) << "stage " << k << " wheel " << i;
      EXPECT_LE(std::abs(l.y()), mu * l.z() + 1e-6) << "stage " << k << " wheel " << i;
      EXPECT_GE(l.z(), -1e-6);
      EXPECT_LE(l.z(), L.lambda_z_max + 1e-6);
      // inside the true cone as well
      EXPECT_LE(std::hypot(l.x(), l.y()), mu0 * l.z() + 1e-6);
    }
  }
}

}  // namespace

TEST(NmpcVsIpopt, StanceForwardSameOptimum) { compare(Instance::StanceForward); }
TEST(NmpcVsIpopt, SpinInPlaceSameOptimum) { compare(Instance::Spin); }
TEST(NmpcVsIpopt, LateralStepSameOptimum) { compare(Instance::LateralStep); }
TEST(NmpcVsIpopt, TrboPushSameOptimum) { compare(Instance::TrboPush); }

TEST(NmpcPhysics, StanceForwardAcceleratesAndRollsWithoutSlip) {
  NmpcConfig c = baseConfig(Instance::StanceForward);
  c.tol = 1e-9;
  Nmpc nmpc(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(Instance::StanceForward, nmpc, s);
  const NmpcSolution& sol = nmpc.solve(s.x0, s.ref, s.schedule);
  ASSERT_EQ(sol.status, NmpcStatus::Solved);
  const int vx = trb::kVel + trb::kTorsoPos;
  EXPECT_GT(sol.x.back()[vx], 0.2) << "the torso should accelerate towards 0.5 m/s";
  EXPECT_GT(sol.x.back()[trb::kTorsoPos], 0.02);
  const double* p = NmpcTestAccess::stageModel(nmpc).paramArray(0);
  for (int k = 0; k <= nmpc.horizon(); ++k) {
    double kin[38];
    generated::trb_contact_kinematics(sol.x[k].data(), p, kin);
    for (int i = 0; i < 2; ++i) {
      // contact point on the ground, contact velocity ~ 0 (acceleration-level constraint; the
      // semi-implicit Euler step keeps the drift O(dt^2))
      EXPECT_NEAR(kin[19 * i + 14], 0.0, 2e-3) << "stage " << k;
      EXPECT_LE(Eigen::Map<const Eigen::Vector3d>(kin + 19 * i + 15).norm(), 0.05) << k;
    }
  }
  checkContactForces(nmpc, sol, s.schedule);
  // the total vertical force carries the weight on average
  double fz = 0.0;
  for (int k = 0; k < nmpc.horizon(); ++k)
    fz += sol.u[k][trb::grf(0) + 2] + sol.u[k][trb::grf(1) + 2];
  fz /= nmpc.horizon();
  const TrbParams P = TrbParams::tron1();
  EXPECT_NEAR(fz, P.totalMass() * P.gravity_mps2, 0.1 * P.totalMass() * P.gravity_mps2);
}

TEST(NmpcPhysics, SpinTurnsTheTorso) {
  NmpcConfig c = baseConfig(Instance::Spin);
  c.tol = 1e-9;
  Nmpc nmpc(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(Instance::Spin, nmpc, s);
  const NmpcSolution& sol = nmpc.solve(s.x0, s.ref, s.schedule);
  ASSERT_EQ(sol.status, NmpcStatus::Solved);
  const int wz = trb::kVel + trb::kTorsoEuler + 2;
  EXPECT_GT(sol.x.back()[wz], 0.8) << "yaw rate towards 2 rad/s";
  // spinning in place: the wheels turn in opposite directions
  const int s0 = trb::kVel + trb::wheelAngle(0), s1 = trb::kVel + trb::wheelAngle(1);
  EXPECT_LT(sol.x.back()[s0] * sol.x.back()[s1], 0.0);
  // and the torso barely translates
  EXPECT_LT((sol.x.back().head<2>() - s.x0.head<2>()).norm(), 0.05);
  checkContactForces(nmpc, sol, s.schedule);
}

TEST(NmpcPhysics, LateralStepSwingsAboveClearanceAndLands) {
  NmpcConfig c = baseConfig(Instance::LateralStep);
  c.tol = 1e-9;
  Nmpc nmpc(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(Instance::LateralStep, nmpc, s);
  const NmpcSolution& sol = nmpc.solve(s.x0, s.ref, s.schedule);
  ASSERT_EQ(sol.status, NmpcStatus::Solved);
  checkContactForces(nmpc, sol, s.schedule);
  int a = -1, b = -1;
  for (int k = 0; k < nmpc.horizon(); ++k) {
    if (s.schedule[k].wheel[0] == ContactMode::Swing && a < 0) a = k;
    if (a >= 0 && b < 0 && s.schedule[k].wheel[0] != ContactMode::Swing) b = k;
  }
  ASSERT_GT(a, 0);
  ASSERT_GT(b, a + 6);
  const double* p = NmpcTestAccess::stageModel(nmpc).paramArray(0);
  const double clearance = c.limits.swing_clearance;
  double max_height = 0.0;
  for (int k = a + 1; k < b - 1; ++k) {
    double kin[38];
    generated::trb_contact_kinematics(sol.x[k].data(), p, kin);
    max_height = std::max(max_height, kin[14]);
    const int r = std::min(k - a, b - 1 - k);
    const double hmin = clearance * std::min(1.0, r / double(c.limits.swing_ramp_stages));
    EXPECT_GE(kin[14], hmin - 1e-6) << "stage " << k;
  }
  EXPECT_GE(max_height, clearance - 1e-6);
  double kin[38];
  generated::trb_contact_kinematics(sol.x[b].data(), p, kin);
  EXPECT_NEAR(kin[14], 0.0, 1e-6) << "touchdown on the ground";
  EXPECT_LE(Eigen::Map<const Eigen::Vector3d>(kin + 15).norm(), 1e-6) << "touchdown at rest";
  const int wy = trb::wheelPos(0) + 1;
  EXPECT_GT(sol.x[b][wy] - s.x0[wy], 0.02) << "the left wheel stepped left";
}

TEST(NmpcPhysics, TrboPushObeysCoulombAtEveryStage) {
  for (auto be : {ocp::SolverBackend::RiccatiIpm, ocp::SolverBackend::Ipopt}) {
    NmpcConfig c = baseConfig(Instance::TrboPush);
    c.tol = 1e-9;
    c.backend = be;
    Nmpc nmpc(TrbParams::tron1(), c);
    InstanceSetup s;
    fill(Instance::TrboPush, nmpc, s);
    const NmpcSolution& sol = nmpc.solve(s.x0, s.ref, s.schedule);
    ASSERT_EQ(sol.status, NmpcStatus::Solved);
    const TrbParams P = TrbParams::tron1();
    const double mo = P.object_mass_kg, muo = c.limits.mu_object_ground, g = P.gravity_mps2;
    const int so = trbo1d::kObjectPos, sdot = trbo1d::kVel + trbo1d::kObjectPos;
    int n_slip = 0;
    for (int k = 0; k < nmpc.horizon(); ++k) {
      const StageMode& m = s.schedule[k];
      double lz = 0.0, ly = 0.0;
      for (int i = 0; i < 2; ++i)
        if (m.wheel[i] == ContactMode::Object) {
          lz += sol.u[k][trb::grf(i) + 2];
          ly += sol.u[k][trb::grf(i) + 1];
        }
      const double N = lz + mo * g, fo = sol.u[k][trbo1d::kObjectFriction];
      const double v_next = sol.x[k + 1][sdot];  // the object's velocity over the stage
      EXPECT_GE(N, 0.0);
      // object dynamics from the raw trajectory: m_o (v+ - v) / dt = f_o - lambda_r,y
      EXPECT_NEAR(mo * (v_next - sol.x[k][sdot]) / c.dt, fo - ly, 1e-6);
      if (m.object == ObjectMode::Stick) {
        EXPECT_NEAR(v_next, 0.0, 1e-6) << "stick stage " << k;
        EXPECT_LE(std::abs(fo), muo * N + 1e-6) << "stick stage " << k;
      } else {
        ++n_slip;
        const double d = m.slide_direction;
        EXPECT_NEAR(fo, -d * muo * N, 1e-6) << "slip stage " << k;
        EXPECT_GE(d * v_next, -1e-6) << "slip stage " << k;
      }
    }
    EXPECT_GT(n_slip, 10);
    // the object slid to the right (d = -1)
    EXPECT_LT(sol.x.back()[so] - s.x0[so], -0.01);
    checkContactForces(nmpc, sol, s.schedule);
  }
}

TEST(NmpcDare, ResidualAndStabilisingAtStance) {
  for (auto model : {NmpcModel::Trb, NmpcModel::Trbo1d}) {
    NmpcConfig c;
    c.model = model;
    Nmpc nmpc(TrbParams::tron1(), c);
    const NmpcTerminalWeight& t = nmpc.terminalWeight();
    ASSERT_TRUE(t.dare.converged);
    // residual recomputed here: P = A'PA + Q - (A'PB + M)(R + B'PB)^-1 (B'PA + M')
    const Eigen::MatrixXd& P = t.P;
    const Eigen::MatrixXd Sg = t.R + t.B.transpose() * P * t.B;
    const Eigen::MatrixXd T = t.A.transpose() * P * t.B + t.M;
    const Eigen::MatrixXd res =
        t.A.transpose() * P * t.A + t.Q - T * Sg.llt().solve(T.transpose()) - P;
    const double rel = res.cwiseAbs().maxCoeff() / std::max(1.0, P.cwiseAbs().maxCoeff());
    std::printf("model %d: DARE %d iterations, relative residual %.2e, max|P| %.3g\n",
                static_cast<int>(model), t.dare.iterations, rel, P.cwiseAbs().maxCoeff());
    EXPECT_LE(rel, 1e-8);
    EXPECT_LE((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P);
    EXPECT_GE(es.eigenvalues().minCoeff(), -1e-9 * es.eigenvalues().maxCoeff());
    // stabilising: the closed loop A - B K is Schur stable
    const Eigen::MatrixXd K = Sg.llt().solve(T.transpose());
    const Eigen::VectorXcd ev = (t.A - t.B * K).eigenvalues();
    EXPECT_LT(ev.cwiseAbs().maxCoeff(), 1.0);
    EXPECT_EQ(t.S.rows(), nmpc.nx());
    EXPECT_LE((nmpc.terminalWeight().S - c.terminal_scale * P).norm(), 1e-12);
    // the nominal input is an equilibrium of the stance
    Eigen::VectorXd xn(nmpc.nx());
    Eigen::MatrixXd A(nmpc.nx(), nmpc.nx()), B(nmpc.nx(), nmpc.nu());
    NmpcTestAccess::stageModel(nmpc).dynamics(0, t.x_nominal, t.u_nominal, xn, A, B, false);
    EXPECT_LE((xn - t.x_nominal).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

// The exact Lagrangian Hessian (default) and Gauss-Newton reach the same optimum; the exact one
// converges quadratically, so it needs fewer iterations, cold and along a warm-started episode.
TEST(NmpcHessian, ExactAndGaussNewtonSameOptimumExactFewerIterations) {
  for (Instance inst : {Instance::StanceForward, Instance::LateralStep, Instance::TrboPush}) {
    NmpcConfig c = baseConfig(inst);
    c.tol = 1e-8;
    c.max_iterations = 200;
    Nmpc exact(TrbParams::tron1(), c);
    c.riccati.exact_hessian = false;
    Nmpc gn(TrbParams::tron1(), c);
    InstanceSetup s;
    fill(inst, exact, s);
    int it_exact = 0, it_gn = 0;
    for (int step = 0; step < 4; ++step) {
      const NmpcSolution& a = exact.solve(s.x0, s.ref, s.schedule);
      const NmpcSolution& b = gn.solve(s.x0, s.ref, s.schedule);
      ASSERT_EQ(a.status, NmpcStatus::Solved) << name(inst) << " step " << step;
      ASSERT_EQ(b.status, NmpcStatus::Solved) << name(inst) << " step " << step;
      EXPECT_LE(relativeDifference(a.x, a.u, b.x, b.u), 1e-5) << name(inst);
      it_exact += a.stats.iterations;
      it_gn += b.stats.iterations;
      advanceShifted(a, 0.01, s);
    }
    std::printf("%s: iterations over 4 MPC steps: exact Hessian %d, Gauss-Newton %d\n", name(inst),
                it_exact, it_gn);
    EXPECT_LT(it_exact, it_gn) << name(inst);
  }
}
