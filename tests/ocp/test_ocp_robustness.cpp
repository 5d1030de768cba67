// Warm start, real-time iteration, limits and bad input for the Riccati IPM (and Ipopt where it
// applies): statuses, never a crash or an exception.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "ocp/ocp_test_problems.hpp"
#include "ocp/ocp_test_utils.hpp"
#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

using namespace pedi::ocp;
using namespace pedi::ocp::testing;

namespace {
const double kNan = std::numeric_limits<double>::quiet_NaN();

// Next MPC step of the mass chain: measured state = predicted x_1 plus a disturbance, the
// contact schedule advanced by one stage.
void advanceChain(OcpProblem& p, const OcpSolution& s, double disturbance) {
  p.x0 = s.x[1];
  p.x0.segment(14, 14).array() += disturbance;
  static_cast<MassChainModel&>(p.model()).phase += 1;
}
}  // namespace

TEST(OcpWarmStart, ShiftedWarmStartNeedsFewerIterations) {
  OcpProblem p = MassChainModel::makeProblem(25);
  RiccatiIpmSolver s(p);
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  advanceChain(p, s.solution(), 0.02);
  // cold reference on the new problem
  RiccatiIpmSolver cold(p);
  ASSERT_EQ(cold.solve(), SolverStatus::Solved);
  s.shift();
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  std::printf("cold %d iterations, warm %d iterations\n", cold.stats().iterations,
              s.stats().iterations);
  EXPECT_LT(s.stats().iterations, cold.stats().iterations);
  EXPECT_LE(relativeDifference(s.solution(), cold.solution()), 1e-6);
}

TEST(OcpWarmStart, SetInitialGuessFromIpoptSolution) {
  OcpProblem p = WheeledPlanarModel::makeProblem(30);
  IpoptOcpSolver ip(p);
  ASSERT_EQ(ip.solve(), SolverStatus::Solved);
  RiccatiIpmSolver cold(p);
  ASSERT_EQ(cold.solve(), SolverStatus::Solved);
  RiccatiIpmSolver s(p);
  s.setInitialGuess(ip.solution());
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  EXPECT_LT(s.stats().iterations, cold.stats().iterations);
  EXPECT_LE(relativeDifference(s.solution(), ip.solution()), 1e-5);
}

