#include "pedi/nmpc/dare.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace pedi {

using Eigen::MatrixXd;

double dareResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const MatrixXd& M, const MatrixXd& P) {
  const MatrixXd S = R + B.transpose() * P * B;
  const MatrixXd T = A.transpose() * P * B + M;
  const MatrixXd res = A.transpose() * P * A + Q - T * S.ldlt().solve(T.transpose()) - P;
  return res.cwiseAbs().maxCoeff() / std::max(1.0, P.cwiseAbs().maxCoeff());
}

DareResult solveDare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const MatrixXd& M, int max_iterations, double tol) {
  const int n = static_cast<int>(A.rows());
  DareResult out;
  // Remove the cross term: u = v - R^-1 M' x.
  Eigen::LLT<MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) {
    out.P = Q;
    return out;
  }
  const MatrixXd RiMt = llt.solve(M.transpose());
  MatrixXd Ak = A - B * RiMt;
  MatrixXd Hk = Q - M * RiMt;
  Hk = 0.5 * (Hk + Hk.transpose());
  MatrixXd Gk = B * llt.solve(B.transpose());
  const MatrixXd I = MatrixXd::Identity(n, n);
  for (int it = 0; it < max_iterations; ++it) {
    out.iterations = it + 1;
    Eigen::PartialPivLU<MatrixXd> W(I + Gk * Hk);
    const MatrixXd WA = W.solve(Ak);  // (I + G H)^-1 A
    const MatrixXd WG = W.solve(Gk);  // (I + G H)^-1 G
    MatrixXd Hn = Hk + Ak.transpose() * Hk * WA;
    MatrixXd Gn = Gk + Ak * WG * Ak.transpose();
    MatrixXd An = Ak * WA;
    Hn = 0.5 * (Hn + Hn.transpose());
    Gn = 0.5 * (Gn + Gn.transpose());
    if (!Hn.allFinite()) break;
    const double change = (Hn - Hk).cwiseAbs().maxCoeff();
    const double scale = std::max(1.0, Hn.cwiseAbs().maxCoeff());
    Hk.swap(Hn);
    Gk.swap(Gn);
    Ak.swap(An);
    if (change <= tol * scale || Ak.cwiseAbs().maxCoeff() < 1e-300) {
      out.converged = true;
      break;
    }
  }
  out.P = Hk;
  out.residual = dareResidual(A, B, Q, R, M, out.P);
  if (!std::isfinite(out.residual)) out.converged = false;
  return out;
}

}  // namespace pedi
