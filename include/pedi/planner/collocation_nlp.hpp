#pragma once
// The sparse NLP that the planner's transcriptions share (solver independent; the planners hand
// it to Ipopt): a generated planar TRBO model transcribed with the semi-implicit Euler rule of
// the NMPC (paper eq. 16) as the per-interval defect, piecewise-constant inputs,
//   v_{k+1} - v_k - h_k qdd(x_k, u_k) = 0,   q_{k+1} - q_k - h_k v_{k+1} = 0,
// every knot state and interval input a decision variable, and a quadratic input
// regularisation. A task (ScootingTranscription, LateralSlideTranscription) adds its bounds,
// rows and cost terms; the dynamics rows use the generated qdd Jacobian non-zeros and the
// generated weighted qdd Hessian.
//
// Variables z = [x_0, u_0, x_1, u_1, ..., u_{N-1}, x_N] (nx + nu per interval, nx last).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "pedi/generated/param_layout.hpp"
#include "pedi/model/trb_params.hpp"
#include "pedi/planner/slide_phase.hpp"

namespace pedi {

/// A generated planar model (pedi/generated/sagittal.hpp, frontal.hpp) as the collocation uses
/// it: sizes, qdd, the non-zeros of its Jacobians and of its weighted Hessian.
struct PlanarModelFunctions {
  int nq = 0, nu = 0;
  void (*qdd)(const double* x, const double* u, const double* p, double* qdd) = nullptr;
  void (*qdd_jac_nz)(const double* x, const double* u, const double* p, double* qdd,
                     double* qdd_x_nz, double* qdd_u_nz) = nullptr;
  void (*qdd_hess_nz)(const double* x, const double* u, const double* p, const double* w,
                      double* H_nz) = nullptr;
  int x_nnz = 0;
  const int* x_rows = nullptr;
  const int* x_cols = nullptr;
  int u_nnz = 0;
  const int* u_rows = nullptr;
  const int* u_cols = nullptr;
  int hess_nnz = 0;  ///< lower triangle of the (nx + nu)^2 Hessian in z = [x; u]
  const int* hess_rows = nullptr;
  const int* hess_cols = nullptr;

  int nx() const { return 2 * nq; }
  static PlanarModelFunctions sagittal();
  static PlanarModelFunctions frontal();
};

/// Weights of the input regularisation
///   sum_k h_k (u_k - u_ref)' diag(R) (u_k - u_ref) + w_rate sum_k |u_{k+1} - u_k|^2
///   + w_damp sum_{k>=1} h_{k-1} v_damp(k)^2,
/// v_damp one rate of the state (a planar model's torso pitch or roll rate).
struct InputRegularisation {
  Eigen::VectorXd R;      ///< nu per-input weights [1/(unit^2 s)]
  Eigen::VectorXd u_ref;  ///< nu (the static input)
  double input_rate = 0.0;
  int damped_rate = -1;  ///< index into x of the damped rate; < 0: none
  double damped_rate_weight = 0.0;
};

class CollocationNlp {
 public:
  virtual ~CollocationNlp() = default;

  int N() const { return N_; }
  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int numVariables() const { return n_; }
  int numConstraints() const { return m_; }
  int numJacobianNonZeros() const { return static_cast<int>(jac_rows_.size()); }
  int numHessianNonZeros() const { return static_cast<int>(hes_rows_.size()); }
  int stateIndex(int k) const { return (nx_ + nu_) * k; }        ///< offset of x_k in z
  int inputIndex(int k) const { return (nx_ + nu_) * k + nx_; }  ///< offset of u_k in z
  double dt(int k) const { return h_[k]; }

  const Eigen::VectorXd& lowerBounds() const { return zl_; }
  const Eigen::VectorXd& upperBounds() const { return zu_; }
  const Eigen::VectorXd& constraintLower() const { return gl_; }
  const Eigen::VectorXd& constraintUpper() const { return gu_; }
  /// The task's starting point for the solver (within the bounds).
  virtual Eigen::VectorXd initialGuess() const = 0;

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

  /// Largest violation of the bounds and rows at z (infinite for a non-finite z).
  double maxViolation(const double* z) const;

 protected:
  /// Sets the sizes and the step lengths; every bound starts infinite, no row yet.
  CollocationNlp(const PlanarModelFunctions& model, std::vector<double> h, const TrbParams& params);

  int addRow(double lower, double upper);
  /// A Jacobian slot; `constant` is its value unless the task's hook overwrites it.
  int addJacobian(int row, int col, double constant = 0.0);
  /// A slot of the Hessian's lower triangle (the order of row and col does not matter).
  int addHessian(int row, int col);
  /// The 2 nq defect rows of interval k and their Jacobian pattern.
  void addDynamicsRows(int k);
  /// Bounds of the object's rate x[object_rate] at knots 1..N from the schedule (eq. 20): 0 after
  /// a stick interval, within [0, v_max] along the slip direction after a slip interval.
  void boundObjectRate(int object_rate, const IntervalSchedule& schedule, double v_max);
  /// The Hessian pattern of the dynamics and the regularisation; call once, after the last
  /// addDynamicsRows and after setting `regularisation_`, before the task's Hessian slots.
  void addBaseHessian();
  /// Copies the rows' bounds into constraintLower/Upper; call once, after the last addRow.
  void finishRows();

  /// The task's cost terms beyond the regularisation (added to cost / gradient / Hessian).
  virtual double taskCost(const double* z) const = 0;
  virtual void addTaskCostGradient(const double* z, double* grad) const = 0;
  /// The task's rows (every row that is not a dynamics defect).
  virtual void taskConstraints(const double* z, double* g) const = 0;
  /// Overwrites the task's non-constant Jacobian slots (the constant ones are already set).
  virtual void taskJacobianValues(const double* z, double* values) const = 0;
  /// Adds the task's Hessian terms (its cost curvature beyond the regularisation, its rows').
  virtual void addTaskHessianValues(const double* z, double sigma, const double* lambda,
                                    double* values) const = 0;

  PlanarModelFunctions model_;
  std::array<double, generated::kNumParams> p_{};
  int N_ = 0, nx_ = 0, nu_ = 0, n_ = 0, m_ = 0;
  std::vector<double> h_;
  Eigen::VectorXd zl_, zu_, gl_, gu_;
  InputRegularisation regularisation_;

 private:
  std::vector<double> row_lo_, row_up_;
  std::vector<int> jac_rows_, jac_cols_, hes_rows_, hes_cols_;
  std::vector<double> jac_const_;
  std::vector<int> dyn_row_;              // per interval: first defect row (-1: none yet)
  std::vector<int> jac_qddx_, jac_qddu_;  // per interval: first Jacobian slot of the qdd blocks
  std::vector<int> hes_dyn_;              // per interval: first Hessian slot of the dynamics
  std::vector<int> hes_u_diag_, hes_u_off_, hes_damped_;
};

}  // namespace pedi
