#include "pedi/qp/dense_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/finite_block.hpp"

namespace pedi {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool noNan(const Eigen::VectorXd& v) { return !v.hasNaN(); }

// |v| without overflow or underflow in the squares (rows of any magnitude).
template <class V>
double scaledNorm(const V& v) {
  const double m = v.cwiseAbs().maxCoeff();
  return m > 0.0 && std::isfinite(m) ? m * (v / m).norm() : m;
}
}  // namespace

bool DenseQpSettings::valid() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  return max_iterations >= 0 && positive(feasibility_tol) && positive(dependency_tol) &&
         dependency_tol < 1.0 && positive(optimality_tol);
}

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Solved:
      return "Solved";
    case QpStatus::Infeasible:
      return "Infeasible";
    case QpStatus::MaxIterations:
      return "MaxIterations";
    case QpStatus::NumericalFailure:
      return "NumericalFailure";
    case QpStatus::InvalidInput:
      return "InvalidInput";
  }
  return "Unknown";
}

DenseQpData::DenseQpData(int n, int n_eq, int n_ineq)
    : H(Eigen::MatrixXd::Identity(n, n)),
      g(Eigen::VectorXd::Zero(n)),
      A_eq(Eigen::MatrixXd::Zero(n_eq, n)),
      b_eq(Eigen::VectorXd::Zero(n_eq)),
      C(Eigen::MatrixXd::Zero(n_ineq, n)),
      l(Eigen::VectorXd::Constant(n_ineq, -kInf)),
      u(Eigen::VectorXd::Constant(n_ineq, kInf)),
      lb(Eigen::VectorXd::Constant(n, -kInf)),
      ub(Eigen::VectorXd::Constant(n, kInf)) {}

DenseQpSolver::DenseQpSolver(int n, int n_eq, int n_ineq, DenseQpSettings settings)
    : n_(std::max(n, 0)),
      n_eq_(std::max(n_eq, 0)),
      n_ineq_(std::max(n_ineq, 0)),
      n_sides_(2 * (n_ineq_ + n_)),
      settings_(settings),
      llt_(n_),
      J_(n_, n_),
      R_(n_, n_),
      x_(n_),
      d_(n_),
      zdir_(n_),
      r_(n_),
      u_(n_),
      s_(n_ineq_),
      tmp_(std::max(n_, n_ineq_)),
      tmp2_(n_),
      row_norm_(n_ineq_ + n_eq_),
      active_(static_cast<std::size_t>(n_), 0),
      is_active_(static_cast<std::size_t>(n_sides_), 0),
      warm_(static_cast<std::size_t>(n_), 0) {
  result_.z = Eigen::VectorXd::Zero(n_);
  result_.y = Eigen::VectorXd::Zero(n_eq_);
  result_.mu = Eigen::VectorXd::Zero(n_ineq_);
  result_.nu = Eigen::VectorXd::Zero(n_);
  J_.setZero();
  R_.setZero();
  x_.setZero();
  d_.setZero();
  zdir_.setZero();
  r_.setZero();
  u_.setZero();
  s_.setZero();
  tmp_.setZero();
  tmp2_.setZero();
  row_norm_.setOnes();
}

bool DenseQpSolver::validate(const DenseQpData& d) const {
  if (!settings_.valid()) return false;
  if (d.H.rows() != n_ || d.H.cols() != n_ || d.g.size() != n_ || d.A_eq.rows() != n_eq_ ||
      d.A_eq.cols() != n_ || d.b_eq.size() != n_eq_ || d.C.rows() != n_ineq_ || d.C.cols() != n_ ||
      d.l.size() != n_ineq_ || d.u.size() != n_ineq_ || d.lb.size() != n_ || d.ub.size() != n_) {
    return false;
  }
  if (!allFiniteEntries(d.H) || !allFiniteEntries(d.g) || !allFiniteEntries(d.A_eq) ||
      !allFiniteEntries(d.b_eq) || !allFiniteEntries(d.C)) {
    return false;
  }
  if (!noNan(d.l) || !noNan(d.u) || !noNan(d.lb) || !noNan(d.ub)) return false;
  // The factorisation reads one triangle: an asymmetric H would be solved as another matrix.
  if (n_ > 0) {
    const double h_max = d.H.cwiseAbs().maxCoeff();
    for (int j = 0; j < n_; ++j) {
      for (int i = j + 1; i < n_; ++i) {
        if (std::abs(d.H(i, j) - d.H(j, i)) > 1e-10 * h_max) return false;
      }
    }
  }
  // A lower side of +inf or an upper side of -inf is not a constraint anyone means.
  for (int i = 0; i < n_ineq_; ++i) {
    if (d.l[i] == kInf || d.u[i] == -kInf) return false;
  }
  for (int j = 0; j < n_; ++j) {
    if (d.lb[j] == kInf || d.ub[j] == -kInf) return false;
  }
  return true;
}

