// Bitwise regression guard of the Riccati IPM: fixed solves (cold, shifted warm starts, real-time
// iterations; one and two threads) on the NMPC instances and on the OCP test problems, every
// double of every solution and the iteration statistics hashed (FNV-1a over the bit patterns)
// and compared with recorded values. A change that keeps the arithmetic (a refactoring) must keep
// them; a change meant to move the iterates re-records them: run this test with
// PEDI_RECORD_BITWISE=1 and paste the printed rows into kRecorded.
//
// How they were recorded: the GCC column from the single-file solver (before it was split into
// src/solvers/riccati/), the Clang column from the same solver with only its 4 x 4 transpose
// made portable (data movement, no arithmetic); both Release builds (-O3, no -march), Debian 12
// (GCC 12.2, Clang 14, Eigen 3.4.0, glibc 2.36) on an AMD EPYC with AVX2 and FMA.
//
// The bits depend on the compiler and the CPU, not only on the code: GCC runs the x86-64-v3
// clones of the hot kernels on a CPU with AVX2 and FMA (and contracts their multiply-adds),
// glibc picks FMA variants of exp/log/sin, and Clang builds no clones. So the table keeps one
// column per compiler, valid for an optimised build without -march on an x86-64 CPU with AVX2
// and FMA; elsewhere (another compiler, no FMA, -march=native, sanitizers, -O0) the comparison
// with the table is skipped with the reason, and only the platform-independent check runs: one
// and two threads give bitwise the same results.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "nmpc/nmpc_instances.hpp"
#include "ocp/ocp_test_problems.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

using namespace pedi;
using namespace pedi::nmpc_test;

