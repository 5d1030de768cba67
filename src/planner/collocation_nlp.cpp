// Semi-implicit Euler collocation shared by the planners (see pedi/planner/collocation_nlp.hpp).
#include "pedi/planner/collocation_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pedi/generated/frontal.hpp"
#include "pedi/generated/sagittal.hpp"

namespace pedi {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Stack buffers of the per-interval model evaluations (the planar models are far smaller).
constexpr int kMaxQ = 16, kMaxNz = 64;
}  // namespace

// The generated planar model `prefix` (pedi/generated/<prefix>.hpp) as PlanarModelFunctions.
#define PEDI_PLANAR_MODEL_FUNCTIONS(prefix)             \
  PlanarModelFunctions PlanarModelFunctions::prefix() { \
    namespace g = generated;                            \
    PlanarModelFunctions m;                             \
    m.nq = g::prefix##_nx / 2;                          \
    m.nu = g::prefix##_nu;                              \
    m.qdd = &g::prefix##_qdd;                           \
    m.qdd_jac_nz = &g::prefix##_qdd_jac_nz;             \
    m.qdd_hess_nz = &g::prefix##_qdd_hess_nz;           \
    m.x_nnz = g::prefix##_qdd_x_nnz;                    \
    m.x_rows = g::prefix##_qdd_x_rows;                  \
    m.x_cols = g::prefix##_qdd_x_cols;                  \
    m.u_nnz = g::prefix##_qdd_u_nnz;                    \
    m.u_rows = g::prefix##_qdd_u_rows;                  \
    m.u_cols = g::prefix##_qdd_u_cols;                  \
    m.hess_nnz = g::prefix##_qdd_hess_nnz;              \
    m.hess_rows = g::prefix##_qdd_hess_rows;            \
    m.hess_cols = g::prefix##_qdd_hess_cols;            \
    return m;                                           \
  }
PEDI_PLANAR_MODEL_FUNCTIONS(sagittal)
PEDI_PLANAR_MODEL_FUNCTIONS(frontal)
#undef PEDI_PLANAR_MODEL_FUNCTIONS

CollocationNlp::CollocationNlp(const PlanarModelFunctions& model, std::vector<double> h,
                               const TrbParams& params)
    : model_(model), h_(std::move(h)) {
  if (model_.nq > kMaxQ || model_.nu > kMaxQ ||
      std::max({model_.x_nnz, model_.u_nnz, model_.hess_nnz}) > kMaxNz)
    throw std::invalid_argument("CollocationNlp: planar model larger than its buffers");
  params.toArray(p_.data());
  N_ = static_cast<int>(h_.size());
  nx_ = model_.nx();
  nu_ = model_.nu;
  n_ = (nx_ + nu_) * N_ + nx_;
  zl_.setConstant(n_, -kInf);
  zu_.setConstant(n_, kInf);
  dyn_row_.assign(N_, -1);
  jac_qddx_.assign(N_, -1);
  jac_qddu_.assign(N_, -1);
  regularisation_.R = Eigen::VectorXd::Zero(nu_);
  regularisation_.u_ref = Eigen::VectorXd::Zero(nu_);
}

int CollocationNlp::addRow(double lower, double upper) {
  row_lo_.push_back(lower);
  row_up_.push_back(upper);
  return static_cast<int>(row_lo_.size()) - 1;
}

int CollocationNlp::addJacobian(int row, int col, double constant) {
  jac_rows_.push_back(row);
  jac_cols_.push_back(col);
  jac_const_.push_back(constant);
  return static_cast<int>(jac_rows_.size()) - 1;
}

int CollocationNlp::addHessian(int row, int col) {
  hes_rows_.push_back(std::max(row, col));
  hes_cols_.push_back(std::min(row, col));
  return static_cast<int>(hes_rows_.size()) - 1;
}

