// Sparse NLP of the scooting task (see pedi/planner/scooting_transcription.hpp).
#include "pedi/planner/scooting_transcription.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pedi/generated/sagittal.hpp"
#include "pedi/model/trb_index.hpp"

namespace pedi {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
namespace sg = pedi::sagittal;
}  // namespace

int ScootingTranscription::addJ(int r, int c) {
  jac_rows_.push_back(r);
  jac_cols_.push_back(c);
  jac_const_.push_back(0.0);
  return static_cast<int>(jac_rows_.size()) - 1;
}

int ScootingTranscription::addH(int r, int c) {
  hes_rows_.push_back(std::max(r, c));
  hes_cols_.push_back(std::min(r, c));
  return static_cast<int>(hes_rows_.size()) - 1;
}

ScootingTranscription::ScootingTranscription(const ScootingProblem& problem) : prob_(problem) {
  prob_.params.toArray(p_.data());
  for (const ScootingPhase& ph : prob_.phases)
    for (int i = 0; i < ph.intervals; ++i) {
      h_.push_back(ph.duration_s / ph.intervals);
      slip_.push_back(ph.slip);
      slip_dir_.push_back(ph.slip_direction >= 0 ? 1 : -1);
      on_.push_back(ph.on_object);
    }
  N_ = static_cast<int>(h_.size());
  n_ = 20 * N_ + 14;
  const TrbParams& P = prob_.params;
  const ScootingLimits& L = prob_.limits;
  const double g = P.gravity_mps2;
  const double mog = P.object_mass_kg * g;
  const double rw = P.wheel_radius_m;
  const Eigen::Matrix<double, 14, 1>& x0 = prob_.x_init;
  u_static_ << 0.0, P.torso_mass_kg * g, 0.0, 0.0, P.totalMass() * g, 0.0;

  // ---- variable bounds
  zl_.setConstant(n_, -kInf);
  zu_.setConstant(n_, kInf);
  zl_.segment<14>(0) = x0;
  zu_.segment<14>(0) = x0;
  for (int k = 1; k <= N_; ++k) {
    const int X = stateIndex(k);
    if (on_[k - 1]) zl_[X + sg::kWheelZ] = zu_[X + sg::kWheelZ] = x0[sg::kWheelZ];
    zl_[X + sg::kTorsoZ] = x0[sg::kWheelZ] + L.torso_height_min;
    zu_[X + sg::kTorsoZ] = x0[sg::kWheelZ] + L.torso_height_max;
    zl_[X + sg::kPitch] = -L.pitch_max;
    zu_[X + sg::kPitch] = L.pitch_max;
    zl_[X + sg::kVel + sg::kTorsoX] = -L.torso_speed_max;
    zu_[X + sg::kVel + sg::kTorsoX] = L.torso_speed_max;
    const int vo = X + sg::kVel + sg::kObjectX;
    if (!slip_[k - 1]) {
      zl_[vo] = zu_[vo] = 0.0;
    } else if (slip_dir_[k - 1] > 0) {
      zl_[vo] = 0.0;
      zu_[vo] = L.object_speed_max;
    } else {
      zl_[vo] = -L.object_speed_max;
      zu_[vo] = 0.0;
    }
  }
  const int XN = stateIndex(N_);
  zl_.segment<7>(XN + 7).setZero();
  zu_.segment<7>(XN + 7).setZero();
  if (prob_.boundary == ScootingBoundary::Periodic) {
    for (int i : {sg::kTorsoZ, sg::kPitch}) zl_[XN + i] = zu_[XN + i] = x0[i];
  }
  if (prob_.target_displacement_m > 0.0)
    zl_[XN + sg::kObjectX] = zu_[XN + sg::kObjectX] =
        x0[sg::kObjectX] + prob_.target_displacement_m;
  for (int k = 0; k < N_; ++k) {
    const int U = inputIndex(k);
    zl_[U + sg::kForceX] = zl_[U + sg::kForceZ] = -L.leg_force_max;
    zu_[U + sg::kForceX] = zu_[U + sg::kForceZ] = L.leg_force_max;
    zl_[U + sg::kTorque] = -L.wheel_torque_max;
    zu_[U + sg::kTorque] = L.wheel_torque_max;
    if (on_[k]) {
      zl_[U + sg::kGrfZ] = L.lambda_z_min;
      zu_[U + sg::kGrfZ] = L.lambda_z_max;
    } else {
      zl_[U + sg::kGrfX] = zu_[U + sg::kGrfX] = 0.0;
      zl_[U + sg::kGrfZ] = zu_[U + sg::kGrfZ] = 0.0;
    }
  }

  // ---- rows and Jacobian pattern (constant entries stored, qdd slots overwritten per call)
  std::vector<double> lo, up;
  auto row = [&](double l, double u) {
    lo.push_back(l);
    up.push_back(u);
    return static_cast<int>(lo.size()) - 1;
  };
  auto J = [&](int r, int c, double v) { jac_const_[addJ(r, c)] = v; };
  dyn_row_.assign(N_, -1);
  coul_row_.assign(N_, -1);
  cone_row_.assign(N_, -1);
  jac_qddx_.assign(N_, -1);
  jac_qddu_.assign(N_, -1);
  const double mu_o = L.mu_object_ground, mu_w = L.mu_wheel_object;
  for (int k = 0; k < N_; ++k) {
    const int X = stateIndex(k), Xn = stateIndex(k + 1), U = inputIndex(k);
    const double h = h_[k];
    int r0 = -1;
    for (int i = 0; i < 14; ++i) {
      const int r = row(0.0, 0.0);
      if (i == 0) r0 = r;
    }
    dyn_row_[k] = r0;
    for (int i = 0; i < 7; ++i) {  // velocity rows
      J(r0 + i, Xn + 7 + i, 1.0);
      J(r0 + i, X + 7 + i, -1.0);
    }
    jac_qddx_[k] = static_cast<int>(jac_rows_.size());
    for (int j = 0; j < generated::sagittal_qdd_x_nnz; ++j)
      addJ(r0 + generated::sagittal_qdd_x_rows[j], X + generated::sagittal_qdd_x_cols[j]);
    jac_qddu_[k] = static_cast<int>(jac_rows_.size());
    for (int j = 0; j < generated::sagittal_qdd_u_nnz; ++j)
      addJ(r0 + generated::sagittal_qdd_u_rows[j], U + generated::sagittal_qdd_u_cols[j]);
    for (int i = 0; i < 7; ++i) {  // position rows
      J(r0 + 7 + i, Xn + i, 1.0);
      J(r0 + 7 + i, X + i, -1.0);
      J(r0 + 7 + i, Xn + 7 + i, -h);
    }
    if (on_[k]) {  // |lambda_x| <= mu_w lambda_z
      const int r = row(-kInf, 0.0);
      row(0.0, kInf);
      cone_row_[k] = r;
      J(r, U + sg::kGrfX, 1.0);
      J(r, U + sg::kGrfZ, -mu_w);
      J(r + 1, U + sg::kGrfX, 1.0);
      J(r + 1, U + sg::kGrfZ, mu_w);
    }
    if (!slip_[k]) {  // stick: |f_o| <= mu_o (lambda_z + m_o g)
      const int r = row(-kInf, mu_o * mog);
      row(-mu_o * mog, kInf);
      coul_row_[k] = r;
      J(r, U + sg::kObjectFriction, 1.0);
      J(r, U + sg::kGrfZ, -mu_o);
      J(r + 1, U + sg::kObjectFriction, 1.0);
      J(r + 1, U + sg::kGrfZ, mu_o);
    } else {  // slip: f_o = -d mu_o (lambda_z + m_o g)
      const double d = slip_dir_[k];
      const int r = row(-d * mu_o * mog, -d * mu_o * mog);
      coul_row_[k] = r;
      J(r, U + sg::kObjectFriction, 1.0);
      J(r, U + sg::kGrfZ, d * mu_o);
    }
  }
  roll_row_.assign(N_ + 1, -1);
  box_row_.assign(N_ + 1, -1);
  for (int k = 1; k <= N_; ++k) {
    const int X = stateIndex(k);
    if (on_[k - 1]) {  // rolling on the moving object: xdot_w - r_w phidot - xdot_o = 0
      const int r = row(0.0, 0.0);
      roll_row_[k] = r;
      J(r, X + 7 + sg::kWheelX, 1.0);
      J(r, X + 7 + sg::kWheelAngle, -rw);
      J(r, X + 7 + sg::kObjectX, -1.0);
    }
    const int r = row(-L.torso_offset_max, L.torso_offset_max);
    box_row_[k] = r;
    J(r, X + sg::kTorsoX, 1.0);
    J(r, X + sg::kWheelX, -1.0);
  }
  if (prob_.boundary == ScootingBoundary::Periodic) {
    periodic_row_ = row(0.0, 0.0);
    row(0.0, 0.0);
    const int X0 = stateIndex(0);
    for (int i = 0; i < 2; ++i) {
      const int body = i == 0 ? sg::kTorsoX : sg::kWheelX;
      J(periodic_row_ + i, XN + body, 1.0);
      J(periodic_row_ + i, XN + sg::kObjectX, -1.0);
      J(periodic_row_ + i, X0 + body, -1.0);
      J(periodic_row_ + i, X0 + sg::kObjectX, 1.0);
    }
  }
  m_ = static_cast<int>(lo.size());
  gl_ = Eigen::Map<const Eigen::VectorXd>(lo.data(), m_);
  gu_ = Eigen::Map<const Eigen::VectorXd>(up.data(), m_);

  // ---- Hessian pattern (lower triangle)
  hes_dyn_.assign(N_, -1);
  hes_u_diag_.assign(N_, -1);
  hes_u_off_.assign(N_, -1);
  hes_pitch_rate_.assign(N_ + 1, -1);
  for (int k = 0; k < N_; ++k) {
    const int X = stateIndex(k), U = inputIndex(k);
    hes_dyn_[k] = static_cast<int>(hes_rows_.size());
    for (int j = 0; j < generated::sagittal_qdd_hess_nnz; ++j) {
      const int r = generated::sagittal_qdd_hess_rows[j], c = generated::sagittal_qdd_hess_cols[j];
      addH(r < 14 ? X + r : U + r - 14, c < 14 ? X + c : U + c - 14);
    }
    hes_u_diag_[k] = static_cast<int>(hes_rows_.size());
    for (int j = 0; j < 6; ++j) addH(U + j, U + j);
    if (k + 1 < N_) {
      hes_u_off_[k] = static_cast<int>(hes_rows_.size());
      for (int j = 0; j < 6; ++j) addH(inputIndex(k + 1) + j, U + j);
    }
  }
  for (int k = 1; k <= N_; ++k) {
    hes_pitch_rate_[k] = static_cast<int>(hes_rows_.size());
    const int c = stateIndex(k) + 7 + sg::kPitch;
    addH(c, c);
  }
}

