// Per-solve setup (sizes, bound rows, cost) and the model evaluations, stage by stage.
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <atomic>

#include "common/finite_block.hpp"

namespace pedi::ocp {

using Eigen::VectorXd;
using riccati::kInf;
using riccati::seconds;

// The problem's data check, which also finds the stages whose cost Hessian is diagonal (in
// the same pass over the weights: the solver's working set evicts them between calls), then
// setup(); per stage on both threads when there is a helper (streaming the weights, ~300 KB
// at N = 25, back into the caches is most of the check's time).
bool RiccatiIpmSolver::Impl::checkAndSetup() {
  if (!opt.check().ok()) return false;
  if (!helper) return prob.check(&cost_diagonal) == ProblemCheck::Ok && setup();
  if (prob.checkSizes() != ProblemCheck::Ok) return false;
  forEachStage([&](int k) {
    stage_check[k] = prob.checkStage(k, &cost_diagonal[k]);
    if (stage_check[k] == ProblemCheck::Ok && !setupStage(k, true))
      stage_check[k] = ProblemCheck::WrongSize;
  });
  for (int k = 0; k <= N; ++k)
    if (stage_check[k] != ProblemCheck::Ok) return false;
  return true;
}

// Per-solve setup: active sizes, bound rows, cost Hessian. Returns false on a size problem.
// with_cost = false: only the sizes and bound rows (what setInitialGuess() needs to place the
// bound multipliers); solve() / prepare() run the whole setup anyway.
bool RiccatiIpmSolver::Impl::setup(bool with_cost) {
  for (int k = 0; k <= N; ++k)
    if (!setupStage(k, with_cost)) return false;
  return true;
}

bool RiccatiIpmSolver::Impl::setupStage(int k, bool with_cost) {
  StageModel& model = prob.model();
  StageWork& w = wk[k];
  w.nc = model.numEqualities(k);
  w.ng = model.numInequalities(k);
  if (w.nc < 0 || w.nc > w.nc_max || w.ng < 0 || w.ng > w.ng_max) return false;
  w.nb = 0;
  auto addBound = [&](int idx, double sgn, double val) {
    w.bound_index[w.nb] = idx;
    w.bound_sign[w.nb] = sgn;
    w.bound_value[w.nb] = val;
    ++w.nb;
  };
  if (k < N) {
    for (int i = 0; i < nu; ++i) {
      if (prob.u_lb[k][i] > -kInf) addBound(i, -1.0, prob.u_lb[k][i]);
      if (prob.u_ub[k][i] < kInf) addBound(i, 1.0, prob.u_ub[k][i]);
    }
  }
  if (k > 0) {
    for (int i = 0; i < nx; ++i) {
      if (prob.x_lb[k][i] > -kInf) addBound(w.nu + i, -1.0, prob.x_lb[k][i]);
      if (prob.x_ub[k][i] < kInf) addBound(w.nu + i, 1.0, prob.x_ub[k][i]);
    }
  }
  if (!with_cost) return true;
  const StageCost& c = prob.cost[k];
  // The cost Hessian [R M'; M Q] is read from prob.cost where needed (not copied here);
  // diagonal (the usual case) when R, Q have exact zeros off the diagonal and M is zero.
  // Must follow the data check (checkAndSetup()).
  w.cost_hess_diag.head(w.nu) = c.R.diagonal();
  w.cost_hess_diag.tail(nx) = c.Q.diagonal();
  w.cost_diagonal = cost_diagonal[k] != 0;  // from the data check
  w.ref.head(w.nu) = c.u_ref;
  w.ref.tail(nx) = c.x_ref;
  w.cost_lin.head(w.nu) = c.r;
  w.cost_lin.tail(nx) = c.q;
  return true;
}

// Evaluates all functions at v into e (with Jacobians and cost gradient if jac).
bool RiccatiIpmSolver::Impl::evaluate(const std::vector<StageVars>& vs, std::vector<StageEval>& es,
                                      bool jac) {
  const auto t0 = Clock::now();
  std::atomic<bool> failed{false};  // the stages after a failure are skipped
  forEachStage([&](int k) {
    if (!failed.load(std::memory_order_relaxed) && !evaluateStage(vs, es, jac, k))
      failed.store(true, std::memory_order_relaxed);
  });
  st.model_time_s += seconds(t0, Clock::now());
  return !failed.load();
}

// Stage k of evaluate() (on the helper thread for the stages it claims).
bool RiccatiIpmSolver::Impl::evaluateStage(const std::vector<StageVars>& vs,
                                           std::vector<StageEval>& es, bool jac, int k) {
  StageModel& model = prob.model();
  const StageVars& v = vs[k];
  StageWork& w = wk[k];
  StageEval& e = es[k];
  const VectorXd& u = v.u;
  if (k < N) {
    if (!model.dynamics(k, v.x, v.u, e.dyn, e.dyn_jac.rightCols(nx), e.dyn_jac.leftCols(nu), jac))
      return false;
    if (!e.dyn.allFinite()) return false;
  }
  if (w.nc > 0) {
    if (!model.equalities(k, v.x, u, e.eq.head(w.nc), e.eq_jac.block(0, w.nu, w.nc, nx),
                          e.eq_jac.block(0, 0, w.nc, w.nu), jac))
      return false;
    if (!e.eq.head(w.nc).allFinite()) return false;
  }
  if (w.ng > 0) {
    if (!model.inequalities(k, v.x, u, e.ineq.head(w.ng), e.ineq_jac.block(0, w.nu, w.ng, nx),
                            e.ineq_jac.block(0, 0, w.ng, w.nu), jac))
      return false;
    if (!e.ineq.head(w.ng).allFinite()) return false;
  }
  w.ref_offset.head(w.nu) = v.u - w.ref.head(w.nu);
  w.ref_offset.tail(nx) = v.x - w.ref.tail(nx);
  VectorXd& hd = jac ? e.cost_grad : w.cost_grad_scratch;
  if (w.cost_diagonal) {
    hd = w.cost_hess_diag.cwiseProduct(w.ref_offset);
  } else {
    const StageCost& c = prob.cost[k];
    hd.tail(nx).noalias() = c.Q * w.ref_offset.tail(nx);
    if (w.nu > 0) {
      hd.head(w.nu).noalias() = c.R * w.ref_offset.head(w.nu);
      hd.head(w.nu).noalias() += c.M.transpose() * w.ref_offset.tail(nx);
      hd.tail(nx).noalias() += c.M * w.ref_offset.head(w.nu);
    }
  }
  e.cost = 0.5 * w.ref_offset.dot(hd);
  if (jac) e.cost_grad += w.cost_lin;
  e.cost += w.cost_lin.head(w.nu).dot(v.u) + w.cost_lin.tail(nx).dot(v.x);
  if (jac && !(allFiniteTopRows(e.dyn_jac, e.dyn_jac.rows()) && allFiniteTopRows(e.eq_jac, w.nc) &&
               allFiniteTopRows(e.ineq_jac, w.ng)))
    return false;
  return true;
}

}  // namespace pedi::ocp