double DenseQpSolver::rowNorm(int k) const {
  if (k < 0) return row_norm_[n_ineq_ + (-1 - k)];
  if (k < 2 * n_ineq_) return row_norm_[k / 2];
  return 1.0;
}

double DenseQpSolver::activeOffset(const DenseQpData& d, int id) const {
  // Of the normalised row n_k / |n_k|.
  if (id < 0) return d.b_eq[-1 - id] / rowNorm(id);
  const int i = id / 2;
  const bool upper = (id & 1) != 0;
  if (id < 2 * n_ineq_) return (upper ? -d.u[i] : d.l[i]) / rowNorm(id);
  const int j = i - n_ineq_;
  return upper ? -d.ub[j] : d.lb[j];
}

double DenseQpSolver::slack(const DenseQpData& d, int k) const {
  const int i = k / 2;
  const bool upper = (k & 1) != 0;
  if (k < 2 * n_ineq_) {
    // s_ holds C x.
    if (upper) return d.u[i] == kInf ? kInf : d.u[i] - s_[i];
    return d.l[i] == -kInf ? kInf : s_[i] - d.l[i];
  }
  const int j = i - n_ineq_;
  if (upper) return d.ub[j] == kInf ? kInf : d.ub[j] - x_[j];
  return d.lb[j] == -kInf ? kInf : x_[j] - d.lb[j];
}

void DenseQpSolver::computeD(const DenseQpData& d, int k) {
  // d = J' n_k / |n_k|: the iteration works on unit rows.
  if (k < 0) {
    d_.noalias() = J_.transpose() * d.A_eq.row(-1 - k).transpose();
    d_ /= rowNorm(k);
    return;
  }
  const int i = k / 2;
  const bool upper = (k & 1) != 0;
  if (k < 2 * n_ineq_) {
    d_.noalias() = J_.transpose() * d.C.row(i).transpose();
    d_ /= rowNorm(k);
  } else {
    d_ = J_.row(i - n_ineq_).transpose();
  }
  if (upper) d_ = -d_;
}

void DenseQpSolver::rotateColumns(int j, double c, double s) {
  double* __restrict x = J_.col(j).data();
  double* __restrict y = J_.col(j + 1).data();
  for (int row = 0; row < n_; ++row) {
    const double t1 = x[row];
    const double t2 = y[row];
    x[row] = c * t1 + s * t2;
    y[row] = -s * t1 + c * t2;
  }
}

bool DenseQpSolver::addConstraint() {
  const int q = q_;
  const double full = d_.norm();
  const double tail = d_.tail(n_ - q).norm();
  if (q >= n_ || !(tail > settings_.dependency_tol * full)) return false;
  // Rotate d[q..n-1] into d[q] by Givens rotations of the columns of J (J' = J G keeps
  // J'^T H J' = I, and J'^T n = G^T d puts the rotated value in d[j-1] and zero in d[j]).
  for (int j = n_ - 1; j > q; --j) {
    const double b = d_[j];
    if (b == 0.0) continue;
    const double a = d_[j - 1];
    const double h = std::sqrt(a * a + b * b);
    d_[j - 1] = h;
    d_[j] = 0.0;
    rotateColumns(j - 1, a / h, b / h);
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
  ++q_;
  return true;
}

void DenseQpSolver::dropConstraint(int pos) {
  const int q = q_;
  const int id = active_[static_cast<std::size_t>(pos)];
  if (id >= 0) is_active_[static_cast<std::size_t>(id)] = 0;
  for (int k = pos; k < q - 1; ++k) {
    R_.col(k).head(q) = R_.col(k + 1).head(q);
    active_[static_cast<std::size_t>(k)] = active_[static_cast<std::size_t>(k + 1)];
    u_[k] = u_[k + 1];
  }
  // R is now upper Hessenberg in columns pos..q-2: restore the triangle with rotations of rows
  // (j, j+1) of R and the same rotations of columns (j, j+1) of J.
  for (int j = pos; j < q - 1; ++j) {
    const double b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double a = R_(j, j);
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h;
    const double s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q - 1; ++col) {
      const double t1 = R_(j, col);
      const double t2 = R_(j + 1, col);
      R_(j, col) = c * t1 + s * t2;
      R_(j + 1, col) = -s * t1 + c * t2;
    }
    rotateColumns(j, c, s);
  }
  R_.col(q - 1).head(q).setZero();
  u_[q - 1] = 0.0;
  --q_;
}

