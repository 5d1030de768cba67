#pragma once
// RiccatiIpmSolver::Impl: the solver's state and the declarations of its parts. Each group
// below is defined in the file named in its heading (src/solvers/riccati/); docs/ocp_solver.md
// has the math. Internal to the library.
#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "pedi/solvers/riccati_ipm_solver.hpp"
#include "solvers/helper_thread.hpp"
#include "solvers/riccati/kernels.hpp"
#include "solvers/riccati/workspace.hpp"

// internal to the library: no exported symbols, direct calls between its files
#pragma GCC visibility push(hidden)

namespace pedi::ocp {

namespace riccati {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Clock = std::chrono::steady_clock;
inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Stage k's share of residuals() / meritValues(); summed (in stage order) or maximised over
/// the stages afterwards, so that the helper can take half of the stages with the same result.
struct StageMeasures {
  double primal = 0.0, viol = 0.0, dual = 0.0, compl0 = 0.0, complmu = 0.0;
  double sum_z = 0.0, sum_mult = 0.0;
  int n_z = 0, n_mult = 0;
  double theta = 0.0, log_s = 0.0, cost = 0.0;  // merit
};

/// The KKT residuals of an iterate (residuals()).
struct KktResiduals {
  double primal = 0.0;        // max-norm of the equality residuals and inequality violation
  double dual = 0.0;          // max-norm of grad_w L
  double compl0 = 0.0;        // max s z
  double complmu = 0.0;       // max |s z - mu|
  double sd = 1.0, sc = 1.0;  // Ipopt's scalings of dual and complementarity
  double viol = 0.0;          // max constraint violation
};

/// The helper polls between the jobs of one call (solve(), prepare(), feedback()) and blocks
/// soon after it (HelperThread::wake() / idle()).
class BusyPhase {
 public:
  explicit BusyPhase(HelperThread* h) : h_(h) {
    if (h_) h_->wake();
  }
  ~BusyPhase() {
    if (h_) h_->idle();
  }
  BusyPhase(const BusyPhase&) = delete;
  BusyPhase& operator=(const BusyPhase&) = delete;

 private:
  HelperThread* h_;
};

/// The outcome of the filter line search.
struct LineSearchResult {
  bool accepted = false;
  bool trial_has_jac = false;  // trial_evals holds the trial's Jacobians
  double alpha = 0.0;
  double theta = 0.0, phi = 0.0, cost = 0.0;  // the last trial's merit values
};
}  // namespace riccati

struct __attribute__((visibility("hidden"))) RiccatiIpmSolver::Impl {
  using StageVars = riccati::StageVars;
  using StageEval = riccati::StageEval;
  using StageWork = riccati::StageWork;
  using Clock = riccati::Clock;

  // ---- state ---------------------------------------------------------------------------------
  OcpProblem& prob;
  Options opt;
  int N, nx, nu;
  std::vector<StageVars> cur, trial, best;  // iterate, line-search trial, best iterate so far
  std::vector<StageEval> ev;                // at cur
  std::vector<StageEval> evt;  // at trial; after an accepted step, the factorisation's point
  std::vector<StageWork> wk;
  riccati::RecursionScratch rs;
  std::vector<riccati::StageMeasures> measures;
  Eigen::VectorXd empty_u;
  OcpSolution sol;
  SolverStats st;
  SolverStatus status = SolverStatus::InvalidInput;
  bool have_guess = false;
  bool have_duals = false;
  bool prepared = false;
  bool curv_shifted = false;       // shiftCurvature() since the last solve / guess
  bool curv_reuse_active = false;  // this condensation reuses the shifted curvature
  // condenseStage() also eliminates the constraint rows: set by newtonSystem() when the
  // condensation evaluates no curvature (it then runs faster than the recursion)
  bool elim_in_condensation = false;
  std::vector<char> cost_diagonal;        // per stage, from checkAndSetup()
  std::vector<ProblemCheck> stage_check;  // per stage, checkAndSetup() with a helper
  bool rti_cold = false;    // prepare(): no guess before this call, slacks initialised cold
  bool chord_step = false;  // the step in wk is a chord step (forward's dz)
  double mu = 0.1;
  double delta_w_last = 0.0;
  int nreg = 0;
  std::atomic<int> curvature_evaluations{0};      // this call's (both threads)
  std::vector<std::pair<double, double>> filter;  // (theta, phi) entries
  int nfilter = 0;
  // helper thread (num_threads = 2 and a model that allows concurrent stages)
  std::unique_ptr<HelperThread> helper;
  std::unique_ptr<std::atomic<int>[]> ready;  // per stage: 0 pending, 1 condensed, 2 failed
  // per stage: the forward pass has written its du and dx (the helper's slack steps follow)
  std::unique_ptr<std::atomic<int>[]> stepped;
  struct LookAhead {
    std::atomic<bool> failed{false};
    double mu = 0.0;
    bool exact = false;
    bool active = false;    // backward() waits for the flags
    bool evaluate = false;  // RTI: evaluate each stage (prepareStage) before condensing it
  } la;
  // Time spent on one thread in the look-ahead's per-stage work.
  struct LookAheadTimes {
    double hess_s = 0.0;
    double model_s = 0.0;
  };

  // ---- workspace.cpp: construction ----------------------------------------------------------
  Impl(OcpProblem& p, const Options& o);
  void readDynamicsSparsity();