void CollocationNlp::addDynamicsRows(int k) {
  const int nq = model_.nq;
  const int X = stateIndex(k), Xn = stateIndex(k + 1), U = inputIndex(k);
  const int r0 = addRow(0.0, 0.0);
  for (int i = 1; i < 2 * nq; ++i) addRow(0.0, 0.0);
  dyn_row_[k] = r0;
  for (int i = 0; i < nq; ++i) {  // velocity rows
    addJacobian(r0 + i, Xn + nq + i, 1.0);
    addJacobian(r0 + i, X + nq + i, -1.0);
  }
  jac_qddx_[k] = numJacobianNonZeros();
  for (int j = 0; j < model_.x_nnz; ++j) addJacobian(r0 + model_.x_rows[j], X + model_.x_cols[j]);
  jac_qddu_[k] = numJacobianNonZeros();
  for (int j = 0; j < model_.u_nnz; ++j) addJacobian(r0 + model_.u_rows[j], U + model_.u_cols[j]);
  for (int i = 0; i < nq; ++i) {  // position rows
    addJacobian(r0 + nq + i, Xn + i, 1.0);
    addJacobian(r0 + nq + i, X + i, -1.0);
    addJacobian(r0 + nq + i, Xn + nq + i, -h_[k]);
  }
}

void CollocationNlp::boundObjectRate(int object_rate, const IntervalSchedule& schedule,
                                     double v_max) {
  for (int k = 1; k <= N_; ++k) {
    const int v = stateIndex(k) + object_rate;
    const bool slip = schedule.slip[k - 1];
    const int d = schedule.slip_direction[k - 1];
    zl_[v] = slip && d < 0 ? -v_max : 0.0;
    zu_[v] = slip && d > 0 ? v_max : 0.0;
  }
}

void CollocationNlp::addBaseHessian() {
  hes_dyn_.assign(N_, -1);
  hes_u_diag_.assign(N_, -1);
  hes_u_off_.assign(N_, -1);
  hes_damped_.assign(N_ + 1, -1);
  for (int k = 0; k < N_; ++k) {
    const int X = stateIndex(k), U = inputIndex(k);
    hes_dyn_[k] = numHessianNonZeros();
    for (int j = 0; j < model_.hess_nnz; ++j) {
      const int r = model_.hess_rows[j], c = model_.hess_cols[j];
      addHessian(r < nx_ ? X + r : U + r - nx_, c < nx_ ? X + c : U + c - nx_);
    }
    hes_u_diag_[k] = numHessianNonZeros();
    for (int j = 0; j < nu_; ++j) addHessian(U + j, U + j);
    if (k + 1 < N_) {
      hes_u_off_[k] = numHessianNonZeros();
      for (int j = 0; j < nu_; ++j) addHessian(inputIndex(k + 1) + j, U + j);
    }
  }
  if (regularisation_.damped_rate >= 0)
    for (int k = 1; k <= N_; ++k) {
      const int c = stateIndex(k) + regularisation_.damped_rate;
      hes_damped_[k] = addHessian(c, c);
    }
}

void CollocationNlp::finishRows() {
  m_ = static_cast<int>(row_lo_.size());
  gl_ = Eigen::Map<const Eigen::VectorXd>(row_lo_.data(), m_);
  gu_ = Eigen::Map<const Eigen::VectorXd>(row_up_.data(), m_);
}

double CollocationNlp::cost(const double* z) const {
  const InputRegularisation& w = regularisation_;
  double J = taskCost(z);
  for (int k = 0; k < N_; ++k) {
    const double* u = z + inputIndex(k);
    for (int j = 0; j < nu_; ++j) {
      const double e = u[j] - w.u_ref[j];
      J += h_[k] * w.R[j] * e * e;
      if (k + 1 < N_) {
        const double d = z[inputIndex(k + 1) + j] - u[j];
        J += w.input_rate * d * d;
      }
    }
  }
  if (w.damped_rate >= 0)
    for (int k = 1; k <= N_; ++k) {
      const double v = z[stateIndex(k) + w.damped_rate];
      J += w.damped_rate_weight * h_[k - 1] * v * v;
    }
  return J;
}

