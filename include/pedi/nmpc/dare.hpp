#pragma once
// Discrete algebraic Riccati equation with a cross term,
//   P = A'PA + Q - (A'PB + M)(R + B'PB)^-1 (B'PA + M'),
// solved by the structure-preserving doubling algorithm (SDA) after removing the cross term.
// Used at NMPC construction for the terminal weight (docs/nmpc.md); allocates.
#include <Eigen/Core>

namespace pedi {

struct DareResult {
  Eigen::MatrixXd P;
  int iterations = 0;
  double residual = 0.0;  ///< dareResidual() of P
  bool converged = false;
};

/// Requires R + B'PB positive definite along the iteration (R > 0 suffices) and a stabilisable,
/// detectable pair; returns converged = false (P = the last iterate) otherwise.
DareResult solveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& M, int max_iterations = 100,
                     double tol = 1e-13);

/// Relative residual max|res| / max(1, max|P|) of the DARE above at P.
double dareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R, const Eigen::MatrixXd& M, const Eigen::MatrixXd& P);

}  // namespace pedi
