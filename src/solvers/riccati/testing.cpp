// The Riccati IPM's test hooks (riccati/testing.hpp).
#include "solvers/riccati/testing.hpp"

#include "solvers/riccati/impl.hpp"

namespace pedi::ocp {

namespace {
// The Newton system of the last recursion and its step: the Jacobians from `ej` (the
// factorisation's), the residuals from I.ev. (A template: the Impl is private.)
template <class Impl>
void dump(const Impl& I, const Eigen::VectorXd& dx0, const std::vector<riccati::StageEval>& ej,
          NewtonSystemDump& out) {
  const int N = I.N, nx = I.nx;
  out = NewtonSystemDump{};
  out.dx0 = dx0;
  for (int k = 0; k <= N; ++k) {
    const riccati::StageWork& w = I.wk[k];
    const riccati::StageEval& e = ej[k];
    out.H.push_back(Eigen::MatrixXd(w.hess.selfadjointView<Eigen::Lower>()));
    out.h.push_back(w.grad);
    if (k < N) {
      out.A.push_back(e.dyn_jac.rightCols(nx));
      out.B.push_back(e.dyn_jac.leftCols(w.nu));
      out.b.push_back(w.defect);
    }
    out.Cx.push_back(e.eq_jac.topRows(w.nc).rightCols(nx));
    out.Cu.push_back(e.eq_jac.topRows(w.nc).leftCols(w.nu));
    out.c.push_back(I.ev[k].eq.head(w.nc));
    out.dx.push_back(w.dx);
    out.du.push_back(w.du);
    out.lam.push_back(w.lam_new);
    out.mu.push_back(w.mu_new.head(w.nc));
  }
}
}  // namespace

bool RiccatiIpmTesting::newtonStep(RiccatiIpmSolver& solver, double mu, NewtonSystemDump& out,
                                   bool eliminate_in_condensation) {
  RiccatiIpmSolver::Impl& I = *solver.impl_;
  if (!I.checkAndSetup()) return false;
  if (!I.have_guess) I.coldStart();
  if (!I.evaluate(I.cur, I.ev, true)) return false;
  if (!I.have_guess) {
    I.initSlacks(false, mu);
    I.have_guess = true;
  }
  I.mu = mu;
  I.elim_in_condensation = eliminate_in_condensation;
  const bool ok = I.condense(mu, I.opt.exact_hessian) && I.backward(0.0);
  I.elim_in_condensation = false;
  if (!ok) return false;
  const Eigen::VectorXd dx0 = I.prob.x0 - I.cur[0].x;
  I.forward(dx0);
  dump(I, dx0, I.ev, out);
  return true;
}

bool RiccatiIpmTesting::chordStep(RiccatiIpmSolver& solver, double mu, NewtonSystemDump& out) {
  RiccatiIpmSolver::Impl& I = *solver.impl_;
  if (!I.have_guess || !I.checkAndSetup()) return false;
  I.evt = I.ev;  // the factorisation's evaluation
  if (!I.evaluate(I.cur, I.ev, true)) return false;
  I.mu = mu;
  riccati::KktResiduals res;
  I.residuals(mu, res);
  I.chordSystem(mu);
  const Eigen::VectorXd dx0 = I.prob.x0 - I.cur[0].x;
  I.chord_step = true;
  I.forward(dx0, I.evt);
  I.chord_step = false;
  dump(I, dx0, I.evt, out);
  return true;
}

}  // namespace pedi::ocp
