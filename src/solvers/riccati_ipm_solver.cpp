// RiccatiIpmSolver: the public class over its Impl. The solver's parts are in
// src/solvers/riccati/ (impl.hpp lists which file holds which); docs/ocp_solver.md has the math.
#include "pedi/solvers/riccati_ipm_solver.hpp"

#include <memory>

#include "solvers/riccati/impl.hpp"

namespace pedi::ocp {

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
