#pragma once
// Ipopt back end for OcpProblem: the same problem transcribed as one sparse NLP (variables
// [x_0, u_0, x_1, ..., x_N], exact sparse Jacobians from the stage model, the same Lagrangian
// Hessian as RiccatiIpmSolver: exact (cost + StageModel::constraintHessian, sparse pattern) when
// the model provides it and exact_hessian is set, else Gauss-Newton). Ipopt stays behind a
// pimpl; this header needs Eigen and std only.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "pedi/ocp/ocp_problem.hpp"
#include "pedi/solvers/ocp_solver.hpp"

namespace pedi::ocp {

struct IpoptOcpOptions : CommonSolverOptions {
  int print_level = 0;
  std::string linear_solver = "mumps";
  double bound_relax_factor = 1e-8;  ///< Ipopt default; the Riccati IPM relaxes the same way
  double warm_start_bound_push = 1e-6;
  double warm_start_mult_bound_push = 1e-6;
  bool exploit_sparsity = true;  ///< use StageModel::*Sparsity patterns (else dense blocks)

  /// CommonSolverOptions::check(), print_level in [0, 12], a linear_solver name,
  /// bound_relax_factor finite and >= 0, the warm-start pushes finite and > 0.
  OptionCheck check() const;
};

class IpoptOcpSolver final : public OcpSolver {
 public:
  using Options = IpoptOcpOptions;
  IpoptOcpSolver(OcpProblem& problem, const Options& options = {});
  ~IpoptOcpSolver() override;
  IpoptOcpSolver(const IpoptOcpSolver&) = delete;
  IpoptOcpSolver& operator=(const IpoptOcpSolver&) = delete;

  SolverStatus solve() override;
  void reset() override;
  void setInitialGuess(const OcpSolution& guess) override;
  void shift() override;
  /// No real-time iteration: prepare() and feedback() return SolverStatus::NotSupported and
  /// change nothing.
  bool supportsRealTimeIteration() const override { return false; }
  SolverStatus prepare() override;
  SolverStatus feedback(const Eigen::Ref<const Eigen::VectorXd>& x0) override;
  const OcpSolution& solution() const override;
  const SolverStats& stats() const override;
  SolverStatus status() const override;
  OcpProblem& problem() override;
  const char* name() const override { return "ipopt"; }

  Options& options();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedi::ocp