// shift() on a problem whose last and terminal stages have different inequality sets (4 vs 2
// rows, bounds on u only before N): stage N-1 must not get the terminal stage's multipliers.
// The shifted point starts with complementarity of the order of the barrier parameter, and the
// warm solve reaches the cold optimum. Ipopt: stage N-1's duals are reset, the rest moved.
TEST(OcpWarmStart, ShiftReinitialisesDualsWhereStagesDiffer) {
  const int N = 30;
  OcpProblem p = WheeledPlanarModel::makeProblem(N, 1.0, true);
  RiccatiIpmSolver s(p);
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  IpoptOcpSolver ip(p);
  ASSERT_EQ(ip.solve(), SolverStatus::Solved);
  const OcpSolution before = ip.solution();
  p.x0 = s.solution().x[1];
  RiccatiIpmSolver cold(p);
  ASSERT_EQ(cold.solve(), SolverStatus::Solved);
  s.shift();
  s.options().max_iterations = 0;  // evaluate the shifted initial point only
  s.solve();
  const double c_init = s.stats().complementarity;
  s.options().max_iterations = 100;
  ASSERT_EQ(s.solve(), SolverStatus::Solved);
  std::printf("shifted start: complementarity %.3e (mu_init_warm %.1e), warm %d vs cold %d its\n",
              c_init, s.options().mu_init_warm, s.stats().iterations, cold.stats().iterations);
  EXPECT_LE(c_init, 10.0 * s.options().mu_init_warm);
  EXPECT_LE(relativeDifference(s.solution(), cold.solution()), 1e-6);

  ip.shift();
  const OcpSolution& g = ip.solution();
  EXPECT_EQ(g.z[N - 1].lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(g.z_u_lb[N - 1].lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(g.z_u_ub[N - 1].lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(g.z_x_lb[N - 1].lpNorm<Eigen::Infinity>(), 0.0);
  for (int k = 0; k + 1 < N; ++k) {
    EXPECT_EQ((g.z[k] - before.z[k + 1]).lpNorm<Eigen::Infinity>(), 0.0) << k;
    EXPECT_EQ((g.z_u_lb[k] - before.z_u_lb[k + 1]).lpNorm<Eigen::Infinity>(), 0.0) << k;
  }
  ASSERT_EQ(ip.solve(), SolverStatus::Solved);
  EXPECT_LE(relativeDifference(ip.solution(), cold.solution()), 1e-5);
}

// Closed loop on the wheeled model: RTI (shift, prepare, feedback) versus a fully converged
// MPC at every step. The RTI trajectory tracks the fully solved one.
TEST(OcpRti, RealTimeIterationTracksFullSolve) {
  const int N = 30, steps = 40;
  OcpProblem p_full = WheeledPlanarModel::makeProblem(N, 1.0, true);
  OcpProblem p_rti = WheeledPlanarModel::makeProblem(N, 1.0, true);
  WheeledPlanarModel plant(N);
  RiccatiIpmSolver full(p_full);
  RiccatiIpmSolver rti(p_rti);
  if (std::getenv("PEDI_MU_RTI")) rti.options().mu_rti = std::atof(std::getenv("PEDI_MU_RTI"));
  ASSERT_EQ(full.solve(), SolverStatus::Solved);
  rti.setInitialGuess(full.solution());
  Eigen::VectorXd x_full = p_full.x0, x_rti = p_rti.x0, xn(10);
  Eigen::MatrixXd A(10, 10), B(10, 5);
  double max_dev = 0.0;
  for (int t = 0; t < steps; ++t) {
    // full solve
    p_full.x0 = x_full;
    ASSERT_EQ(full.solve(), SolverStatus::Solved) << "step " << t;
    const Eigen::VectorXd u_full = full.solution().u[0];
    full.shift();
    // RTI
    ASSERT_EQ(rti.prepare(), SolverStatus::Solved) << "step " << t;
    ASSERT_EQ(rti.feedback(x_rti), SolverStatus::Solved) << "step " << t;
    const Eigen::VectorXd u_rti = rti.solution().u[0];
    if (std::getenv("PEDI_OCP_VERBOSE"))
      std::printf("viol %.3e  ", maxViolation(p_rti, rti.solution()));
    rti.shift();
    // the plant stays in stance (k = 0 of the model's schedule)
    plant.dynamics(0, x_full, u_full, xn, A, B, false);
    x_full = xn;
    plant.dynamics(0, x_rti, u_rti, xn, A, B, false);
    x_rti = xn;
    // horizontal positions are not penalised (velocity tracking): compare the other states
    Eigen::VectorXd dev = x_rti - x_full;
    dev[0] = dev[3] = 0.0;
    max_dev = std::max(max_dev, dev.lpNorm<Eigen::Infinity>());
    if (std::getenv("PEDI_OCP_VERBOSE"))
      std::printf("t %d dev %.3e du %.3e vx %.3f %.3f\n", t, dev.lpNorm<Eigen::Infinity>(),
                  (u_rti - u_full).lpNorm<Eigen::Infinity>(), x_rti[5], x_full[5]);
  }
  std::printf("RTI vs full: max state deviation %.3e, vx %.3f vs %.3f\n", max_dev, x_rti[5],
              x_full[5]);
  EXPECT_LE(max_dev, 0.05);
  EXPECT_NEAR(x_rti[5], x_full[5], 0.02);
  EXPECT_GT(x_full[5], 0.5);  // it accelerates towards the 1 m/s reference
}

TEST(OcpRti, FeedbackRejectsBadState) {
  OcpProblem p = WheeledPlanarModel::makeProblem(20);
  RiccatiIpmSolver s(p);
  ASSERT_EQ(s.prepare(), SolverStatus::Solved);
  Eigen::VectorXd bad = p.x0;
  bad[2] = kNan;
  EXPECT_EQ(s.feedback(bad), SolverStatus::InvalidInput);
  EXPECT_EQ(s.feedback(Eigen::VectorXd::Zero(3)), SolverStatus::InvalidInput);
  EXPECT_EQ(s.feedback(p.x0), SolverStatus::Solved);  // still prepared
  EXPECT_TRUE(s.solution().u[0].allFinite());
  EXPECT_EQ(s.feedback(p.x0), SolverStatus::NumericalFailure);  // needs a new prepare()
}

TEST(OcpLimits, IterationAndTimeLimitsReturnBestIterate) {
  OcpProblem p = MassChainModel::makeProblem(25);
  RiccatiIpmSolver::Options o;
  o.max_iterations = 3;
  RiccatiIpmSolver s(p, o);
  EXPECT_EQ(s.solve(), SolverStatus::MaxIterations);
  EXPECT_EQ(s.stats().iterations, 3);
  for (const auto& x : s.solution().x) EXPECT_TRUE(x.allFinite());
  s.reset();
  s.options().max_iterations = 100;
  s.options().time_limit_s = 0.0;
  EXPECT_EQ(s.solve(), SolverStatus::TimeLimit);
  for (const auto& u : s.solution().u) EXPECT_TRUE(u.allFinite());
}

TEST(OcpInvalidInput, NanStateWrongSizesBadBounds) {
  for (int backend = 0; backend < 2; ++backend) {
    OcpProblem p = WheeledPlanarModel::makeProblem(20);
    auto s = makeOcpSolver(backend ? SolverBackend::Ipopt : SolverBackend::RiccatiIpm, p);
    const Eigen::VectorXd x0 = p.x0;
    p.x0[1] = kNan;
    EXPECT_EQ(s->solve(), SolverStatus::InvalidInput) << s->name();
    p.x0 = Eigen::VectorXd::Zero(4);
    EXPECT_EQ(s->solve(), SolverStatus::InvalidInput) << s->name();
    p.x0 = x0;
    p.cost[3].x_ref.resize(3);
    EXPECT_EQ(s->solve(), SolverStatus::InvalidInput) << s->name();
    p.cost[3].x_ref = x0;
    p.u_lb[2][0] = 5.0;
    p.u_ub[2][0] = 4.0;
    EXPECT_EQ(s->solve(), SolverStatus::InvalidInput) << s->name();
    p.u_ub[2][0] = 6.0;
    p.cost[4].Q(0, 0) = std::numeric_limits<double>::infinity();
    EXPECT_EQ(s->solve(), SolverStatus::InvalidInput) << s->name();
    p.cost[4].Q(0, 0) = 1.0;
    EXPECT_EQ(s->solve(), SolverStatus::Solved) << s->name();
  }
}

namespace {
// The wheeled model declared safe for concurrent stages (it keeps no scratch), so that a solver
// with num_threads = 2 starts its helper and checks the problem's stages on both threads.
class ConcurrentWheeled : public WheeledPlanarModel {
 public:
  using WheeledPlanarModel::WheeledPlanarModel;
  int maxConcurrentStages() const override { return 2; }
};

// WheeledPlanarModel::makeProblem(N)'s data (weights, references, bounds, x0) on a problem
// with another model of the same sizes.
OcpProblem wheeledProblemOn(std::shared_ptr<StageModel> model, int N) {
  const OcpProblem base = WheeledPlanarModel::makeProblem(N);
  OcpProblem p(N, std::move(model));
  p.cost = base.cost;
  p.u_lb = base.u_lb;
  p.u_ub = base.u_ub;
  p.x_lb = base.x_lb;
  p.x_ub = base.x_ub;
  p.x0 = base.x0;
  return p;
}
// A non-finite entry in one Jacobian (the function values stay finite) at one stage: of the
// dynamics (where = 0), of the equalities (1) or of the inequalities (2).
class PoisonedJacobian : public ConcurrentWheeled {
 public:
  PoisonedJacobian(int N, int where, double value)
      : ConcurrentWheeled(N), where_(where), value_(value) {}
  static constexpr int kStage = 7;
  bool dynamics(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef xn, MatRef A, MatRef B,
                bool jac) override {
    const bool ok = ConcurrentWheeled::dynamics(k, x, u, xn, A, B, jac);
    if (jac && k == kStage && where_ == 0) A(1, 2) = value_;
    return ok;
  }
  bool equalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef c, MatRef Cx, MatRef Cu,
                  bool jac) override {
    const bool ok = ConcurrentWheeled::equalities(k, x, u, c, Cx, Cu, jac);
    if (jac && k == kStage && where_ == 1 && Cu.rows() > 0) Cu(Cu.rows() - 1, 0) = value_;
    return ok;
  }
  bool inequalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef g, MatRef Gx,
                    MatRef Gu, bool jac) override {
    const bool ok = ConcurrentWheeled::inequalities(k, x, u, g, Gx, Gu, jac);
    if (jac && k == kStage && where_ == 2 && Gx.rows() > 0) Gx(Gx.rows() - 1, 1) = value_;
    return ok;
  }

 private:
  int where_;
  double value_;
};
}  // namespace

// A NaN or an infinity in a Jacobian is a NumericalFailure status with a finite solution, on one
// thread and on two, in a full solve and in a real-time iteration.
TEST(OcpInvalidInput, NonFiniteJacobianGivesStatus) {
  const int N = 20;
  for (int where = 0; where < 3; ++where)
    for (double value : {kNan, std::numeric_limits<double>::infinity()})
      for (int threads : {1, 2}) {
        OcpProblem p = wheeledProblemOn(std::make_shared<PoisonedJacobian>(N, where, value), N);
        ASSERT_GT(p.model().numEqualities(PoisonedJacobian::kStage), 0);
        ASSERT_GT(p.model().numInequalities(PoisonedJacobian::kStage), 0);
        RiccatiIpmOptions o;
        o.num_threads = threads;
        RiccatiIpmSolver s(p, o);
        const std::string what = "where " + std::to_string(where) + " value " +
                                 std::to_string(value) + " threads " + std::to_string(threads);
        EXPECT_EQ(s.solve(), SolverStatus::NumericalFailure) << what;
        for (const auto& x : s.solution().x) EXPECT_TRUE(x.allFinite()) << what;
        EXPECT_EQ(s.prepare(), SolverStatus::NumericalFailure) << what;
      }
}

// check() and its parts (checkSizes(), checkStage(k)) agree on every kind of bad data, and the
// two-thread solver, which uses the parts, rejects what the one-thread solver rejects.
TEST(OcpInvalidInput, TwoThreadsRejectTheSameInputs) {
  const int N = 20;
  OcpProblem p = wheeledProblemOn(std::make_shared<ConcurrentWheeled>(N), N);
  RiccatiIpmOptions o;
  o.num_threads = 2;
  RiccatiIpmSolver s2(p, o);
  RiccatiIpmSolver s1(p);
  auto parts = [&] {
    const ProblemCheck sizes = p.checkSizes();
    if (sizes != ProblemCheck::Ok) return sizes;
    for (int k = 0; k <= N; ++k) {
      const ProblemCheck r = p.checkStage(k);
      if (r != ProblemCheck::Ok) return r;
    }
    return ProblemCheck::Ok;
  };
  auto expectRejected = [&](const char* what) {
    EXPECT_NE(p.check(), ProblemCheck::Ok) << what;
    EXPECT_EQ(p.check(), parts()) << what;
    EXPECT_EQ(s1.solve(), SolverStatus::InvalidInput) << what;
    EXPECT_EQ(s2.solve(), SolverStatus::InvalidInput) << what;
    EXPECT_EQ(s2.prepare(), SolverStatus::InvalidInput) << what;
  };
  const Eigen::VectorXd x0 = p.x0;
  p.x0[1] = kNan;
  expectRejected("NaN x0");
  p.x0 = Eigen::VectorXd::Zero(4);
  expectRejected("x0 size");
  p.x0 = x0;
  p.cost[3].x_ref.resize(3);
  expectRejected("x_ref size");
  p.cost[3].x_ref = x0;
  p.u_lb[2][0] = 5.0;
  p.u_ub[2][0] = 4.0;
  expectRejected("bounds crossed at stage 2");
  p.u_ub[2][0] = 6.0;
  p.cost[4].Q(0, 0) = std::numeric_limits<double>::infinity();
  expectRejected("Inf weight at stage 4");
  p.cost[4].Q(0, 0) = 1.0;
  p.x_lb[N][2] = kNan;
  expectRejected("NaN bound at the terminal stage");
  p.x_lb[N][2] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(p.check(), ProblemCheck::Ok);
  EXPECT_EQ(s1.solve(), SolverStatus::Solved);
  EXPECT_EQ(s2.solve(), SolverStatus::Solved);
  // the same iterates on both (docs/ocp_solver.md, two threads)
  for (int k = 0; k <= N; ++k) EXPECT_EQ(s1.solution().x[k], s2.solution().x[k]) << k;
}

namespace {
// The wheeled model with an extra, contradictory inequality pair on one stage
// (fz <= 50 and fz >= 60), or a state-only equality at stage 0 that x0 violates.
class InfeasibleWheeled : public WheeledPlanarModel {
 public:
  int mode;
  InfeasibleWheeled(int N, int m) : WheeledPlanarModel(N), mode(m) {}
  int maxInequalities(int k) const override {
    return WheeledPlanarModel::maxInequalities(k) + (mode == 0 && k == 5 ? 2 : 0);
  }
  bool inequalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef g, MatRef Gx,
                    MatRef Gu, bool jac) override {
    const int n0 = WheeledPlanarModel::maxInequalities(k);
    WheeledPlanarModel::inequalities(k, x, u, g.head(n0), Gx.topRows(n0), Gu.topRows(n0), jac);
    if (mode == 0 && k == 5) {
      g[n0] = u[1] - 50.0;
      g[n0 + 1] = 60.0 - u[1];
      if (jac) {
        Gx.bottomRows(2).setZero();
        Gu.bottomRows(2).setZero();
        Gu(n0, 1) = 1.0;
        Gu(n0 + 1, 1) = -1.0;
      }
    }
    return true;
  }
  int maxEqualities(int k) const override {
    return WheeledPlanarModel::maxEqualities(k) + (mode == 1 && k == 0 ? 1 : 0);
  }
  bool equalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef c, MatRef Cx, MatRef Cu,
                  bool jac) override {
    const int n0 = WheeledPlanarModel::maxEqualities(k);
    WheeledPlanarModel::equalities(k, x, u, c.head(n0), Cx.topRows(n0), Cu.topRows(n0), jac);
    if (mode == 1 && k == 0) {
      c[n0] = x[1] - 0.8;  // torso height at stage 0 (x0 has 0.5)
      if (jac) {
        Cx.row(n0).setZero();
        Cu.row(n0).setZero();
        Cx(n0, 1) = 1.0;
      }
    }
    return true;
  }
};

