#pragma once
// The TRB / TRBO-1D NMPC of paper Sec. V-B on the stage-wise OCP layer (docs/nmpc.md).
//
//   pedi::Nmpc nmpc(pedi::TrbParams::tron1(), cfg);          // allocates everything here
//   pedi::NmpcReference ref = nmpc.makeReference();           // N+1 states, N inputs
//   if (!nmpc.fillVelocityReference(x0, 0.5, 0.0, ref)) ...;  // or the planner's trajectory
//   const pedi::NmpcSolution& sol = nmpc.solve(x0, ref, schedule);
//   if (sol.ok()) apply(sol.u0); else apply(sol.u0 /* fallback */);
//
// solve(), prepare() and feedback() never throw and (with the Riccati back end) never allocate;
// they return a reference to a solution owned by the Nmpc object, valid until the next call.
// What they hand out is checked first: every predicted state and input finite, every input
// within limits.leg_force_max and limits.wheel_torque_max, and u_0 within stage 0's contact
// force rows at x0 (friction pyramid, limits.lambda_z_max), each up to a slack of
// accept_primal_residual + 1e-6 max(1, limit); a solution that fails is replaced by the
// fallback (status CommandOutOfLimits, or NumericalFailure when it is not finite).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "pedi/model/trb_params.hpp"
#include "pedi/nmpc/contact_schedule.hpp"
#include "pedi/nmpc/dare.hpp"
#include "pedi/nmpc/nmpc_config.hpp"
#include "pedi/nmpc/nmpc_stage_model.hpp"
#include "pedi/ocp/ocp_problem.hpp"
#include "pedi/solvers/ocp_solver.hpp"

namespace pedi {

struct NmpcTestAccess;

enum class NmpcStatus {
  Solved,             ///< converged
  MaxIterations,      ///< iteration limit: the best iterate, or the fallback if it is infeasible
  TimeLimit,          ///< time limit: the best iterate, or the fallback if it is infeasible
  RtiStep,            ///< feedback(): one real-time iteration taken
  Infeasible,         ///< the solver found the schedule/problem locally infeasible -> fallback
  NumericalFailure,   ///< the solver failed numerically (or its iterate is not finite) -> fallback
  InvalidState,       ///< x0 has the wrong size or NaN/Inf -> fallback
  InvalidReference,   ///< reference sizes or NaN/Inf -> fallback
  InvalidSchedule,    ///< wrong size, bad slide direction, slip without an object wheel,
                      ///< both wheels in swing, or object modes on the TRB model -> fallback
  NotPrepared,        ///< feedback() without a successful prepare(), or RTI on Ipopt -> fallback
  CommandOutOfLimits  ///< the solver's inputs break the limits (box limits on every u_k, and
                      ///< u_0's friction pyramid and normal-force rows at x0) -> fallback
};
/// The enumerator's name ("Solved", "MaxIterations", ...).
const char* toString(NmpcStatus s);

/// Per-stage references x_des (N+1 states) and u_des (N inputs).
struct NmpcReference {
  std::vector<Eigen::VectorXd> x;
  std::vector<Eigen::VectorXd> u;
};

struct NmpcStats {
  int iterations = 0;
  double primal_residual = 0.0;  ///< KKT: constraint violation (max-norm)
  double dual_residual = 0.0;    ///< KKT: Lagrangian gradient (max-norm)
  double complementarity = 0.0;  ///< KKT: max s_i z_i
  double objective = 0.0;        ///< OCP objective (paper's cost, no 1/2)
  double solve_time_s = 0.0;     ///< the whole call (setup + solver)
  double solver_time_s = 0.0;    ///< inside the solver
  /// Split of solver_time_s (Riccati IPM; 0 for Ipopt): model values and Jacobians,
  /// constraint curvature, Newton system (condensation, recursion, forward pass).
  double model_time_s = 0.0, hessian_time_s = 0.0, newton_time_s = 0.0;
  int chord_steps = 0;  ///< of `iterations`, those on the previous factorisation (Riccati IPM)
  int curvature_evaluations = 0;  ///< stage evaluations of the constraint curvature (Riccati IPM)
  ocp::SolverStatus solver_status = ocp::SolverStatus::InvalidInput;
  bool warm_started = false;
};

struct NmpcSolution {
  NmpcStatus status = NmpcStatus::NotPrepared;
  bool fallback = false;           ///< u0 / trajectory are the fallback, not a fresh solution
  const char* message = "";        ///< why (static string)
  Eigen::VectorXd u0;              ///< the input to apply now
  std::vector<Eigen::VectorXd> x;  ///< predicted states x_0..x_N
  std::vector<Eigen::VectorXd> u;  ///< predicted inputs u_0..u_N-1
  NmpcStats stats;
  /// A fresh (possibly not fully converged) plan: apply it. Otherwise u0 is the fallback.
  bool ok() const {
    return !fallback && (status == NmpcStatus::Solved || status == NmpcStatus::RtiStep ||
                         status == NmpcStatus::MaxIterations || status == NmpcStatus::TimeLimit);
  }
};

/// The linear-quadratic problem whose DARE gives the terminal weight (for tests and docs):
/// x+ = A x + B v, cost x'Qx + v'Rv + 2x'Mv, with the stance contact equalities eliminated
/// (u = u_s + K0 dx + Z v) and the discount folded into A, B. S = terminal_scale * P.
struct NmpcTerminalWeight {
  Eigen::MatrixXd A, B, Q, R, M;
  Eigen::MatrixXd K0, Z;  ///< the elimination
  Eigen::MatrixXd P, S;
  Eigen::VectorXd x_nominal, u_nominal;
  DareResult dare;
};

class Nmpc {
 public:
  /// Throws std::invalid_argument for a bad configuration or parameters (construction only).
  Nmpc(const TrbParams& params, const NmpcConfig& config = {});
  ~Nmpc();
  Nmpc(const Nmpc&) = delete;
  Nmpc& operator=(const Nmpc&) = delete;

  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int horizon() const { return cfg_.horizon; }
  const NmpcConfig& config() const { return cfg_; }
  const TrbParams& params() const { return params_; }

