// Sparse NLP of the lateral-slide task (see pedi/planner/lateral_slide_transcription.hpp).
#include "pedi/planner/lateral_slide_transcription.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "pedi/model/trb_index.hpp"
#include "pedi/planner/frontal_hip_roll_torque.hpp"

namespace pedi {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
namespace fr = pedi::frontal;

// The hip-roll torque's variables v (frontal_hip_roll_torque.hpp) as offsets from x_k / u_k.
struct TorqueVariable {
  bool input;
  int offset;
};
std::array<TorqueVariable, 7> torqueVariables(int leg) {
  return {{{false, fr::kTorsoY},
           {false, fr::kTorsoZ},
           {false, fr::kRoll},
           {false, fr::wheelY(leg)},
           {false, fr::wheelZ(leg)},
           {true, fr::legForce(leg)},
           {true, fr::legForce(leg) + 1}}};
}
}  // namespace

LateralSlideTranscription::LateralSlideTranscription(const LateralSlideProblem& problem)
    : CollocationNlp(PlanarModelFunctions::frontal(), expandPhases(problem.phases).dt_s,
                     problem.params),
      prob_(problem),
      sched_(expandPhases(problem.phases)),
      ow_(problem.object_wheel == 0 ? 0 : 1),
      gw_(1 - ow_) {
  const TrbParams& P = prob_.params;
  const LateralSlideLimits& L = prob_.limits;
  const LateralSlideWeights& w = prob_.weights;
  const double g = P.gravity_mps2, mog = P.object_mass_kg * g;
  const Eigen::Matrix<double, 16, 1>& x0 = prob_.x_init;

  regularisation_.u_ref = Eigen::VectorXd::Zero(9);
  regularisation_.R = Eigen::VectorXd::Zero(9);
  for (int i = 0; i < 2; ++i) {
    regularisation_.u_ref[fr::legForce(i) + 1] = 0.5 * P.torso_mass_kg * g;
    regularisation_.u_ref[fr::grf(i) + 1] = (0.5 * P.torso_mass_kg + P.wheel_mass_kg) * g;
    regularisation_.R[fr::legForce(i)] = regularisation_.R[fr::legForce(i) + 1] = w.leg_force;
    regularisation_.R[fr::grf(i)] = regularisation_.R[fr::grf(i) + 1] = w.grf;
  }
  regularisation_.R[fr::kObjectFriction] = w.object_force;
  regularisation_.input_rate = w.input_rate;
  regularisation_.damped_rate = fr::kVel + fr::kRoll;
  regularisation_.damped_rate_weight = w.roll_rate;

  // ---- variable bounds
  zl_.segment<16>(0) = x0;
  zu_.segment<16>(0) = x0;
  for (int k = 1; k <= N_; ++k) {
    const int X = stateIndex(k);
    for (int i : {fr::wheelY(gw_), fr::wheelZ(gw_), fr::wheelZ(ow_)})
      zl_[X + i] = zu_[X + i] = x0[i];
    zl_[X + fr::kRoll] = -L.roll_max;
    zu_[X + fr::kRoll] = L.roll_max;
    zl_[X + fr::kVel + fr::kTorsoY] = -L.torso_speed_max;
    zu_[X + fr::kVel + fr::kTorsoY] = L.torso_speed_max;
  }
  boundObjectRate(fr::kVel + fr::kObjectY, sched_, L.object_speed_max);
  const int XN = stateIndex(N_);
  zl_.segment<8>(XN + 8).setZero();
  zu_.segment<8>(XN + 8).setZero();
  for (int i : {fr::kTorsoZ, fr::kRoll}) zl_[XN + i] = zu_[XN + i] = x0[i];  // back upright
  for (int k = 0; k < N_; ++k) {
    const int U = inputIndex(k);
    for (int i = 0; i < 2; ++i) {
      zl_.segment<2>(U + fr::legForce(i)).setConstant(-L.leg_force_max);
      zu_.segment<2>(U + fr::legForce(i)).setConstant(L.leg_force_max);
      zl_[U + fr::grf(i) + 1] = L.lambda_z_min;
      zu_[U + fr::grf(i) + 1] = L.lambda_z_max;
    }
  }

  // ---- rows and Jacobian pattern
  cone_row_.assign(N_, -1);
  coul_row_.assign(N_, -1);
  tau_row_.assign(N_, -1);
  tau_jac_.assign(N_, -1);
  const double mu_o = L.mu_object_ground;
  const int lzo = fr::grf(ow_) + 1;
  for (int k = 0; k < N_; ++k) {
    const int U = inputIndex(k), X = stateIndex(k);
    addDynamicsRows(k);
    cone_row_[k] = addRow(-kInf, 0.0);
    for (int i = 0; i < 2; ++i) {  // |lambda_y| <= mu lambda_z, rows 2i (<= 0) and 2i+1 (>= 0)
      const double mu = i == ow_ ? L.mu_wheel_object : L.mu_wheel_ground;
      const int r = i == 0 ? cone_row_[k] : addRow(-kInf, 0.0);
      addRow(0.0, kInf);
      addJacobian(r, U + fr::grf(i), 1.0);
      addJacobian(r, U + fr::grf(i) + 1, -mu);
      addJacobian(r + 1, U + fr::grf(i), 1.0);
      addJacobian(r + 1, U + fr::grf(i) + 1, mu);
    }
    if (!sched_.slip[k]) {  // stick: |f_o| <= mu_o (lambda_z + m_o g)
      const int r = addRow(-kInf, mu_o * mog);
      addRow(-mu_o * mog, kInf);
      coul_row_[k] = r;
      addJacobian(r, U + fr::kObjectFriction, 1.0);
      addJacobian(r, U + lzo, -mu_o);
      addJacobian(r + 1, U + fr::kObjectFriction, 1.0);
      addJacobian(r + 1, U + lzo, mu_o);
    } else {  // slip: f_o = -d mu_o (lambda_z + m_o g)
      const double d = sched_.slip_direction[k];
      const int r = addRow(-d * mu_o * mog, -d * mu_o * mog);
      coul_row_[k] = r;
      addJacobian(r, U + fr::kObjectFriction, 1.0);
      addJacobian(r, U + lzo, d * mu_o);
    }
    tau_row_[k] = addRow(-L.hip_roll_torque_max, L.hip_roll_torque_max);
    addRow(-L.hip_roll_torque_max, L.hip_roll_torque_max);
    tau_jac_[k] = numJacobianNonZeros();
    for (int leg = 0; leg < 2; ++leg)
      for (const TorqueVariable& v : torqueVariables(leg))
        addJacobian(tau_row_[k] + leg, (v.input ? U : X) + v.offset);
  }
  roll_row_.assign(N_ + 1, -1);
  box_row_.assign(N_ + 1, -1);
  const double stance_y[2] = {P.wheel_centre_stance_B[0].y(), P.wheel_centre_stance_B[1].y()};
  for (int k = 1; k <= N_; ++k) {
    const int X = stateIndex(k);
    roll_row_[k] = addRow(0.0, 0.0);  // the object wheel moves with the object
    addJacobian(roll_row_[k], X + fr::kVel + fr::wheelY(ow_), 1.0);
    addJacobian(roll_row_[k], X + fr::kVel + fr::kObjectY, -1.0);
    for (int i = 0; i < 2; ++i) {
      const double out = stance_y[i] > 0.0 ? 1.0 : -1.0;  // outward direction of wheel i
      const double a = stance_y[i] + out * L.wheel_reach_out_m;
      const double b = stance_y[i] - out * L.wheel_reach_in_m;
      const int r = addRow(std::min(a, b), std::max(a, b));
      if (i == 0) box_row_[k] = r;
      addJacobian(r, X + fr::wheelY(i), 1.0);
      addJacobian(r, X + fr::kTorsoY, -1.0);
      const int rz = addRow(L.torso_height_min, L.torso_height_max);
      addJacobian(rz, X + fr::kTorsoZ, 1.0);
      addJacobian(rz, X + fr::wheelZ(i), -1.0);
    }
  }
  // one row per slip phase: the commanded slide distance
  int slip_phase = 0, k0 = 0;
  for (const SlidePhase& ph : prob_.phases) {
    if (ph.slip) {
      const double D = slip_phase < static_cast<int>(prob_.slide_distances_m.size())
                           ? prob_.slide_distances_m[slip_phase]
                           : 0.0;
      const double d = ph.slip_direction >= 0 ? 1.0 : -1.0;
      const int r = addRow(d * D, d * D);
      slide_row_.push_back(r);
      slide_start_.push_back(k0);
      slide_end_.push_back(k0 + ph.intervals);
      addJacobian(r, stateIndex(k0 + ph.intervals) + fr::kObjectY, 1.0);
      addJacobian(r, stateIndex(k0) + fr::kObjectY, -1.0);
      ++slip_phase;
    }
    k0 += ph.intervals;
  }
  finishRows();

  // ---- Hessian pattern: the base, then the torque rows
  addBaseHessian();
  tau_hes_.assign(N_, -1);
  for (int k = 0; k < N_; ++k) {
    tau_hes_[k] = numHessianNonZeros();
    for (int leg = 0; leg < 2; ++leg) {
      const std::array<TorqueVariable, 7> v = torqueVariables(leg);
      for (int j = 0; j < 7; ++j) {
        const TorqueVariable& a = v[kHipRollHessianRow[j]];
        const TorqueVariable& b = v[kHipRollHessianCol[j]];
        addHessian((a.input ? inputIndex(k) : stateIndex(k)) + a.offset,
                   (b.input ? inputIndex(k) : stateIndex(k)) + b.offset);
      }
    }
  }
}

Eigen::VectorXd LateralSlideTranscription::initialGuess() const {
  Eigen::VectorXd z(numVariables());
  const double mu_o = prob_.limits.mu_object_ground;
  const double mog = prob_.params.object_mass_kg * prob_.params.gravity_mps2;
  for (int k = 0; k <= N_; ++k) z.segment<16>(stateIndex(k)) = prob_.x_init;
  for (int k = 0; k < N_; ++k) {
    Eigen::VectorXd u = regularisation_.u_ref;
    if (sched_.slip[k])
      u[fr::kObjectFriction] = -sched_.slip_direction[k] * mu_o * (u[fr::grf(ow_) + 1] + mog);
    z.segment<9>(inputIndex(k)) = u;
  }
  return z.cwiseMax(zl_).cwiseMin(zu_);
}

void LateralSlideTranscription::taskConstraints(const double* z, double* g) const {
  const LateralSlideLimits& L = prob_.limits;
  const double mu_o = L.mu_object_ground;
  const int lzo = fr::grf(ow_) + 1;
  for (int k = 0; k < N_; ++k) {
    const double* x = z + stateIndex(k);
    const double* u = z + inputIndex(k);
    for (int i = 0; i < 2; ++i) {
      const double mu = i == ow_ ? L.mu_wheel_object : L.mu_wheel_ground;
      g[cone_row_[k] + 2 * i] = u[fr::grf(i)] - mu * u[fr::grf(i) + 1];
      g[cone_row_[k] + 2 * i + 1] = u[fr::grf(i)] + mu * u[fr::grf(i) + 1];
    }
    if (!sched_.slip[k]) {
      g[coul_row_[k]] = u[fr::kObjectFriction] - mu_o * u[lzo];
      g[coul_row_[k] + 1] = u[fr::kObjectFriction] + mu_o * u[lzo];
    } else {
      g[coul_row_[k]] = u[fr::kObjectFriction] + sched_.slip_direction[k] * mu_o * u[lzo];
    }
    for (int leg = 0; leg < 2; ++leg)
      g[tau_row_[k] + leg] = frontalHipRollTorque(x, u, prob_.params, leg).tau_Nm;
  }
  for (int k = 1; k <= N_; ++k) {
    const double* x = z + stateIndex(k);
    g[roll_row_[k]] = x[fr::kVel + fr::wheelY(ow_)] - x[fr::kVel + fr::kObjectY];
    for (int i = 0; i < 2; ++i) {
      g[box_row_[k] + 2 * i] = x[fr::wheelY(i)] - x[fr::kTorsoY];
      g[box_row_[k] + 2 * i + 1] = x[fr::kTorsoZ] - x[fr::wheelZ(i)];
    }
  }
  for (size_t j = 0; j < slide_row_.size(); ++j)
    g[slide_row_[j]] =
        z[stateIndex(slide_end_[j]) + fr::kObjectY] - z[stateIndex(slide_start_[j]) + fr::kObjectY];
}

void LateralSlideTranscription::taskJacobianValues(const double* z, double* values) const {
  for (int k = 0; k < N_; ++k)
    for (int leg = 0; leg < 2; ++leg) {
      const FrontalHipRollTorque t =
          frontalHipRollTorque(z + stateIndex(k), z + inputIndex(k), prob_.params, leg);
      for (int j = 0; j < 7; ++j) values[tau_jac_[k] + 7 * leg + j] = t.gradient[j];
    }
}

void LateralSlideTranscription::addTaskHessianValues(const double* z, double, const double* lambda,
                                                     double* values) const {
  for (int k = 0; k < N_; ++k)
    for (int leg = 0; leg < 2; ++leg) {
      const double l = lambda[tau_row_[k] + leg];
      const FrontalHipRollTorque t =
          frontalHipRollTorque(z + stateIndex(k), z + inputIndex(k), prob_.params, leg);
      for (int j = 0; j < 7; ++j) values[tau_hes_[k] + 7 * leg + j] += l * t.hessian[j];
    }
}

}  // namespace pedi