void CollocationNlp::costGradient(const double* z, double* grad) const {
  const InputRegularisation& w = regularisation_;
  std::fill(grad, grad + n_, 0.0);
  for (int k = 0; k < N_; ++k) {
    const int U = inputIndex(k);
    for (int j = 0; j < nu_; ++j) {
      grad[U + j] += 2.0 * h_[k] * w.R[j] * (z[U + j] - w.u_ref[j]);
      if (k + 1 < N_) {
        const double d = z[inputIndex(k + 1) + j] - z[U + j];
        grad[inputIndex(k + 1) + j] += 2.0 * w.input_rate * d;
        grad[U + j] -= 2.0 * w.input_rate * d;
      }
    }
  }
  if (w.damped_rate >= 0)
    for (int k = 1; k <= N_; ++k) {
      const int c = stateIndex(k) + w.damped_rate;
      grad[c] += 2.0 * w.damped_rate_weight * h_[k - 1] * z[c];
    }
  addTaskCostGradient(z, grad);
}

void CollocationNlp::constraints(const double* z, double* g) const {
  const int nq = model_.nq;
  for (int k = 0; k < N_; ++k) {
    const double* x = z + stateIndex(k);
    const double* xn = z + stateIndex(k + 1);
    double qdd[kMaxQ];
    model_.qdd(x, z + inputIndex(k), p_.data(), qdd);
    const int r = dyn_row_[k];
    for (int i = 0; i < nq; ++i) {
      g[r + i] = xn[nq + i] - x[nq + i] - h_[k] * qdd[i];
      g[r + nq + i] = xn[i] - x[i] - h_[k] * xn[nq + i];
    }
  }
  taskConstraints(z, g);
}

void CollocationNlp::jacobianValues(const double* z, double* values) const {
  std::copy(jac_const_.begin(), jac_const_.end(), values);
  for (int k = 0; k < N_; ++k) {
    double qdd[kMaxQ], fx[kMaxNz], fu[kMaxNz];
    model_.qdd_jac_nz(z + stateIndex(k), z + inputIndex(k), p_.data(), qdd, fx, fu);
    for (int j = 0; j < model_.x_nnz; ++j) values[jac_qddx_[k] + j] = -h_[k] * fx[j];
    for (int j = 0; j < model_.u_nnz; ++j) values[jac_qddu_[k] + j] = -h_[k] * fu[j];
  }
  taskJacobianValues(z, values);
}

void CollocationNlp::hessianValues(const double* z, double sigma, const double* lambda,
                                   double* values) const {
  std::fill(values, values + hes_rows_.size(), 0.0);
  const InputRegularisation& w = regularisation_;
  for (int k = 0; k < N_; ++k) {
    double wq[kMaxQ], H[kMaxNz];
    for (int i = 0; i < model_.nq; ++i) wq[i] = -h_[k] * lambda[dyn_row_[k] + i];
    model_.qdd_hess_nz(z + stateIndex(k), z + inputIndex(k), p_.data(), wq, H);
    for (int j = 0; j < model_.hess_nnz; ++j) values[hes_dyn_[k] + j] += H[j];
    const int neighbours = (k > 0 ? 1 : 0) + (k + 1 < N_ ? 1 : 0);
    for (int j = 0; j < nu_; ++j)
      values[hes_u_diag_[k] + j] +=
          sigma * (2.0 * h_[k] * w.R[j] + 2.0 * w.input_rate * neighbours);
    if (hes_u_off_[k] >= 0)
      for (int j = 0; j < nu_; ++j) values[hes_u_off_[k] + j] += -sigma * 2.0 * w.input_rate;
  }
  if (w.damped_rate >= 0)
    for (int k = 1; k <= N_; ++k)
      values[hes_damped_[k]] += sigma * 2.0 * w.damped_rate_weight * h_[k - 1];
  addTaskHessianValues(z, sigma, lambda, values);
}

double CollocationNlp::maxViolation(const double* z) const {
  double v = 0.0;
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(z[i])) return kInf;
    v = std::max({v, zl_[i] - z[i], z[i] - zu_[i]});
  }
  Eigen::VectorXd g(m_);
  constraints(z, g.data());
  for (int i = 0; i < m_; ++i) v = std::max({v, gl_[i] - g[i], g[i] - gu_[i]});
  return v;
}

}  // namespace pedi
