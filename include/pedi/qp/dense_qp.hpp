#pragma once
// A small dense convex QP solver for real-time loops (the whole-body controller's QP).
//
//   minimize    1/2 z' H z + g' z
//   subject to  A_eq z  = b_eq
//               l <= C z <= u
//               lb <= z  <= ub
//
// Method: the dual active-set method of Goldfarb and Idnani (1983), with equality constraints,
// two-sided inequality rows and variable bounds (each side is one one-sided constraint), Givens
// updates of the J = L^-T Q / R factors when the active set changes, and a warm start from the
// previous solve's active set. H must be symmetric positive definite (strictly convex problem).
// Each constraint row is divided by its norm inside the iteration (rows of any magnitude; the
// multipliers returned are those of the rows as given).
//
// Sized at construction; solve() allocates nothing, never throws, and reports a status.
// Infinite entries of l, u, lb, ub (+-infinity) mean "no constraint on that side".
// Multiplier convention (as in OSQP): at the solution
//   H z + g + A_eq' y + C' mu + nu = 0,
// mu_i >= 0 where the upper side of row i is active, mu_i <= 0 where the lower side is; the same
// for nu and the bounds.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace pedi {

enum class QpStatus : std::uint8_t {
  Solved,            ///< the KKT residuals of the result hold to the tolerances (checked last)
  Infeasible,        ///< the constraints admit no point (primal infeasible)
  MaxIterations,     ///< active-set iteration limit reached; z is the last (dual-feasible) iterate
  NumericalFailure,  ///< H not positive definite, a factorisation broke down, or the final
                     ///< KKT check failed
  InvalidInput,      ///< wrong sizes, NaN/Inf in the data, H not symmetric, +inf/-inf misuse
                     ///< in the bounds, or invalid settings (DenseQpSettings::valid())
};

/// A stable name ("Solved", "Infeasible", ...).
const char* toString(QpStatus status);

/// Problem data of the sizes given at construction. Fill the members in place.
struct DenseQpData {
  DenseQpData() = default;
  DenseQpData(int n, int n_eq, int n_ineq);

  Eigen::MatrixXd H;     ///< n x n, symmetric positive definite
  Eigen::VectorXd g;     ///< n
  Eigen::MatrixXd A_eq;  ///< n_eq x n
  Eigen::VectorXd b_eq;  ///< n_eq
  Eigen::MatrixXd C;     ///< n_ineq x n
  Eigen::VectorXd l;     ///< n_ineq, may hold -infinity
  Eigen::VectorXd u;     ///< n_ineq, may hold +infinity
  Eigen::VectorXd lb;    ///< n, may hold -infinity
  Eigen::VectorXd ub;    ///< n, may hold +infinity
};

struct DenseQpSettings {
  /// Active-set changes allowed per solve (each add, drop or partial step counts one).
  int max_iterations = 500;
  /// A constraint counts as satisfied when violated by at most this, after dividing the
  /// violation by the norm of the constraint row (an absolute distance in z).
  double feasibility_tol = 1e-9;
  /// A new constraint normal counts as linearly dependent on the active ones when the part of
  /// it outside their span (in the H^-1 metric) is below this fraction of its norm.
  double dependency_tol = 1e-10;
  /// Relative tolerance of the final stationarity check: Solved needs
  /// dual_residual <= optimality_tol * (1 + the largest inf-norm of the terms H z, g, A_eq' y,
  /// C' mu, nu that it sums).
  double optimality_tol = 1e-6;
  /// Start from the previous solve's active set (after a Solved result).
  bool warm_start = true;

  /// max_iterations >= 0, the tolerances finite and > 0 (dependency_tol < 1).
  bool valid() const;
};

struct DenseQpResult {
  QpStatus status = QpStatus::InvalidInput;
  int iterations = 0;         ///< active-set changes in this solve (warm-start drops included)
  int active_set_size = 0;    ///< equalities + active inequality sides + active bounds
  bool warm_started = false;  ///< whether the previous active set was used
  double objective = 0.0;
  double primal_residual = 0.0;  ///< max violation of the equalities, rows and bounds
  double dual_residual = 0.0;    ///< inf-norm of H z + g + A_eq' y + C' mu + nu
  double complementarity = 0.0;  ///< max |multiplier * slack of its side|
  Eigen::VectorXd z;             ///< n
  Eigen::VectorXd y;             ///< n_eq
  Eigen::VectorXd mu;            ///< n_ineq
  Eigen::VectorXd nu;            ///< n
};

class DenseQpSolver {
 public:
  /// Pre-allocates everything for problems with n variables, n_eq equalities, n_ineq rows of C.
  DenseQpSolver(int n, int n_eq, int n_ineq, DenseQpSettings settings = {});

  int numVariables() const { return n_; }
  int numEqualities() const { return n_eq_; }
  int numInequalities() const { return n_ineq_; }

  DenseQpSettings& settings() { return settings_; }
  const DenseQpSettings& settings() const { return settings_; }

  /// Solves the problem; no heap allocation, no exceptions. The result stays valid until the
  /// next call. Data of the wrong sizes, with NaN/Inf (other than infinite bounds), a
  /// non-symmetric H or invalid settings gives InvalidInput. Solved is confirmed at the end on
  /// the returned point: every row, bound and equality violated by at most
  /// feasibility_tol * max(1, |z|_inf) after dividing by its row norm, every side with a
  /// non-zero multiplier that close to active, and the stationarity check of optimality_tol;
  /// otherwise the status is NumericalFailure.
  const DenseQpResult& solve(const DenseQpData& data);

  const DenseQpResult& result() const { return result_; }

  /// Forget the stored active set: the next solve starts cold.
  void resetWarmStart() { num_warm_ = 0; }

 private:
  // One-sided constraints are numbered: 2*i (row i lower), 2*i+1 (row i upper) for i < n_ineq,
  // then 2*(n_ineq+j) (z_j >= lb_j), 2*(n_ineq+j)+1 (z_j <= ub_j). Equality i is -1-i.
  bool validate(const DenseQpData& d) const;
  double slack(const DenseQpData& d, int k) const;  // n_k' x - b_k, +inf when absent
  double rowNorm(int k) const;                      // |n_k| (1 for a bound)
  void computeD(const DenseQpData& d, int k);       // d_ = J' n_k
  bool addConstraint();                             // uses d_
  void rotateColumns(int j, double c, double s);    // Givens rotation of columns j, j+1 of J
  void dropConstraint(int pos);
  void solveEqp(const DenseQpData& d);                      // x_, u_ for the current active set
  double activeOffset(const DenseQpData& d, int id) const;  // b_k of an active constraint
  void finish(const DenseQpData& d, QpStatus status);
  bool kktHolds(const DenseQpData& d);  // the final check of a Solved result (uses tmp2_)

  int n_, n_eq_, n_ineq_, n_sides_;
  DenseQpSettings settings_;
  DenseQpResult result_;

  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J_;  // n x n
  Eigen::MatrixXd R_;  // n x n, upper triangle of the leading q x q block used
  Eigen::VectorXd x_, d_, zdir_, r_, u_, s_, tmp_, tmp2_, row_norm_;
  std::vector<int> active_;      // ids of the active constraints, size n
  std::vector<char> is_active_;  // per one-sided constraint
  std::vector<int> warm_;        // active inequality sides of the last Solved result
  int num_warm_ = 0;
  int q_ = 0;
};

}  // namespace pedi