  /// Full solve (warm-started as config().warm_start says).
  const NmpcSolution& solve(const Eigen::Ref<const Eigen::VectorXd>& x0,
                            const NmpcReference& reference, const ContactSchedule& schedule);
  /// Real-time iteration, part 1 (before the state is measured): shift the previous solution,
  /// set the reference and schedule, linearise and factorise. Riccati back end only.
  NmpcStatus prepare(const NmpcReference& reference, const ContactSchedule& schedule);
  /// Real-time iteration, part 2: one Newton step from the measured state.
  const NmpcSolution& feedback(const Eigen::Ref<const Eigen::VectorXd>& x0);
  /// Forget the warm start and the fallback plan.
  void reset();
  const NmpcSolution& solution() const { return sol_; }

  /// The nominal stance (linearisation point of the DARE; TrbParams' wheel_on_object flags
  /// select which wheels stand on the object in the TRBO model) and its equilibrium input.
  const Eigen::VectorXd& stanceState() const { return term_.x_nominal; }
  const Eigen::VectorXd& stanceInput() const { return term_.u_nominal; }
  const NmpcTerminalWeight& terminalWeight() const { return term_; }

  /// A reference of the right sizes (allocates), filled with the stance.
  NmpcReference makeReference() const;
  /// Fills `ref` (no allocation) with a constant body-frame forward speed [m/s] and yaw rate
  /// [rad/s] starting at x0's pose: torso and wheels translate/rotate rigidly, wheel spin rates
  /// roll without slip, height/roll/pitch from the stance, u_des = the stance input. In TRBO the
  /// object reference holds x0's object position at rest. Returns false, leaving `ref`
  /// untouched, when x0 is not nx() finite values, the speeds are not finite, or `ref` does not
  /// have the sizes of makeReference().
  [[nodiscard]] bool fillVelocityReference(const Eigen::Ref<const Eigen::VectorXd>& x0,
                                           double forward_speed_mps, double yaw_rate_radps,
                                           NmpcReference& ref) const;

  /// Checks a schedule without solving (NmpcStatus::Solved when fine).
  NmpcStatus checkSchedule(const ContactSchedule& schedule, const char** why = nullptr) const;

 private:
  friend struct NmpcTestAccess;  // tests and benchmarks: pedi/nmpc/testing/nmpc_access.hpp
  bool checkReference(const NmpcReference& ref) const;
  void loadProblem(const NmpcReference& ref, const ContactSchedule& schedule);
  void applyWarmStart();
  void copySolution(NmpcStatus status, const char* why);
  void fallback(NmpcStatus status, const char* why);
  /// Solved when the solver's trajectory may be handed out; NumericalFailure (not finite) or
  /// CommandOutOfLimits otherwise, with the reason in `why`. O(N (nx + nu)), no allocation.
  NmpcStatus checkCommand(const Eigen::Ref<const Eigen::VectorXd>& x0, const char** why);
  void buildTerminalWeight();

  TrbParams params_;
  NmpcConfig cfg_;
  int nx_, nu_;
  std::shared_ptr<NmpcStageModel> model_;
  std::unique_ptr<ocp::OcpProblem> problem_;
  std::unique_ptr<ocp::OcpSolver> solver_;
  NmpcTerminalWeight term_;
  Eigen::VectorXd q_diag_, r_diag_;  ///< paper weights (squared norm)
  Eigen::VectorXd stage0_rows_;      ///< checkCommand(): stage 0's inequality values
  Eigen::MatrixXd no_jacobian_;      ///< checkCommand(): the unused Jacobian arguments
  NmpcSolution sol_;
  // fallback plan: the last good trajectory and how many stages it has aged
  std::vector<Eigen::VectorXd> plan_x_, plan_u_;
  bool have_plan_ = false;
  int plan_age_ = 0;
  ocp::OcpSolution guess_;      ///< the shifted warm start
  bool have_solution_ = false;  ///< the solver holds a usable warm start
  bool prepared_ = false;
};

}  // namespace pedi
