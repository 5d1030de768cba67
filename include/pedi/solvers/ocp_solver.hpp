#pragma once
// The interface every OCP solver back end implements (the structure-exploiting Riccati IPM and
// the Ipopt reference), and a factory that selects one by configuration.
#include <Eigen/Core>
#include <memory>

#include "pedi/ocp/ocp_problem.hpp"

namespace pedi::ocp {

enum class SolverStatus {
  Solved,            ///< converged to the tolerances
  MaxIterations,     ///< iteration limit hit; solution() holds the best iterate
  TimeLimit,         ///< wall-clock limit hit; solution() holds the best iterate
  Infeasible,        ///< constraints could not be satisfied (locally infeasible problem)
  NumericalFailure,  ///< evaluation failure / factorisation breakdown / line search failure
  InvalidInput,      ///< wrong sizes, NaN/Inf data, inconsistent bounds (nothing was changed)
  NotSupported       ///< the back end does not implement this call (nothing was changed)
};
const char* toString(SolverStatus s);

struct SolverStats {
  int iterations = 0;
  double primal_residual = 0.0;  ///< max-norm of all equality residuals and inequality violation
  double dual_residual = 0.0;    ///< max-norm of the Lagrangian gradient
  double complementarity = 0.0;  ///< max_i s_i z_i
  double objective = 0.0;
  double solve_time_s = 0.0;
  double barrier = 0.0;     ///< final barrier parameter (interior-point back ends)
  int regularisations = 0;  ///< inertia corrections done (Riccati IPM)
  int chord_steps = 0;      ///< iterations that reused the previous factorisation (Riccati IPM)
  /// Stage evaluations of StageModel::constraintHessian (Riccati IPM; fewer than iterations x
  /// (N+1) when a chord step or the reused curvature of a shifted warm start saved some)
  int curvature_evaluations = 0;
  // Where solve_time_s went (Riccati IPM; as acados' time_lin / time_qp): the rest is the
  // line search's bookkeeping, residuals and setup.
  double model_time_s = 0.0;    ///< stage-model values and Jacobians (line-search trials too)
  double hessian_time_s = 0.0;  ///< constraint curvature (StageModel::constraintHessian)
  double newton_time_s = 0.0;   ///< condensation, backward recursion and forward pass
};

enum class SolverBackend { RiccatiIpm, Ipopt };

/// The first invalid field of a solver's options, or none (field == nullptr). Filled without
/// allocating, so that solve() can check its options and return InvalidInput.
struct OptionCheck {
  const char* field = nullptr;  ///< the member's name ("tol")
  const char* what = "";        ///< the rule it breaks ("must be finite and > 0")
  bool ok() const { return field == nullptr; }
};

/// Options shared by the back ends (each back end has its own extra options too).
struct CommonSolverOptions {
  int max_iterations = 100;
  double time_limit_s = 1e9;   ///< wall clock
  double tol = 1e-8;           ///< on primal, dual (scaled) and complementarity residuals
  double mu_init = 1e-1;       ///< initial barrier parameter for a cold start
  double mu_init_warm = 1e-5;  ///< initial barrier parameter when warm-started (an upper bound
                               ///< for the Riccati IPM, see warm_barrier_from_complementarity)
  /// Newton Hessian: the exact Lagrangian Hessian (cost + StageModel::constraintHessian) when
  /// the model provides it; false, or a model without it: Gauss-Newton (the cost's Hessian only,
  /// linear convergence of the multipliers).
  bool exact_hessian = true;

  /// max_iterations >= 0; tol, mu_init, mu_init_warm finite and > 0; time_limit_s >= 0 (+inf:
  /// no limit).
  OptionCheck check() const;
};

class OcpSolver {
 public:
  virtual ~OcpSolver() = default;
  /// Solves from the current initial guess (warm if setInitialGuess/shift/a previous solve
  /// provided one, else cold). Uses problem().x0. Never throws.
  virtual SolverStatus solve() = 0;
  /// Cold start on the next solve: x_k = x0, u_k = u_ref_k, multipliers reset.
  virtual void reset() = 0;
  /// Primal (and, where sizes match, dual) warm start from a trajectory.
  virtual void setInitialGuess(const OcpSolution& guess) = 0;
  /// Shifts the stored primal-dual solution one stage forward (last stage repeated), for MPC.
  virtual void shift() = 0;
  virtual const OcpSolution& solution() const = 0;
  /// Tells the back end that the guess set by the last setInitialGuess() is the last solution
  /// moved one stage forward (as shift() moves it), so that what it kept of the last solve may
  /// be reused in the next one. Default: nothing.
  virtual void markGuessShifted() {}

  /// Whether prepare() and feedback() are implemented (a real-time iteration, as acados' RTI).
  virtual bool supportsRealTimeIteration() const = 0;
  /// Real-time iteration, part 1, before the state is measured: linearise at the current guess
  /// (after shift()) and factorise. SolverStatus::NotSupported where
  /// supportsRealTimeIteration() is false.
  virtual SolverStatus prepare() = 0;
  /// Real-time iteration, part 2: one Newton step from the measured state x0. Requires a
  /// successful prepare(); solution().u[0] is then the input to apply. NotSupported as
  /// prepare().
  virtual SolverStatus feedback(const Eigen::Ref<const Eigen::VectorXd>& x0) = 0;

  virtual const SolverStats& stats() const = 0;
  virtual SolverStatus status() const = 0;
  virtual OcpProblem& problem() = 0;
  virtual const char* name() const = 0;
};

/// Creates a back end for `problem` (which must outlive the solver).
std::unique_ptr<OcpSolver> makeOcpSolver(SolverBackend backend, OcpProblem& problem,
                                         const CommonSolverOptions& options = {});

}  // namespace pedi::ocp