OcpProblem infeasibleProblem(int mode) {
  return wheeledProblemOn(std::make_shared<InfeasibleWheeled>(20, mode), 20);
}
}  // namespace

TEST(OcpInfeasible, ContradictoryInequalitiesGiveStatus) {
  OcpProblem p = infeasibleProblem(0);
  RiccatiIpmSolver s(p);
  const SolverStatus st = s.solve();
  std::printf("riccati: %s after %d iterations\n", toString(st), s.stats().iterations);
  EXPECT_NE(st, SolverStatus::Solved);
  for (const auto& x : s.solution().x) EXPECT_TRUE(x.allFinite());
  IpoptOcpSolver ip(p);
  const SolverStatus si = ip.solve();
  std::printf("ipopt: %s\n", toString(si));
  EXPECT_NE(si, SolverStatus::Solved);
}

TEST(OcpInfeasible, StateEqualityViolatedByInitialStateGivesStatus) {
  OcpProblem p = infeasibleProblem(1);
  RiccatiIpmSolver s(p);
  const SolverStatus st = s.solve();
  std::printf("riccati: %s after %d iterations\n", toString(st), s.stats().iterations);
  EXPECT_EQ(st, SolverStatus::Infeasible);
  for (const auto& x : s.solution().x) EXPECT_TRUE(x.allFinite());
  IpoptOcpSolver ip(p);
  EXPECT_NE(ip.solve(), SolverStatus::Solved);
}

