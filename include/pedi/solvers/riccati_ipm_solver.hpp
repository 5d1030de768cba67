#pragma once
// The structure-exploiting OCP solver: Ipopt's primal-dual interior-point algorithm (slacks,
// fraction-to-boundary, monotone barrier update, filter line search, inertia correction) with
// its Newton steps from a generalized Riccati recursion (as in Fatrop) that eliminates the stage
// equality constraints inside the recursion. Hessian: exact (cost + the stage model's
// constraint curvature, CommonSolverOptions::exact_hessian) when the model provides it, else
// Gauss-Newton (the cost's). Products with [B A] follow the model's dynamics sparsity. Cost per
// iteration is linear in N.
//
// All memory is allocated in the constructor; solve(), prepare(), feedback() and shift() do not
// allocate and never throw. See docs/ocp_solver.md.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "pedi/ocp/ocp_problem.hpp"
#include "pedi/solvers/ocp_solver.hpp"

namespace pedi::ocp {

struct RiccatiIpmOptions : CommonSolverOptions {
  /// Monotone: Ipopt's Fiacco-McCormick rule (default). Adaptive: LOQO centrality rule each
  /// iteration, falling back to Monotone after the first line-search failure.
  enum class Barrier { Monotone, Adaptive };
  Barrier barrier = Barrier::Monotone;
  double mu_min = 1e-11;          ///< smallest barrier parameter
  double kappa_mu = 0.2;          ///< monotone barrier decrease factor
  double theta_mu = 1.5;          ///< superlinear barrier decrease exponent
  double kappa_eps = 10.0;        ///< barrier subproblem tolerance factor
  double tau_min = 0.99;          ///< fraction-to-boundary
  double slack_push = 1e-2;       ///< cold start: s >= slack_push * max(1, |g|)
  double slack_push_warm = 1e-6;  ///< warm start push (s >= push max(1, |g|))
  double mu_rti = 1e-3;           ///< barrier parameter of the real-time iteration
  /// Warm start (with duals): the initial barrier is the mean complementarity s'z/n of the
  /// warm iterate, clipped to [max(mu_min, tol/10), mu_init_warm].
  bool warm_barrier_from_complementarity = true;
  bool rti_exact_hessian = false;  ///< prepare(): exact Hessian (else Gauss-Newton, convex)
  /// Chord (simplified Newton) step: right after a full Newton step, when the KKT error is at
  /// most chord_tol_factor * tol, the next step reuses that step's factorisation with the new
  /// residuals (no Hessian, no matrix recursion: matrix-vector products per stage). Near a
  /// solution it contracts about as much as a Newton step; one the line search does not accept
  /// at its first trial is dropped for a full Newton step. 0 disables.
  double chord_tol_factor = 100.0;
  /// The first Newton step after shift() / shiftCurvature() reuses the shifted curvature of the
  /// last solve (no StageModel::constraintHessian calls at stages < N-1).
  bool reuse_shifted_curvature = true;
  /// Products with [B A] use StageModel::dynamicsSparsity() (read once, at construction) when
  /// its density is below this; 0 disables (always dense).
  double sparse_dynamics_density = 0.5;
  double bound_relax =
      1e-8;                  ///< inequalities relaxed to g <= bound_relax*max(1,|bound|) (as Ipopt)
  double pivot_tol = 1e-10;  ///< rank decision in the constraint elimination (relative)
  /// 2: one helper thread (started at construction) evaluates half of the stages and
  /// condenses stage k-1, k-2, ... (curvature included) while the recursion works on stage k.
  /// Used only when StageModel::maxConcurrentStages() >= 2; read at construction. Same
  /// iterates as 1, up to rounding.
  int num_threads = 1;
  int max_line_search_failures = 4;  ///< consecutive failures before giving up
  int print_level = 0;               ///< > 0: one line per iteration on stdout (not real-time)

  /// CommonSolverOptions::check(), a valid barrier enumerator, mu_min, kappa_eps, slack pushes,
  /// mu_rti finite and > 0; kappa_mu, tau_min, pivot_tol in (0, 1); theta_mu in (1, 2];
  /// chord_tol_factor, sparse_dynamics_density, bound_relax finite and >= 0 (bound_relax < 1);
  /// num_threads >= 1, max_line_search_failures >= 1, print_level >= 0.
  OptionCheck check() const;
};

class RiccatiIpmSolver final : public OcpSolver {
 public:
  using Options = RiccatiIpmOptions;
  RiccatiIpmSolver(OcpProblem& problem, const Options& options = {});
  ~RiccatiIpmSolver() override;
  RiccatiIpmSolver(const RiccatiIpmSolver&) = delete;
  RiccatiIpmSolver& operator=(const RiccatiIpmSolver&) = delete;

  SolverStatus solve() override;
  void reset() override;
  void setInitialGuess(const OcpSolution& guess) override;
  /// Also shiftCurvature().
  void shift() override;
  /// Declares the guess set by the last setInitialGuess() to be the last solution moved one
  /// stage forward (stage k of the guess = stage k+1 of the solution, as shift() moves it): the
  /// first Newton step of the next solve() then uses, at stage k < N-1, the constraint curvature
  /// that the last solve's last factorisation evaluated at stage k+1 (kept where that stage's
  /// cost Hessian was diagonal, and not passed on where it was itself reused), instead of
  /// evaluating it (options().reuse_shifted_curvature). The
  /// later steps evaluate it at their own iterate, so the optimum does not change; the reused
  /// curvature differs from the exact one by about the last solve's last step. Cleared by
  /// setInitialGuess(), prepare() and a cold start (reset()).
  void shiftCurvature();
  /// shiftCurvature().
  void markGuessShifted() override { shiftCurvature(); }
  const OcpSolution& solution() const override;
  const SolverStats& stats() const override;
  SolverStatus status() const override;
  OcpProblem& problem() override;
  const char* name() const override { return "riccati_ipm"; }

  Options& options();

  /// Real-time iteration, part 1: linearise the problem at the current guess (after shift()),
  /// build the barrier-condensed Newton system with mu = options().mu_rti and run the backward
  /// Riccati recursion. Everything that does not depend on the measured state.
  SolverStatus prepare() override;
  /// Real-time iteration, part 2: one Newton step given the measured state x0 (forward pass and
  /// update only). Requires a successful prepare(). solution().u[0] is the input to apply.
  SolverStatus feedback(const Eigen::Ref<const Eigen::VectorXd>& x0) override;
  bool supportsRealTimeIteration() const override { return true; }

 private:
  friend struct RiccatiIpmTesting;  // test hooks (src/solvers/riccati/testing.hpp)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedi::ocp