namespace {

struct Hasher {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bits(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  }
  void add(int v) { bits(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void add(double d) {
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    bits(b);
  }
  void add(const Eigen::VectorXd& v) {
    add(static_cast<int>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) add(v[i]);
  }
  void add(const std::vector<Eigen::VectorXd>& vs) {
    add(static_cast<int>(vs.size()));
    for (const auto& v : vs) add(v);
  }
  void add(const NmpcSolution& s) {
    add(static_cast<int>(s.status));
    add(s.fallback ? 1 : 0);
    add(s.u0);
    add(s.x);
    add(s.u);
    const NmpcStats& t = s.stats;
    add(t.iterations);
    add(t.chord_steps);
    add(t.curvature_evaluations);
    add(static_cast<int>(t.solver_status));
    add(t.primal_residual);
    add(t.dual_residual);
    add(t.complementarity);
    add(t.objective);
  }
  void add(const ocp::OcpSolver& solver) {
    const ocp::OcpSolution& s = solver.solution();
    add(static_cast<int>(solver.status()));
    for (const auto* v :
         {&s.x, &s.u, &s.lam, &s.mu, &s.z, &s.z_u_lb, &s.z_u_ub, &s.z_x_lb, &s.z_x_ub})
      add(*v);
    const ocp::SolverStats& t = solver.stats();
    add(t.iterations);
    add(t.regularisations);
    add(t.chord_steps);
    add(t.curvature_evaluations);
    add(t.primal_residual);
    add(t.dual_residual);
    add(t.complementarity);
    add(t.objective);
    add(t.barrier);
  }
};

// The table's column for this build and CPU, or -1 with the reason.
int platformColumn(std::string& why) {
#if !defined(__x86_64__)
  why = "not x86-64";
  return -1;
#else
#if defined(__AVX2__) || defined(__FMA__)
  why = "built with -march / AVX2 (the table is for builds without -march)";
  return -1;
#endif
#if !defined(__OPTIMIZE__) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  why = "not an optimised plain build";
  return -1;
#endif
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
    why = "CPU without AVX2 and FMA";
    return -1;
  }
#if defined(__clang__) && __clang_major__ == 14
  return 1;
#elif defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
  return 0;
#else
  why = "no values recorded for this compiler";
  return -1;
#endif
#endif
}

struct Recorded {
  const char* name;
  std::uint64_t value[2];  // GCC 12, Clang 14 (0: not recorded)
};
// clang-format off
constexpr Recorded kRecorded[] = {
    {"stance_forward/cold", {0x9de94ccde111264bull, 0x96827cc327904febull}},
    {"stance_forward/warm", {0xaad8209f2f7a410bull, 0xc7165833282dc2ebull}},
    {"stance_forward/rti", {0xb872c37820b4df4dull, 0x99e62ac5ef62725dull}},
    {"spin/cold", {0x760372325e11cba8ull, 0xc080f6cff6d5496eull}},
    {"spin/warm", {0x9e027a407d16c009ull, 0x3529a0fb5b663420ull}},
    {"spin/rti", {0xb30a88c1a3d759e7ull, 0x56d164e2fe499f96ull}},
    {"lateral_step/cold", {0x1695e305f326df5aull, 0x66475405a51d576full}},
    {"lateral_step/warm", {0x21ca14ea4524950eull, 0x9ab17c30b66a002eull}},
    {"lateral_step/rti", {0x6d696f54d2d621d9ull, 0x3a281b613ed62fb1ull}},
    {"trbo_push/cold", {0x5036916af7cff291ull, 0x583d2e479fc15474ull}},
    {"trbo_push/warm", {0x6d12c6e38a34e984ull, 0xa0b667c9d187e487ull}},
    {"trbo_push/rti", {0x2dbb3269ea131304ull, 0xfccbaaea860c807cull}},
    {"lateral_step+gauss_newton/cold", {0x647b95e29de2f0f9ull, 0x7be328cb5879ee5bull}},
    {"lateral_step+gauss_newton/warm", {0x20bf207db1bfb95dull, 0x5c21e5628b8affb8ull}},
    {"lateral_step+gauss_newton/rti", {0x8206129b03320a5full, 0x59875884ae7077d3ull}},
    {"lateral_step+rti_exact+no_chord+no_reuse/cold", {0x15ca03d68a286867ull, 0xa7d5f405cb9da789ull}},
    {"lateral_step+rti_exact+no_chord+no_reuse/warm", {0xf42bd1377c95164aull, 0xea71208292995ef3ull}},
    {"lateral_step+rti_exact+no_chord+no_reuse/rti", {0xd5a28d07eefdaefbull, 0xddad46b198e7a0aaull}},
    {"trbo_push+dense_dynamics+adaptive/cold", {0x42557e2dfe627cbaull, 0x0152cec5913a773full}},
    {"trbo_push+dense_dynamics+adaptive/warm", {0x88f3429d3719a501ull, 0x8ad23873c54a7723ull}},
    {"trbo_push+dense_dynamics+adaptive/rti", {0xc0383762aaf77a6cull, 0x79d4b17cd430e6e8ull}},
    {"mass_chain/exact", {0xbd21dbae7594c89cull, 0x7fe122b73dfc10f8ull}},
    {"mass_chain/no_chord", {0xdee8ce2b1e3e717cull, 0x04202f1dd2d9e4a3ull}},
    {"mass_chain/cross_weight", {0x94abf2eb59076eabull, 0x547464d6a9f39425ull}},
    {"mass_chain/adaptive", {0x2886cf04eae54155ull, 0xd6409ed3d7ea07beull}},
    {"wheeled/monotone", {0xf5b237dddb144203ull, 0x0efed45a53b72086ull}},
    {"wheeled/adaptive", {0x380b19b73b679d43ull, 0x1e5054e662a62ad2ull}},
};
// clang-format on

class Checker {
 public:
  Checker() : column_(platformColumn(why_)), record_(std::getenv("PEDI_RECORD_BITWISE")) {}
  ~Checker() {
    if (record_) std::printf("%s", rows_.c_str());
  }
  // Checks one case's hash against the table (and prints the table's row when recording).
  void check(const std::string& name, std::uint64_t h) {
    char row[160];
    std::snprintf(row, sizeof row, "    {\"%s\", {0x%016llxull, 0x%016llxull}},\n", name.c_str(),
                  column_ == 0 ? static_cast<unsigned long long>(h) : 0ull,
                  column_ == 1 ? static_cast<unsigned long long>(h) : 0ull);
    rows_ += row;
    if (column_ < 0) return;
    for (const Recorded& r : kRecorded)
      if (name == r.name) {
        if (r.value[column_] == 0) return;  // not recorded for this compiler
        EXPECT_EQ(h, r.value[column_]) << name << ": got 0x" << std::hex << h;
        return;
      }
    ADD_FAILURE() << name << ": no recorded value";
  }
  bool compares() const { return column_ >= 0; }
  const std::string& why() const { return why_; }