// Constraint counts may change between solves without reallocation.
TEST(OcpStageDims, ActiveEqualityCountsChangeBetweenSolves) {
  OcpProblem p = MassChainModel::makeProblem(20);
  RiccatiIpmSolver s(p);
  IpoptOcpSolver ip(p);
  for (int phase = 0; phase < 3; ++phase) {
    static_cast<MassChainModel&>(p.model()).phase = 3 * phase;
    ASSERT_EQ(s.solve(), SolverStatus::Solved) << phase;
    ASSERT_EQ(ip.solve(), SolverStatus::Solved) << phase;
    EXPECT_LE(relativeDifference(s.solution(), ip.solution()), 1e-5) << phase;
    EXPECT_LE(maxViolation(p, s.solution()), 1e-6);
  }
}

namespace {
// Linear double integrator without any constraint: the problem is a QP, so the first Newton
// step is the solution.
class DoubleIntegrator : public StageModel {
 public:
  DoubleIntegrator() : StageModel(2, 1) {}
  bool dynamics(int, const ConstVecRef& x, const ConstVecRef& u, VecRef xn, MatRef A, MatRef B,
                bool jac) override {
    const double dt = 0.1;
    xn[0] = x[0] + dt * x[1] + 0.5 * dt * dt * u[0];
    xn[1] = x[1] + dt * u[0];
    if (jac) {
      A << 1.0, dt, 0.0, 1.0;
      B << 0.5 * dt * dt, dt;
    }
    return true;
  }
};
}  // namespace