Eigen::VectorXd ScootingTranscription::initialGuess() const {
  Eigen::VectorXd z(n_);
  for (int k = 0; k <= N_; ++k) z.segment<14>(stateIndex(k)) = prob_.x_init;
  for (int k = 0; k < N_; ++k) {
    Eigen::Matrix<double, 6, 1> u = u_static_;
    if (!on_[k]) u[sg::kGrfX] = u[sg::kGrfZ] = 0.0;
    if (slip_[k])
      u[sg::kObjectFriction] =
          -slip_dir_[k] * prob_.limits.mu_object_ground *
          (u[sg::kGrfZ] + prob_.params.object_mass_kg * prob_.params.gravity_mps2);
    z.segment<6>(inputIndex(k)) = u;
  }
  return z.cwiseMax(zl_).cwiseMin(zu_);
}

namespace {
// Per-input weights of the regularisation.
Eigen::Matrix<double, 6, 1> inputWeights(const ScootingWeights& w) {
  Eigen::Matrix<double, 6, 1> R;
  R << w.leg_force, w.leg_force, w.wheel_torque, w.grf, w.grf, w.object_force;
  return R;
}
}  // namespace

double ScootingTranscription::cost(const double* z) const {
  const ScootingWeights& w = prob_.weights;
  const Eigen::Matrix<double, 6, 1> R = inputWeights(w);
  double J = 0.0;
  if (prob_.target_displacement_m <= 0.0)
    J -= w.displacement * (z[stateIndex(N_) + sg::kObjectX] - z[sg::kObjectX]);
  for (int k = 0; k < N_; ++k) {
    const double* u = z + inputIndex(k);
    for (int j = 0; j < 6; ++j) {
      const double e = u[j] - u_static_[j];
      J += h_[k] * R[j] * e * e;
      if (k + 1 < N_) {
        const double d = z[inputIndex(k + 1) + j] - u[j];
        J += w.input_rate * d * d;
      }
    }
  }
  for (int k = 1; k <= N_; ++k) {
    const double pr = z[stateIndex(k) + 7 + sg::kPitch];
    J += w.pitch_rate * h_[k - 1] * pr * pr;
  }
  return J;
}

