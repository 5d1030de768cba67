#pragma once
// The scooting task transcribed into a sparse NLP (solver independent; ScootingPlanner hands it
// to Ipopt). Transcription: the semi-implicit Euler rule of the NMPC (paper eq. 16) applied per
// interval as a direct collocation defect, with piecewise-constant inputs,
//   v_{k+1} - v_k - h_k qdd(x_k, u_k) = 0,   q_{k+1} - q_k - h_k v_{k+1} = 0,
// every knot state and interval input a decision variable. It matches the per-interval
// stick/slip schedule s_k exactly (the stick row sdot_o(t_{k+1}) = 0 pins x_o over the whole
// interval), is the discretisation the TRBO NMPC tracks with, and its Jacobian is the generated
// sagittal_qdd_jac_nz non-zeros (17 per interval) plus identities; the Lagrangian Hessian is
// the generated weighted sagittal_qdd_hess_nz (4 per interval) plus the quadratic cost.
//
// Variables z = [x_0, u_0, x_1, u_1, ..., u_{N-1}, x_N] (14 + 6 per interval, 14 last).
// Rows: dynamics (14 per interval), wheel-object friction cone (2 per on-object interval),
// Coulomb law of the object-ground contact (2 per stick / 1 per slip interval), rolling on the
// moving object (1 per on-object knot), leg box |x_t - x_w| (1 per knot), periodicity (2).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "pedi/generated/param_layout.hpp"
#include "pedi/planner/scooting_problem.hpp"

namespace pedi {

class ScootingTranscription {
 public:
  explicit ScootingTranscription(const ScootingProblem& problem);

  int N() const { return N_; }
  int numVariables() const { return n_; }
  int numConstraints() const { return m_; }
  int numJacobianNonZeros() const { return static_cast<int>(jac_rows_.size()); }
  int numHessianNonZeros() const { return static_cast<int>(hes_rows_.size()); }
  int stateIndex(int k) const { return 20 * k; }       ///< offset of x_k in z
  int inputIndex(int k) const { return 20 * k + 14; }  ///< offset of u_k in z
  double dt(int k) const { return h_[k]; }
  const std::vector<bool>& slip() const { return slip_; }
  const std::vector<bool>& onObject() const { return on_; }
  const ScootingProblem& problem() const { return prob_; }

  const Eigen::VectorXd& lowerBounds() const { return zl_; }
  const Eigen::VectorXd& upperBounds() const { return zu_; }
  const Eigen::VectorXd& constraintLower() const { return gl_; }
  const Eigen::VectorXd& constraintUpper() const { return gu_; }
  /// Standing still at x_init with static forces.
  Eigen::VectorXd initialGuess() const;

  double cost(const double* z) const;
  void costGradient(const double* z, double* grad) const;
  void constraints(const double* z, double* g) const;
  /// Jacobian triplets: rows/cols fixed at construction, values in that order.
  const std::vector<int>& jacobianRows() const { return jac_rows_; }
  const std::vector<int>& jacobianCols() const { return jac_cols_; }
  void jacobianValues(const double* z, double* values) const;
  /// Lower triangle of sigma * cost Hessian + sum_i lambda_i * constraint Hessian_i.
  const std::vector<int>& hessianRows() const { return hes_rows_; }
  const std::vector<int>& hessianCols() const { return hes_cols_; }
  void hessianValues(const double* z, double sigma, const double* lambda, double* values) const;

  /// Largest violation of the bounds and rows at z.
  double maxViolation(const double* z) const;

 private:
  int addJ(int r, int c);
  int addH(int r, int c);

  ScootingProblem prob_;
  std::array<double, generated::kNumParams> p_{};
  int N_ = 0, n_ = 0, m_ = 0;
  std::vector<double> h_;
  std::vector<bool> slip_, on_;
  std::vector<int> slip_dir_;
  Eigen::VectorXd zl_, zu_, gl_, gu_;
  Eigen::Matrix<double, 6, 1> u_static_;
  // Row layout.
  std::vector<int> dyn_row_, coul_row_, cone_row_;  // per interval (-1: none)
  std::vector<int> roll_row_, box_row_;             // per knot (-1: none)
  int periodic_row_ = -1;
  std::vector<int> jac_rows_, jac_cols_, hes_rows_, hes_cols_;
  std::vector<double> jac_const_;
  std::vector<int> jac_qddx_, jac_qddu_;  // per interval: first Jacobian slot of the qdd blocks
  std::vector<int> hes_dyn_;              // per interval: first Hessian slot of the dynamics
  std::vector<int> hes_u_diag_, hes_u_off_, hes_pitch_rate_;
};

}  // namespace pedi