TEST(OcpEdgeCases, UnconstrainedLqSolvesInOneStepAnyHorizon) {
  for (int N : {1, 2, 30}) {
    OcpProblem p(N, std::make_shared<DoubleIntegrator>());
    p.setStageWeights(Eigen::Matrix2d::Identity(), Eigen::Matrix<double, 1, 1>::Constant(0.1));
    p.setTerminalWeight(10.0 * Eigen::Matrix2d::Identity());
    p.x0 << 1.0, -0.5;
    RiccatiIpmSolver s(p);
    ASSERT_EQ(s.solve(), SolverStatus::Solved) << N;
    EXPECT_LE(s.stats().iterations, 1) << N;
    IpoptOcpSolver ip(p);
    ASSERT_EQ(ip.solve(), SolverStatus::Solved) << N;
    EXPECT_LE(relativeDifference(s.solution(), ip.solution()), 1e-7) << N;
  }
}

// Options a solve cannot honour are refused with InvalidInput, not run (a tolerance of +inf
// used to give Solved after 0 iterations, NaN one the test never meets).
TEST(OcpInvalidInput, InvalidOptionsGiveInvalidInput) {
  const double inf = std::numeric_limits<double>::infinity();
  using Riccati = RiccatiIpmOptions;
  const std::pair<const char*, void (*)(Riccati&)> riccati_cases[] = {
      {"tol", [](Riccati& o) { o.tol = std::numeric_limits<double>::infinity(); }},
      {"tol", [](Riccati& o) { o.tol = kNan; }},
      {"tol", [](Riccati& o) { o.tol = 0.0; }},
      {"max_iterations", [](Riccati& o) { o.max_iterations = -1; }},
      {"time_limit_s", [](Riccati& o) { o.time_limit_s = kNan; }},
      {"mu_init", [](Riccati& o) { o.mu_init = -1.0; }},
      {"mu_init_warm", [](Riccati& o) { o.mu_init_warm = kNan; }},
      {"barrier", [](Riccati& o) { o.barrier = static_cast<Riccati::Barrier>(7); }},
      {"mu_min", [](Riccati& o) { o.mu_min = 0.0; }},
      {"kappa_mu", [](Riccati& o) { o.kappa_mu = 1.0; }},
      {"theta_mu", [](Riccati& o) { o.theta_mu = 1.0; }},
      {"kappa_eps", [](Riccati& o) { o.kappa_eps = kNan; }},
      {"tau_min", [](Riccati& o) { o.tau_min = 1.5; }},
      {"slack_push", [](Riccati& o) { o.slack_push = 0.0; }},
      {"slack_push_warm", [](Riccati& o) { o.slack_push_warm = -1.0; }},
      {"mu_rti", [](Riccati& o) { o.mu_rti = kNan; }},
      {"chord_tol_factor", [](Riccati& o) { o.chord_tol_factor = -1.0; }},
      {"sparse_dynamics_density", [](Riccati& o) { o.sparse_dynamics_density = kNan; }},
      {"bound_relax", [](Riccati& o) { o.bound_relax = 1.0; }},
      {"pivot_tol", [](Riccati& o) { o.pivot_tol = 0.0; }},
      {"num_threads", [](Riccati& o) { o.num_threads = 0; }},
      {"max_line_search_failures", [](Riccati& o) { o.max_line_search_failures = 0; }},
      {"print_level", [](Riccati& o) { o.print_level = -1; }},
  };
  for (const auto& [field, breakIt] : riccati_cases) {
    OcpProblem p = WheeledPlanarModel::makeProblem(10);
    Riccati o;
    breakIt(o);
    const OptionCheck c = o.check();
    ASSERT_FALSE(c.ok()) << field;
    EXPECT_STREQ(c.field, field);
    RiccatiIpmSolver s(p, Riccati{});
    s.options() = o;
    EXPECT_EQ(s.solve(), SolverStatus::InvalidInput) << field;
    EXPECT_EQ(s.prepare(), SolverStatus::InvalidInput) << field;
    s.options() = Riccati{};
    EXPECT_EQ(s.solve(), SolverStatus::Solved) << field << ": a valid solve afterwards";
  }
  using Ipopt = IpoptOcpOptions;
  const std::pair<const char*, void (*)(Ipopt&)> ipopt_cases[] = {
      {"tol", [](Ipopt& o) { o.tol = std::numeric_limits<double>::infinity(); }},
      {"print_level", [](Ipopt& o) { o.print_level = 13; }},
      {"linear_solver", [](Ipopt& o) { o.linear_solver.clear(); }},
      {"bound_relax_factor", [](Ipopt& o) { o.bound_relax_factor = kNan; }},
      {"warm_start_bound_push", [](Ipopt& o) { o.warm_start_bound_push = 0.0; }},
      {"warm_start_mult_bound_push", [](Ipopt& o) { o.warm_start_mult_bound_push = -1.0; }},
  };
  for (const auto& [field, breakIt] : ipopt_cases) {
    OcpProblem p = WheeledPlanarModel::makeProblem(10);
    Ipopt o;
    breakIt(o);
    ASSERT_FALSE(o.check().ok()) << field;
    EXPECT_STREQ(o.check().field, field);
    IpoptOcpSolver s(p, o);
    EXPECT_EQ(s.solve(), SolverStatus::InvalidInput) << field;
  }
  // +inf is a valid time limit (none), as is 0 (stop at once).
  RiccatiIpmOptions o;
  o.time_limit_s = inf;
  EXPECT_TRUE(o.check().ok());
  o.time_limit_s = 0.0;
  EXPECT_TRUE(o.check().ok());
}

// Solved means that the residuals the solver reports are within its tolerance.
TEST(OcpSolved, ReportedResidualsAreWithinTheTolerance) {
  for (int backend = 0; backend < 2; ++backend) {
    for (const double tol : {1e-4, 1e-8}) {
      OcpProblem p = WheeledPlanarModel::makeProblem(20);
      CommonSolverOptions o;
      o.tol = tol;
      auto s = makeOcpSolver(backend ? SolverBackend::Ipopt : SolverBackend::RiccatiIpm, p, o);
      ASSERT_EQ(s->solve(), SolverStatus::Solved) << s->name();
      EXPECT_LE(s->stats().primal_residual, tol) << s->name() << " tol " << tol;
      EXPECT_LE(s->stats().complementarity, tol) << s->name() << " tol " << tol;
    }
  }
}