void DenseQpSolver::solveEqp(const DenseQpData& d) {
  // With J = [J1 J2], J1' N = R, J2' N = 0 and J' H J = I, the minimiser on the active set is
  // x = J1 R^-T b_A - J2 J2' g and its multipliers (H x + g = N u) are u = R^-1 (R^-T b_A + J1' g).
  const int q = q_;
  for (int k = 0; k < q; ++k) r_[k] = activeOffset(d, active_[static_cast<std::size_t>(k)]);
  auto alpha = r_.head(q);
  R_.topLeftCorner(q, q).transpose().triangularView<Eigen::Lower>().solveInPlace(alpha);
  tmp2_.noalias() = J_.transpose() * d.g;
  x_.noalias() = J_.leftCols(q) * alpha;
  x_.noalias() -= J_.rightCols(n_ - q) * tmp2_.tail(n_ - q);
  u_.head(q) = alpha + tmp2_.head(q);
  R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(u_.head(q));
}

const DenseQpResult& DenseQpSolver::solve(const DenseQpData& d) {
  result_.iterations = 0;
  result_.warm_started = false;
  result_.active_set_size = 0;
  if (!validate(d)) {
    finish(d, QpStatus::InvalidInput);
    return result_;
  }
  x_.setZero();
  q_ = 0;
  std::fill(is_active_.begin(), is_active_.end(), 0);
  for (int i = 0; i < n_ineq_; ++i) {
    if (d.l[i] > d.u[i]) {
      finish(d, QpStatus::Infeasible);
      return result_;
    }
  }
  for (int j = 0; j < n_; ++j) {
    if (d.lb[j] > d.ub[j]) {
      finish(d, QpStatus::Infeasible);
      return result_;
    }
  }
  for (int i = 0; i < n_ineq_; ++i) row_norm_[i] = std::max(scaledNorm(d.C.row(i)), 1e-300);
  for (int i = 0; i < n_eq_; ++i) {
    row_norm_[n_ineq_ + i] = std::max(scaledNorm(d.A_eq.row(i)), 1e-300);
  }

  llt_.compute(d.H);
  if (llt_.info() != Eigen::Success) {
    finish(d, QpStatus::NumericalFailure);
    return result_;
  }
  J_.setIdentity();
  llt_.matrixU().solveInPlace(J_);  // J = L^-T
  if (!allFiniteEntries(J_)) {
    finish(d, QpStatus::NumericalFailure);
    return result_;
  }
  R_.setZero();
  u_.setZero();

  // Equalities first; linearly dependent ones are checked for consistency below.
  bool any_dependent_eq = false;
  for (int i = 0; i < n_eq_; ++i) {
    computeD(d, -1 - i);
    if (addConstraint()) {
      active_[static_cast<std::size_t>(q_ - 1)] = -1 - i;
    } else {
      any_dependent_eq = true;
    }
  }
  // Warm start: the previous active inequality sides (those still independent and finite).
  const bool warm = settings_.warm_start && num_warm_ > 0;
  if (warm) {
    result_.warm_started = true;
    for (int w = 0; w < num_warm_; ++w) {
      const int k = warm_[static_cast<std::size_t>(w)];
      if (!std::isfinite(activeOffset(d, k))) continue;
      computeD(d, k);
      if (addConstraint()) {
        active_[static_cast<std::size_t>(q_ - 1)] = k;
        is_active_[static_cast<std::size_t>(k)] = 1;
      }
    }
  }
  solveEqp(d);
  if (any_dependent_eq) {
    for (int i = 0; i < n_eq_; ++i) {
      const double res = d.A_eq.row(i).dot(x_) - d.b_eq[i];
      if (std::abs(res) > settings_.feasibility_tol * row_norm_[n_ineq_ + i]) {
        finish(d, QpStatus::Infeasible);
        return result_;
      }
    }
  }
  if (warm) {
    // Restore dual feasibility: drop the most negative inequality multiplier until none is left.
    while (true) {
      int worst = -1;
      double most_negative = 0.0;
      for (int k = 0; k < q_; ++k) {
        if (active_[static_cast<std::size_t>(k)] >= 0 && u_[k] < most_negative) {
          most_negative = u_[k];
          worst = k;
        }
      }
      if (worst < 0) break;
      if (++result_.iterations > settings_.max_iterations) {
        finish(d, QpStatus::MaxIterations);
        return result_;
      }
      dropConstraint(worst);
      solveEqp(d);
    }
  }

  // Goldfarb-Idnani dual iterations: add the most violated constraint until none is violated.
  while (true) {
    s_.noalias() = d.C * x_;
    int p = -1;
    double worst = -settings_.feasibility_tol;
    for (int k = 0; k < n_sides_; ++k) {
      if (is_active_[static_cast<std::size_t>(k)]) continue;
      const double s = slack(d, k);
      if (s == kInf) continue;
      const double v = s / rowNorm(k);
      if (v < worst) {
        worst = v;
        p = k;
      }
    }
    if (p < 0) {
      finish(d, QpStatus::Solved);
      return result_;
    }
    double sp = slack(d, p) / rowNorm(p);
    double up = 0.0;
    while (true) {
      if (++result_.iterations > settings_.max_iterations) {
        finish(d, QpStatus::MaxIterations);
        return result_;
      }
      const int q = q_;
      computeD(d, p);
      zdir_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
      const double zn = d_.tail(n_ - q).squaredNorm();
      r_.head(q) = d_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      // Largest dual step that keeps the active inequality multipliers nonnegative.
      double t1 = kInf;
      int block = -1;
      for (int k = 0; k < q; ++k) {
        if (active_[static_cast<std::size_t>(k)] >= 0 && r_[k] > 0.0) {
          const double ratio = u_[k] / r_[k];
          if (ratio < t1) {
            t1 = ratio;
            block = k;
          }
        }
      }
      const bool independent = std::sqrt(zn) > settings_.dependency_tol * d_.norm();
      const double t2 = independent ? -sp / zn : kInf;
      const double t = std::min(t1, t2);
      if (t == kInf) {
        finish(d, QpStatus::Infeasible);
        return result_;
      }
      if (!std::isfinite(t)) {
        finish(d, QpStatus::NumericalFailure);
        return result_;
      }
      u_.head(q) -= t * r_.head(q);
      up += t;
      if (!independent) {
        u_[block] = 0.0;
        dropConstraint(block);
        continue;
      }
      x_ += t * zdir_;
      sp += t * zn;
      if (t2 <= t1) {
        if (!addConstraint()) {
          finish(d, QpStatus::NumericalFailure);
          return result_;
        }
        active_[static_cast<std::size_t>(q_ - 1)] = p;
        u_[q_ - 1] = up;
        is_active_[static_cast<std::size_t>(p)] = 1;
        break;
      }
      u_[block] = 0.0;
      dropConstraint(block);
    }
  }
}