void ScootingTranscription::costGradient(const double* z, double* grad) const {
  const ScootingWeights& w = prob_.weights;
  const Eigen::Matrix<double, 6, 1> R = inputWeights(w);
  std::fill(grad, grad + n_, 0.0);
  if (prob_.target_displacement_m <= 0.0) {
    grad[stateIndex(N_) + sg::kObjectX] -= w.displacement;
    grad[sg::kObjectX] += w.displacement;
  }
  for (int k = 0; k < N_; ++k) {
    const int U = inputIndex(k);
    for (int j = 0; j < 6; ++j) {
      grad[U + j] += 2.0 * h_[k] * R[j] * (z[U + j] - u_static_[j]);
      if (k + 1 < N_) {
        const double d = z[inputIndex(k + 1) + j] - z[U + j];
        grad[inputIndex(k + 1) + j] += 2.0 * w.input_rate * d;
        grad[U + j] -= 2.0 * w.input_rate * d;
      }
    }
  }
  for (int k = 1; k <= N_; ++k) {
    const int c = stateIndex(k) + 7 + sg::kPitch;
    grad[c] += 2.0 * w.pitch_rate * h_[k - 1] * z[c];
  }
}

void ScootingTranscription::constraints(const double* z, double* g) const {
  const double mu_o = prob_.limits.mu_object_ground, mu_w = prob_.limits.mu_wheel_object;
  const double rw = prob_.params.wheel_radius_m;
  for (int k = 0; k < N_; ++k) {
    const double* x = z + stateIndex(k);
    const double* xn = z + stateIndex(k + 1);
    const double* u = z + inputIndex(k);
    double qdd[7];
    generated::sagittal_qdd(x, u, p_.data(), qdd);
    const int r = dyn_row_[k];
    for (int i = 0; i < 7; ++i) {
      g[r + i] = xn[7 + i] - x[7 + i] - h_[k] * qdd[i];
      g[r + 7 + i] = xn[i] - x[i] - h_[k] * xn[7 + i];
    }
    if (cone_row_[k] >= 0) {
      g[cone_row_[k]] = u[sg::kGrfX] - mu_w * u[sg::kGrfZ];
      g[cone_row_[k] + 1] = u[sg::kGrfX] + mu_w * u[sg::kGrfZ];
    }
    if (!slip_[k]) {
      g[coul_row_[k]] = u[sg::kObjectFriction] - mu_o * u[sg::kGrfZ];
      g[coul_row_[k] + 1] = u[sg::kObjectFriction] + mu_o * u[sg::kGrfZ];
    } else {
      g[coul_row_[k]] = u[sg::kObjectFriction] + slip_dir_[k] * mu_o * u[sg::kGrfZ];
    }
  }
  for (int k = 1; k <= N_; ++k) {
    const double* x = z + stateIndex(k);
    if (roll_row_[k] >= 0)
      g[roll_row_[k]] = x[7 + sg::kWheelX] - rw * x[7 + sg::kWheelAngle] - x[7 + sg::kObjectX];
    g[box_row_[k]] = x[sg::kTorsoX] - x[sg::kWheelX];
  }
  if (periodic_row_ >= 0) {
    const double* x0 = z;
    const double* xN = z + stateIndex(N_);
    g[periodic_row_] = (xN[sg::kTorsoX] - xN[sg::kObjectX]) - (x0[sg::kTorsoX] - x0[sg::kObjectX]);
    g[periodic_row_ + 1] =
        (xN[sg::kWheelX] - xN[sg::kObjectX]) - (x0[sg::kWheelX] - x0[sg::kObjectX]);
  }
}

