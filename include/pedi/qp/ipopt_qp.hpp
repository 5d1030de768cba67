#pragma once
// Reference solve of a DenseQpData problem with Ipopt (interior point, MUMPS). Slow and
// allocating: for tests and benchmarks, never for the control loop. Ipopt stays behind a pimpl.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "pedi/qp/dense_qp.hpp"

namespace pedi {

struct IpoptQpSettings {
  double tol = 1e-10;              ///< Ipopt `tol`
  int max_iter = 500;              ///< Ipopt `max_iter`
  int print_level = 0;             ///< Ipopt `print_level`
  bool warm_start = false;         ///< Ipopt `warm_start_init_point` from the last solution
  std::string linear_solver = "";  ///< empty: Ipopt's default (MUMPS on Debian)
};

struct IpoptQpResult {
  QpStatus status = QpStatus::InvalidInput;
  int ipopt_status = 0;       ///< Ipopt::ApplicationReturnStatus as an int
  std::string ipopt_message;  ///< its name, e.g. "Solve_Succeeded"
  int iterations = 0;
  double objective = 0.0;
  Eigen::VectorXd z;
  Eigen::VectorXd y;   ///< equality multipliers, same sign convention as DenseQpResult
  Eigen::VectorXd mu;  ///< row multipliers, same sign convention as DenseQpResult
};

class IpoptQpSolver {
 public:
  IpoptQpSolver(int n, int n_eq, int n_ineq, IpoptQpSettings settings = {});
  ~IpoptQpSolver();
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  /// Solves the QP; never throws. Wrong sizes or NaN give InvalidInput.
  const IpoptQpResult& solve(const DenseQpData& data);
  const IpoptQpResult& result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedi
