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

ScootingTranscription::ScootingTranscription(const ScootingProblem& problem)
    : CollocationNlp(PlanarModelFunctions::sagittal(), expandPhases(problem.phases).dt_s,
                     problem.params),
      prob_(problem) {
  const IntervalSchedule sched = expandPhases(prob_.phases);
  slip_ = sched.slip;
  slip_dir_ = sched.slip_direction;
  on_ = sched.on_object;
  const TrbParams& P = prob_.params;
  const ScootingLimits& L = prob_.limits;
  const double g = P.gravity_mps2;
  const double mog = P.object_mass_kg * g;
  const double rw = P.wheel_radius_m;
  const Eigen::Matrix<double, 14, 1>& x0 = prob_.x_init;
  const ScootingWeights& w = prob_.weights;
  regularisation_.u_ref.resize(6);
  regularisation_.u_ref << 0.0, P.torso_mass_kg * g, 0.0, 0.0, P.totalMass() * g, 0.0;
  regularisation_.R.resize(6);
  regularisation_.R << w.leg_force, w.leg_force, w.wheel_torque, w.grf, w.grf, w.object_force;
  regularisation_.input_rate = w.input_rate;
  regularisation_.damped_rate = sg::kVel + sg::kPitch;
  regularisation_.damped_rate_weight = w.pitch_rate;

  // ---- variable bounds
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
  }
  boundObjectRate(sg::kVel + sg::kObjectX, sched, L.object_speed_max);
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

  // ---- rows and Jacobian pattern (all task rows are linear: constant entries)
  auto row = [&](double l, double u) { return addRow(l, u); };
  auto J = [&](int r, int c, double v) { addJacobian(r, c, v); };
  coul_row_.assign(N_, -1);
  cone_row_.assign(N_, -1);
  const double mu_o = L.mu_object_ground, mu_w = L.mu_wheel_object;
  for (int k = 0; k < N_; ++k) {
    const int U = inputIndex(k);
    addDynamicsRows(k);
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
  finishRows();
  addBaseHessian();
}

Eigen::VectorXd ScootingTranscription::initialGuess() const {
  Eigen::VectorXd z(n_);
  for (int k = 0; k <= N_; ++k) z.segment<14>(stateIndex(k)) = prob_.x_init;
  for (int k = 0; k < N_; ++k) {
    Eigen::Matrix<double, 6, 1> u = regularisation_.u_ref;
    if (!on_[k]) u[sg::kGrfX] = u[sg::kGrfZ] = 0.0;
    if (slip_[k])
      u[sg::kObjectFriction] =
          -slip_dir_[k] * prob_.limits.mu_object_ground *
          (u[sg::kGrfZ] + prob_.params.object_mass_kg * prob_.params.gravity_mps2);
    z.segment<6>(inputIndex(k)) = u;
  }
  return z.cwiseMax(zl_).cwiseMin(zu_);
}

double ScootingTranscription::taskCost(const double* z) const {
  if (prob_.target_displacement_m > 0.0) return 0.0;
  return -prob_.weights.displacement * (z[stateIndex(N_) + sg::kObjectX] - z[sg::kObjectX]);
}

void ScootingTranscription::addTaskCostGradient(const double*, double* grad) const {
  if (prob_.target_displacement_m > 0.0) return;
  grad[stateIndex(N_) + sg::kObjectX] -= prob_.weights.displacement;
  grad[sg::kObjectX] += prob_.weights.displacement;
}

void ScootingTranscription::taskConstraints(const double* z, double* g) const {
  const double mu_o = prob_.limits.mu_object_ground, mu_w = prob_.limits.mu_wheel_object;
  const double rw = prob_.params.wheel_radius_m;
  for (int k = 0; k < N_; ++k) {
    const double* u = z + inputIndex(k);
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

}  // namespace pedi