 private:
  std::string why_;
  int column_;
  bool record_;
  std::string rows_;
};

// One NMPC instance through a fixed closed loop: the cold solve, 4 shifted warm solves, 3
// real-time iterations; a hash of each phase.
std::vector<std::uint64_t> nmpcLoop(Instance inst, int threads,
                                    const ocp::RiccatiIpmOptions& o = {}) {
  NmpcConfig c = baseConfig(inst);
  c.riccati = o;
  c.riccati.num_threads = threads;
  Nmpc n(TrbParams::tron1(), c);
  InstanceSetup s;
  fill(inst, n, s);
  Hasher cold, warm, rti;
  cold.add(n.solve(s.x0, s.ref, s.schedule));
  for (int step = 0; step < 4; ++step) {
    advanceShifted(n.solution(), 0.01, s);
    warm.add(n.solve(s.x0, s.ref, s.schedule));
  }
  for (int step = 0; step < 3; ++step) {
    advanceShifted(n.solution(), 0.01, s);
    rti.add(static_cast<int>(n.prepare(s.ref, s.schedule)));
    rti.add(n.feedback(s.x0));
  }
  return {cold.h, warm.h, rti.h};
}

// The mass chain (contact schedule moving one stage per solve): cold, 3 shifted warm solves from
// a pushed x_1, 3 real-time iterations.
std::uint64_t massChainLoop(const ocp::RiccatiIpmOptions& o, bool cross_weight) {
  using ocp::testing::MassChainModel;
  ocp::OcpProblem p = MassChainModel::makeProblem(25);
  if (cross_weight)  // a non-diagonal cost Hessian at the even stages
    for (int k = 0; k < p.N(); k += 2) p.cost[k].M(0, 0) = 0.05;
  ocp::RiccatiIpmSolver s(p, o);
  auto& model = static_cast<MassChainModel&>(p.model());
  Hasher h;
  h.add(static_cast<int>(s.solve()));
  h.add(s);
  for (int step = 0; step < 3; ++step) {
    Eigen::VectorXd x1 = s.solution().x[1];
    x1.segment(14, 14).array() += 0.02;
    p.x0 = x1;
    ++model.phase;
    s.shift();
    h.add(static_cast<int>(s.solve()));
    h.add(s);
  }
  for (int step = 0; step < 3; ++step) {
    Eigen::VectorXd x1 = s.solution().x[1];
    x1.segment(14, 14).array() += 0.01;
    ++model.phase;
    s.shift();
    h.add(static_cast<int>(s.prepare()));
    h.add(static_cast<int>(s.feedback(x1)));
    h.add(s);
  }
  return h.h;
}

// The wheeled problem (a cold start that backtracks): one cold solve.
std::uint64_t wheeledCold(const ocp::RiccatiIpmOptions& o) {
  ocp::OcpProblem p = ocp::testing::WheeledPlanarModel::makeProblem(30);
  ocp::RiccatiIpmSolver s(p, o);
  Hasher h;
  h.add(static_cast<int>(s.solve()));
  h.add(s);
  return h.h;
}

}  // namespace

TEST(RiccatiBitwise, NmpcInstancesMatchTheRecordedIterates) {
  Checker check;
  if (!check.compares()) std::printf("recorded values not compared: %s\n", check.why().c_str());
  auto run = [&](Instance inst, const std::string& variant, const ocp::RiccatiIpmOptions& o) {
    const std::vector<std::uint64_t> one = nmpcLoop(inst, 1, o), two = nmpcLoop(inst, 2, o);
    const char* phase[] = {"cold", "warm", "rti"};
    for (int i = 0; i < 3; ++i) {
      const std::string n = std::string(name(inst)) + variant + "/" + phase[i];
      EXPECT_EQ(one[i], two[i]) << n << ": two threads differ from one";
      check.check(n, one[i]);
    }
  };
  for (Instance inst : kAllInstances) run(inst, "", NmpcConfig{}.riccati);
  // the other paths of the solver, on one instance
  ocp::RiccatiIpmOptions o = NmpcConfig{}.riccati;
  o.exact_hessian = false;
  run(Instance::LateralStep, "+gauss_newton", o);
  o = NmpcConfig{}.riccati;
  o.rti_exact_hessian = true;
  o.chord_tol_factor = 0.0;
  o.reuse_shifted_curvature = false;
  run(Instance::LateralStep, "+rti_exact+no_chord+no_reuse", o);
  o = NmpcConfig{}.riccati;
  o.sparse_dynamics_density = 0.0;
  o.barrier = ocp::RiccatiIpmOptions::Barrier::Adaptive;
  run(Instance::TrboPush, "+dense_dynamics+adaptive", o);
}

TEST(RiccatiBitwise, OcpProblemsMatchTheRecordedIterates) {
  Checker check;
  if (!check.compares()) std::printf("recorded values not compared: %s\n", check.why().c_str());
  // (these models have no constraint curvature: Gauss-Newton only)
  ocp::RiccatiIpmOptions exact;
  ocp::RiccatiIpmOptions no_chord;
  no_chord.chord_tol_factor = 0.0;
  no_chord.reuse_shifted_curvature = false;
  ocp::RiccatiIpmOptions adaptive;
  adaptive.barrier = ocp::RiccatiIpmOptions::Barrier::Adaptive;
  check.check("mass_chain/exact", massChainLoop(exact, false));
  check.check("mass_chain/no_chord", massChainLoop(no_chord, false));
  check.check("mass_chain/cross_weight", massChainLoop(exact, true));
  check.check("mass_chain/adaptive", massChainLoop(adaptive, false));
  check.check("wheeled/monotone", wheeledCold(exact));
  check.check("wheeled/adaptive", wheeledCold(adaptive));
}