void ScootingTranscription::jacobianValues(const double* z, double* values) const {
  std::copy(jac_const_.begin(), jac_const_.end(), values);
  for (int k = 0; k < N_; ++k) {
    double qdd[7], fx[generated::sagittal_qdd_x_nnz], fu[generated::sagittal_qdd_u_nnz];
    generated::sagittal_qdd_jac_nz(z + stateIndex(k), z + inputIndex(k), p_.data(), qdd, fx, fu);
    for (int j = 0; j < generated::sagittal_qdd_x_nnz; ++j)
      values[jac_qddx_[k] + j] = -h_[k] * fx[j];
    for (int j = 0; j < generated::sagittal_qdd_u_nnz; ++j)
      values[jac_qddu_[k] + j] = -h_[k] * fu[j];
  }
}

void ScootingTranscription::hessianValues(const double* z, double sigma, const double* lambda,
                                          double* values) const {
  std::fill(values, values + hes_rows_.size(), 0.0);
  const ScootingWeights& w = prob_.weights;
  const Eigen::Matrix<double, 6, 1> R = inputWeights(w);
  for (int k = 0; k < N_; ++k) {
    double wq[7], H[generated::sagittal_qdd_hess_nnz];
    for (int i = 0; i < 7; ++i) wq[i] = -h_[k] * lambda[dyn_row_[k] + i];
    generated::sagittal_qdd_hess_nz(z + stateIndex(k), z + inputIndex(k), p_.data(), wq, H);
    for (int j = 0; j < generated::sagittal_qdd_hess_nnz; ++j) values[hes_dyn_[k] + j] = H[j];
    const int neighbours = (k > 0 ? 1 : 0) + (k + 1 < N_ ? 1 : 0);
    for (int j = 0; j < 6; ++j)
      values[hes_u_diag_[k] + j] = sigma * (2.0 * h_[k] * R[j] + 2.0 * w.input_rate * neighbours);
    if (hes_u_off_[k] >= 0)
      for (int j = 0; j < 6; ++j) values[hes_u_off_[k] + j] = -sigma * 2.0 * w.input_rate;
  }
  for (int k = 1; k <= N_; ++k) values[hes_pitch_rate_[k]] = sigma * 2.0 * w.pitch_rate * h_[k - 1];
}

double ScootingTranscription::maxViolation(const double* z) const {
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