void DenseQpSolver::finish(const DenseQpData& d, QpStatus status) {
  result_.active_set_size = q_;
  if (status == QpStatus::InvalidInput) {
    result_.status = status;
    result_.z.setZero();
    result_.y.setZero();
    result_.mu.setZero();
    result_.nu.setZero();
    result_.objective = kInf;
    result_.primal_residual = kInf;
    result_.dual_residual = kInf;
    result_.complementarity = kInf;
    num_warm_ = 0;
    return;
  }
  if (status == QpStatus::Solved) {
    // Active bounds hold exactly (e.g. a variable fixed by lb == ub reads as that value).
    for (int k = 0; k < q_; ++k) {
      const int id = active_[static_cast<std::size_t>(k)];
      if (id < 2 * n_ineq_) continue;
      const int j = id / 2 - n_ineq_;
      x_[j] = (id & 1) ? d.ub[j] : d.lb[j];
    }
  }
  result_.z = x_;
  result_.y.setZero();
  result_.mu.setZero();
  result_.nu.setZero();
  for (int k = 0; k < q_; ++k) {
    const int id = active_[static_cast<std::size_t>(k)];
    const double val = u_[k] / rowNorm(id);  // back from the unit row to the row as given
    if (id < 0) {
      result_.y[-1 - id] = -val;
    } else if (id < 2 * n_ineq_) {
      result_.mu[id / 2] += (id & 1) ? val : -val;
    } else {
      result_.nu[id / 2 - n_ineq_] += (id & 1) ? val : -val;
    }
  }
  const bool confirmed = kktHolds(d);
  if (status == QpStatus::Solved && !confirmed) status = QpStatus::NumericalFailure;
  result_.status = status;

  if (status == QpStatus::Solved) {
    num_warm_ = 0;
    for (int k = 0; k < q_; ++k) {
      const int id = active_[static_cast<std::size_t>(k)];
      if (id >= 0) warm_[static_cast<std::size_t>(num_warm_++)] = id;
    }
  } else {
    num_warm_ = 0;
  }
}