  // ---- evaluation.cpp: per-solve setup and model evaluation ---------------------------------
  bool checkAndSetup();
  bool setup(bool with_cost = true);
  bool setupStage(int k, bool with_cost);
  bool evaluate(const std::vector<StageVars>& vs, std::vector<StageEval>& es, bool jac);
  bool evaluateStage(const std::vector<StageVars>& vs, std::vector<StageEval>& es, bool jac, int k);
  // f(k) for every stage: on both threads when there is a helper (stage-local work only).
  template <class F>
  void forEachStage(F&& f) {
    if (helper) {
      helper->forEach(N + 1, f);
    } else {
      for (int k = 0; k <= N; ++k) f(k);
    }
  }
  int ni(int k) const { return wk[k].ng + wk[k].nb; }
  double wval(const StageVars& v, int k, int idx) const {
    return idx < wk[k].nu ? v.u[idx] : v.x[idx - wk[k].nu];
  }
  // inequality row i of stage k (general rows, then bounds), relaxed as Ipopt does
  double ineqValue(const StageVars& v, const StageEval& e, int k, int i) const {
    const StageWork& w = wk[k];
    if (i < w.ng) return e.ineq[i] - opt.bound_relax;
    const int j = i - w.ng;
    return w.bound_sign[j] * (wval(v, k, w.bound_index[j]) - w.bound_value[j]) -
           opt.bound_relax * std::max(1.0, std::abs(w.bound_value[j]));
  }

  // ---- ipm_driver.cpp: the interior-point iteration -----------------------------------------
  SolverStatus solve();
  // KKT residuals at the current iterate (needs ev with Jacobians); leaves each stage's
  // Lagrangian gradient in wk[k].lagr_grad.
  void residuals(double mu_, riccati::KktResiduals& r);
  void stageResiduals(int k, double mu_, riccati::StageMeasures& r);
  void copyVars(std::vector<StageVars>& dst, const std::vector<StageVars>& src);
  SolverStatus invalid();
  SolverStatus finish(SolverStatus s, Clock::time_point t0, double best_err, double err);

  // ---- line_search.cpp: merit function and filter line search -------------------------------
  void meritValues(const std::vector<StageVars>& v, const std::vector<StageEval>& es, double mu_,
                   double& theta, double& phi, double& cost);
  double gradPhiDir(double mu_) const;
  void makeTrial(double a);
  bool filterAcceptable(double theta, double phi) const;
  void filterAdd(double theta, double phi);
  riccati::LineSearchResult filterLineSearch(double theta, double phi, double dphi, double amax,
                                             double theta_max, double theta_min);

  // ---- barrier.cpp: barrier parameter, slacks and inequality multipliers --------------------
  void updateBarrier(bool adaptive, const riccati::KktResiduals& r);
  bool complementarity(double& avg, double& mn) const;
  void initSlack(int k, int i, bool warm, double mu_);
  void initSlacks(bool warm, double mu_);
  void slackStep(int k);
  void applySlackStep(int k, double tau);
  void fractionToBoundary(double tau, double& ap, double& ad) const;
  void acceptTrial(double a, double ad, double mu_);

  // ---- condensation.cpp: the inequalities condensed into the Newton system ------------------
  bool condense(double mu_, bool exact);
  bool condenseStage(int k, double mu_, bool exact, double& hess_s);
  bool newtonSystem(double mu_, bool exact, bool evaluate_stages = false);
  void condenseClaimed(int k, LookAheadTimes& times);
  bool stageCondensed(int k, LookAheadTimes& times);

  // ---- recursion.cpp: constraint elimination, backward and forward Riccati passes -----------
  void eliminate(int k, int m_next);
  int echelonX(StageWork& w, int r0, int c0, double& incons);
  // Backward generalized Riccati recursion with regularisation delta on the Hessian.
  // During a look-ahead (la.active) stage k first waits for its condensed system.
  bool backward(double delta) {
    LookAheadTimes unused;
    return backward(delta, unused);
  }
  bool backward(double delta, LookAheadTimes& times);
  // Backward pass with Ipopt-style inertia correction (increasing delta_w).
  bool factorise() { return backward(0.0) || factoriseRegularised(); }
  bool factoriseRegularised();
  void newtonStep(const Eigen::Ref<const Eigen::VectorXd>& dx0, double tau_apply = 0.0);
  // Forward pass with the Jacobians of `em` (the factorisation's).
  void forward(const Eigen::Ref<const Eigen::VectorXd>& dx0) { forward(dx0, ev); }
  void forward(const Eigen::Ref<const Eigen::VectorXd>& dx0, const std::vector<StageEval>& em,
               double tau_apply = 0.0);
  void dynamicsMultiplier(int k);
  double inconsistency() const;
  // out = p_{k+1} + P_{k+1} v, the gradient of the cost-to-go of stage k+1 at v (k < N), as
  // one multi-axpy over P_{k+1}'s columns.
  void costToGoGradient(int k, const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
    riccati::multiAxpyFrom(nx, nx, v.data(), wk[k].p_next_cols.data(), wk[k + 1].ctg_grad.data(),
                           out.data());
  }

  // ---- chord_rti.cpp: chord steps and the real-time iteration -------------------------------
  void condenseRhs(int k, double mu_, const std::vector<StageEval>& evf);
  void chordElimination(int k);
  void chordBackward(const std::vector<StageEval>& evf);
  void chordSystem(double mu_);
  SolverStatus prepare();
  bool prepareStage(int k);
  SolverStatus feedback(const Eigen::Ref<const Eigen::VectorXd>& x0);

  // ---- warm_start.cpp: initial guesses, shifts and the solution -----------------------------
  void coldStart();
  void shiftCurvature();
  void shift();
  void setInitialGuess(const OcpSolution& g);
  void writeSolution();

  // testing.cpp: the test hooks (testing.hpp)
};

}  // namespace pedi::ocp

#pragma GCC visibility pop
