// RiccatiIpmSolver: the public class over its Impl. The solver's parts are in
// src/solvers/riccati/ (impl.hpp lists which file holds which); docs/ocp_solver.md has the math.
#include "pedi/solvers/riccati_ipm_solver.hpp"

#include <cmath>
#include <memory>

#include "solvers/riccati/impl.hpp"

namespace pedi::ocp {

OptionCheck RiccatiIpmOptions::check() const {
  const OptionCheck common = CommonSolverOptions::check();
  if (!common.ok()) return common;
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto nonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  const auto fraction = [](double v) { return v > 0.0 && v < 1.0; };
  if (barrier != Barrier::Monotone && barrier != Barrier::Adaptive)
    return {"barrier", "must be monotone or adaptive"};
  if (!positive(mu_min)) return {"mu_min", "must be finite and > 0"};
  if (!fraction(kappa_mu)) return {"kappa_mu", "must be in (0, 1)"};
  if (!(theta_mu > 1.0 && theta_mu <= 2.0)) return {"theta_mu", "must be in (1, 2]"};
  if (!positive(kappa_eps)) return {"kappa_eps", "must be finite and > 0"};
  if (!fraction(tau_min)) return {"tau_min", "must be in (0, 1)"};
  if (!positive(slack_push)) return {"slack_push", "must be finite and > 0"};
  if (!positive(slack_push_warm)) return {"slack_push_warm", "must be finite and > 0"};
  if (!positive(mu_rti)) return {"mu_rti", "must be finite and > 0"};
  if (!nonNegative(chord_tol_factor)) return {"chord_tol_factor", "must be finite and >= 0"};
  if (!nonNegative(sparse_dynamics_density))
    return {"sparse_dynamics_density", "must be finite and >= 0"};
  if (!(bound_relax >= 0.0 && bound_relax < 1.0)) return {"bound_relax", "must be in [0, 1)"};
  if (!fraction(pivot_tol)) return {"pivot_tol", "must be in (0, 1)"};
  if (num_threads < 1) return {"num_threads", "must be >= 1"};
  if (max_line_search_failures < 1) return {"max_line_search_failures", "must be >= 1"};
  if (print_level < 0) return {"print_level", "must be >= 0"};
  return {};
}

RiccatiIpmSolver::RiccatiIpmSolver(OcpProblem& problem, const Options& options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
RiccatiIpmSolver::~RiccatiIpmSolver() = default;

SolverStatus RiccatiIpmSolver::solve() { return impl_->solve(); }
void RiccatiIpmSolver::reset() {
  impl_->have_guess = false;
  impl_->have_duals = false;
  impl_->prepared = false;
}
void RiccatiIpmSolver::setInitialGuess(const OcpSolution& guess) { impl_->setInitialGuess(guess); }
void RiccatiIpmSolver::shift() { impl_->shift(); }
void RiccatiIpmSolver::shiftCurvature() { impl_->shiftCurvature(); }
const OcpSolution& RiccatiIpmSolver::solution() const { return impl_->sol; }
const SolverStats& RiccatiIpmSolver::stats() const { return impl_->st; }
SolverStatus RiccatiIpmSolver::status() const { return impl_->status; }
OcpProblem& RiccatiIpmSolver::problem() { return impl_->prob; }
RiccatiIpmSolver::Options& RiccatiIpmSolver::options() { return impl_->opt; }
SolverStatus RiccatiIpmSolver::prepare() { return impl_->prepare(); }
SolverStatus RiccatiIpmSolver::feedback(const Eigen::Ref<const Eigen::VectorXd>& x0) {
  return impl_->feedback(x0);
}

}  // namespace pedi::ocp