// Fills the residuals of the result and says whether they would confirm a solution (the tolerances
// of DenseQpSolver::solve()); NaN anywhere fails.
bool DenseQpSolver::kktHolds(const DenseQpData& d) {
  const Eigen::VectorXd& x = result_.z;
  auto work = tmp_.head(n_);
  // Stationarity, with the size of its largest term as the scale.
  tmp2_.noalias() = d.H * x;
  double scale = n_ > 0 ? tmp2_.lpNorm<Eigen::Infinity>() : 0.0;
  result_.objective = 0.5 * x.dot(tmp2_) + d.g.dot(x);
  tmp2_ += d.g;
  work.noalias() = d.A_eq.transpose() * result_.y;
  tmp2_ += work;
  if (n_ > 0) {
    scale = std::max({scale, d.g.lpNorm<Eigen::Infinity>(), work.lpNorm<Eigen::Infinity>(),
                      result_.nu.lpNorm<Eigen::Infinity>()});
  }
  work.noalias() = d.C.transpose() * result_.mu;
  tmp2_ += work;
  tmp2_ += result_.nu;
  if (n_ > 0) scale = std::max(scale, work.lpNorm<Eigen::Infinity>());
  result_.dual_residual = n_ > 0 ? tmp2_.lpNorm<Eigen::Infinity>() : 0.0;

  // Primal violation and complementarity: raw for the result, per unit row for the check.
  double primal = 0.0, compl_ = 0.0, primal_unit = 0.0, gap_unit = 0.0;
  const auto side = [&](double m, double upper_slack, double lower_slack, double norm) {
    if (m > 0.0) {
      compl_ = std::max(compl_, std::abs(m * upper_slack));
      gap_unit = std::max(gap_unit, std::abs(upper_slack) / norm);
    }
    if (m < 0.0) {
      compl_ = std::max(compl_, std::abs(m * lower_slack));
      gap_unit = std::max(gap_unit, std::abs(lower_slack) / norm);
    }
  };
  for (int i = 0; i < n_eq_; ++i) {
    const double r = std::abs(d.A_eq.row(i).dot(x) - d.b_eq[i]);
    primal = std::max(primal, r);
    primal_unit = std::max(primal_unit, r / row_norm_[n_ineq_ + i]);
  }
  for (int i = 0; i < n_ineq_; ++i) {
    const double cx = d.C.row(i).dot(x);
    const double v = std::max(d.l[i] - cx, cx - d.u[i]);
    primal = std::max(primal, v);
    primal_unit = std::max(primal_unit, v / row_norm_[i]);
    side(result_.mu[i], d.u[i] - cx, cx - d.l[i], row_norm_[i]);
  }
  for (int j = 0; j < n_; ++j) {
    const double v = std::max(d.lb[j] - x[j], x[j] - d.ub[j]);
    primal = std::max(primal, v);
    primal_unit = std::max(primal_unit, v);
    side(result_.nu[j], d.ub[j] - x[j], x[j] - d.lb[j], 1.0);
  }
  result_.primal_residual = primal;
  result_.complementarity = compl_;

  const double feas =
      settings_.feasibility_tol * std::max(1.0, n_ > 0 ? x.lpNorm<Eigen::Infinity>() : 0.0);
  return primal_unit <= feas && gap_unit <= feas &&
         result_.dual_residual <= settings_.optimality_tol * (1.0 + scale);
}

}  // namespace pedi
