#include "pedi/nmpc/nmpc.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/finite_block.hpp"
#include "pedi/generated/trb.hpp"
#include "pedi/generated/trbo1d.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/model/trb_model.hpp"
#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

namespace pedi {

namespace {
using Clock = std::chrono::steady_clock;
using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace g = generated;
constexpr double kInf = std::numeric_limits<double>::infinity();

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

const char* toString(NmpcStatus s) {
  switch (s) {
    case NmpcStatus::Solved:
      return "Solved";
    case NmpcStatus::MaxIterations:
      return "MaxIterations";
    case NmpcStatus::TimeLimit:
      return "TimeLimit";
    case NmpcStatus::RtiStep:
      return "RtiStep";
    case NmpcStatus::Infeasible:
      return "Infeasible";
    case NmpcStatus::NumericalFailure:
      return "NumericalFailure";
    case NmpcStatus::InvalidState:
      return "InvalidState";
    case NmpcStatus::InvalidReference:
      return "InvalidReference";
    case NmpcStatus::InvalidSchedule:
      return "InvalidSchedule";
    case NmpcStatus::NotPrepared:
      return "NotPrepared";
    case NmpcStatus::CommandOutOfLimits:
      return "CommandOutOfLimits";
  }
  return "Unknown";
}

// ---------------------------------------------------------------------------------------------
Nmpc::Nmpc(const TrbParams& params, const NmpcConfig& config) : params_(params), cfg_(config) {
  cfg_.validate();
  params_.validate();
  const bool trbo = cfg_.model == NmpcModel::Trbo1d;
  nx_ = trbo ? trbo1d::kNx : trb::kNx;
  nu_ = trbo ? trbo1d::kNu : trb::kNu;
  const int N = cfg_.horizon;
  const int nq = nx_ / 2;

  // weights (paper notation, squared norms)
  const NmpcWeights& w = cfg_.weights;
  q_diag_.setZero(nx_);
  r_diag_.setZero(nu_);
  if (w.Q_diag.size() == nx_) {
    q_diag_ = w.Q_diag;
  } else {
    auto setq = [&](int i, double pos, double vel) {
      q_diag_[i] = pos;
      q_diag_[nq + i] = vel;
    };
    for (int a = 0; a < 2; ++a) setq(trb::kTorsoPos + a, w.torso_pos_xy, w.torso_vel_xy);
    setq(trb::kTorsoPos + 2, w.torso_pos_z, w.torso_vel_z);
    for (int a = 0; a < 2; ++a)
      setq(trb::kTorsoEuler + a, w.torso_roll_pitch, w.torso_rate_roll_pitch);
    setq(trb::kTorsoEuler + 2, w.torso_yaw, w.torso_rate_yaw);
    for (int i = 0; i < 2; ++i) {
      for (int a = 0; a < 2; ++a) setq(trb::wheelPos(i) + a, w.wheel_pos_xy, w.wheel_vel);
      setq(trb::wheelPos(i) + 2, w.wheel_pos_z, w.wheel_vel);
      setq(trb::wheelAngle(i), w.wheel_angle, w.wheel_spin_rate);
    }
    if (trbo) setq(trbo1d::kObjectPos, w.object_pos, w.object_vel);
  }
  if (w.R_diag.size() == nu_) {
    r_diag_ = w.R_diag;
  } else {
    for (int i = 0; i < 2; ++i) {
      r_diag_.segment<3>(trb::legForce(i)).setConstant(w.leg_force);
      r_diag_[trb::wheelTorque(i)] = w.wheel_torque;
      r_diag_.segment<3>(trb::grf(i)).setConstant(w.grf);
    }
    if (trbo) r_diag_[trbo1d::kObjectFriction] = w.object_force;
  }

  model_ = std::make_shared<NmpcStageModel>(params_, cfg_);
  problem_ = std::make_unique<ocp::OcpProblem>(N, model_);
  buildTerminalWeight();

  ocp::OcpProblem& P = *problem_;
  // OcpProblem's cost is 1/2 dx'Q dx: pass twice the paper weights.
  P.setStageWeights(MatrixXd(2.0 * q_diag_.asDiagonal()), MatrixXd(2.0 * r_diag_.asDiagonal()));
  P.setTerminalWeight(2.0 * term_.S);
  P.setStateReference(term_.x_nominal);
  for (int k = 0; k < N; ++k) P.cost[k].u_ref = term_.u_nominal;
  VectorXd lb = VectorXd::Constant(nu_, -kInf), ub = VectorXd::Constant(nu_, kInf);
  for (int i = 0; i < 2; ++i) {
    lb.segment<3>(trb::legForce(i)).setConstant(-cfg_.limits.leg_force_max);
    ub.segment<3>(trb::legForce(i)).setConstant(cfg_.limits.leg_force_max);
    lb[trb::wheelTorque(i)] = -cfg_.limits.wheel_torque_max;
    ub[trb::wheelTorque(i)] = cfg_.limits.wheel_torque_max;
  }
  P.setInputBounds(lb, ub);
  P.x0 = term_.x_nominal;

  if (cfg_.backend == ocp::SolverBackend::RiccatiIpm) {
    ocp::RiccatiIpmOptions o = cfg_.riccati;
    o.max_iterations = cfg_.max_iterations;
    o.tol = cfg_.tol;
    o.time_limit_s = cfg_.time_limit_s;
    solver_ = std::make_unique<ocp::RiccatiIpmSolver>(P, o);
  } else {
    ocp::IpoptOcpOptions o = cfg_.ipopt;
    o.max_iterations = cfg_.max_iterations;
    o.tol = cfg_.tol;
    o.time_limit_s = cfg_.time_limit_s;
    solver_ = std::make_unique<ocp::IpoptOcpSolver>(P, o);
  }

  sol_.u0 = term_.u_nominal;
  sol_.x.assign(N + 1, term_.x_nominal);
  sol_.u.assign(N, term_.u_nominal);
  plan_x_ = sol_.x;
  plan_u_ = sol_.u;
  guess_.resize(P);
  stage0_rows_.setZero(model_->maxInequalities(0));
}

Nmpc::~Nmpc() = default;

// Terminal weight: DARE of the stance linearisation with the contact equalities eliminated and a
// discount gamma (docs/nmpc.md, "Terminal weight").
void Nmpc::buildTerminalWeight() {
  const bool trbo = cfg_.model == NmpcModel::Trbo1d;
  const int nq = nx_ / 2;
  // nominal stance
  const Eigen::Matrix<double, trb::kNx, 1> xs = trbStandingState(params_);
  VectorXd x = VectorXd::Zero(nx_);
  x.head(trb::kNq) = xs.head(trb::kNq);
  x.segment(nq, trb::kNq) = xs.tail(trb::kNq);
  // stance flags: TRBO wheels on the object as TrbParams says
  std::array<double, g::kNumParams> p{};
  params_.toArray(p.data());
  // equilibrium input: qdd is affine in u; minimum-norm u with qdd(x, u) = 0
  VectorXd u0 = VectorXd::Zero(nu_), a0(nq), qdd(nq);
  MatrixXd Jx(nq, nx_), Ju(nq, nu_);
  if (trbo)
    g::trbo1d_qdd_jac(x.data(), u0.data(), p.data(), a0.data(), Jx.data(), Ju.data());
  else
    g::trb_qdd_jac(x.data(), u0.data(), p.data(), a0.data(), Jx.data(), Ju.data());
  VectorXd u = Ju.completeOrthogonalDecomposition().solve(-a0);
  term_.x_nominal = x;
  term_.u_nominal = u;

  // linearisation
  MatrixXd A(nx_, nx_), B(nx_, nu_);
  VectorXd xn(nx_);
  if (trbo)
    g::trbo1d_step_jac(x.data(), u.data(), p.data(), cfg_.dt, xn.data(), A.data(), B.data());
  else
    g::trb_step_jac(x.data(), u.data(), p.data(), cfg_.dt, xn.data(), A.data(), B.data());
  const int mc = 6 + (trbo ? 1 : 0);
  MatrixXd Cx = MatrixXd::Zero(mc, nx_), Cu = MatrixXd::Zero(mc, nu_);
  {
    VectorXd acc(6);
    MatrixXd ax(6, nx_), au(6, nu_);
    if (trbo)
      g::trbo1d_contact_acc_jac(x.data(), u.data(), p.data(), acc.data(), ax.data(), au.data());
    else
      g::trb_contact_acc_jac(x.data(), u.data(), p.data(), acc.data(), ax.data(), au.data());
    Cx.topRows(6) = ax;
    Cu.topRows(6) = au;
    if (trbo) {  // stick: sdot_o(t+dt) = 0
      const double mo = params_.object_mass_kg, dt = cfg_.dt;
      Cx(6, nq + trbo1d::kObjectPos) = 1.0;
      Cu(6, trbo1d::kObjectFriction) = dt / mo;
      for (int i = 0; i < 2; ++i)
        if (params_.wheel_on_object[i])
          for (int a = 0; a < 3; ++a) Cu(6, trb::grf(i) + a) = -dt * params_.object_axis_W[a] / mo;
    }
  }
  Eigen::JacobiSVD<MatrixXd> svd(Cu, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int rank = static_cast<int>(svd.rank());
  term_.K0 = -svd.solve(Cx);
  term_.Z = svd.matrixV().rightCols(nu_ - rank);
  const MatrixXd Q = q_diag_.asDiagonal();
  const MatrixXd R = r_diag_.asDiagonal();
  const double sg = std::sqrt(cfg_.dare_discount);
  term_.A = sg * (A + B * term_.K0);
  term_.B = sg * (B * term_.Z);
  term_.Q = Q + term_.K0.transpose() * R * term_.K0;
  term_.Q = 0.5 * (term_.Q + term_.Q.transpose()).eval();
  term_.R = term_.Z.transpose() * R * term_.Z;
  term_.R = 0.5 * (term_.R + term_.R.transpose()).eval();
  term_.M = term_.K0.transpose() * R * term_.Z;
  term_.dare = solveDare(term_.A, term_.B, term_.Q, term_.R, term_.M);
  if (term_.dare.converged && term_.dare.P.allFinite()) {
    term_.P = term_.dare.P;
  } else {
    term_.P = Q;  // documented fallback: the stage weight
  }
  term_.S = cfg_.terminal_scale * term_.P;
}

// ---------------------------------------------------------------------------------------------
NmpcReference Nmpc::makeReference() const {
  NmpcReference r;
  r.x.assign(cfg_.horizon + 1, term_.x_nominal);
  r.u.assign(cfg_.horizon, term_.u_nominal);
  return r;
}

bool Nmpc::fillVelocityReference(const Eigen::Ref<const VectorXd>& x0, double v, double w,
                                 NmpcReference& ref) const {
  const int N = cfg_.horizon, nq = nx_ / 2;
  if (x0.size() != nx_ || !x0.allFinite() || !std::isfinite(v) || !std::isfinite(w) ||
      static_cast<int>(ref.x.size()) != N + 1 || static_cast<int>(ref.u.size()) != N)
    return false;
  for (const VectorXd& xr : ref.x)
    if (xr.size() != nx_) return false;
  for (const VectorXd& ur : ref.u)
    if (ur.size() != nu_) return false;
  const double yaw0 = x0[trb::kTorsoEuler + 2];
  const double px = x0[trb::kTorsoPos], py = x0[trb::kTorsoPos + 1];
  const double rw = params_.wheel_radius_m;
  for (int k = 0; k <= N; ++k) {
    const double t = k * cfg_.dt, yaw = yaw0 + w * t;
    Eigen::Vector2d p;
    if (std::abs(w) < 1e-9)
      p = Eigen::Vector2d(px + v * t * std::cos(yaw0), py + v * t * std::sin(yaw0));
    else
      p = Eigen::Vector2d(px + v / w * (std::sin(yaw) - std::sin(yaw0)),
                          py - v / w * (std::cos(yaw) - std::cos(yaw0)));
    const Eigen::Matrix<double, trb::kNx, 1> xs = trbStandingState(params_, yaw, p);
    VectorXd& xr = ref.x[k];
    xr.head(trb::kNq) = xs.head(trb::kNq);
    xr.segment(nq, trb::kNq).setZero();
    const Eigen::Vector3d vt(v * std::cos(yaw), v * std::sin(yaw), 0.0);
    const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
    xr.segment<3>(nq + trb::kTorsoPos) = vt;
    xr[nq + trb::kTorsoEuler + 2] = w;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d r = xs.segment<3>(trb::wheelPos(i)) - xs.segment<3>(trb::kTorsoPos);
      const Eigen::Vector3d vw = vt + Eigen::Vector3d(0, 0, w).cross(r);
      xr.segment<3>(nq + trb::wheelPos(i)) = vw;
      const double spin = vw.dot(heading) / rw;
      xr[nq + trb::wheelAngle(i)] = spin;
      xr[trb::wheelAngle(i)] = x0[trb::wheelAngle(i)] + spin * t;
    }
    if (nx_ == trbo1d::kNx) {
      xr[trbo1d::kObjectPos] = x0[trbo1d::kObjectPos];
      xr[nq + trbo1d::kObjectPos] = 0.0;
    }
  }
  for (int k = 0; k < N; ++k) ref.u[k] = term_.u_nominal;
  return true;
}

// ---------------------------------------------------------------------------------------------
NmpcStatus Nmpc::checkSchedule(const ContactSchedule& s, const char** why) const {
  auto bad = [&](const char* msg) {
    if (why) *why = msg;
    return NmpcStatus::InvalidSchedule;
  };
  if (s.size() != cfg_.horizon) return bad("schedule size differs from the horizon");
  const bool trbo = cfg_.model == NmpcModel::Trbo1d;
  for (int k = 0; k < s.size(); ++k) {
    const StageMode& m = s[k];
    for (int i = 0; i < 2; ++i)
      if (static_cast<int>(m.wheel[i]) > 2) return bad("unknown wheel mode");
    if (static_cast<int>(m.object) > 1) return bad("unknown object mode");
    if (m.wheel[0] == ContactMode::Swing && m.wheel[1] == ContactMode::Swing)
      return bad("both wheels in swing (no support)");
    if (m.slide_direction != 1 && m.slide_direction != -1)
      return bad("slide direction must be +1 or -1");
    if (!trbo && m.object == ObjectMode::Slip) return bad("object slip needs the TRBO-1D model");
    if (trbo && m.object == ObjectMode::Slip && m.wheel[0] != ContactMode::Object &&
        m.wheel[1] != ContactMode::Object)
      return bad("object slip without a wheel on the object is infeasible");
  }
  if (why) *why = "";
  return NmpcStatus::Solved;
}

bool Nmpc::checkReference(const NmpcReference& r) const {
  const int N = cfg_.horizon;
  if (static_cast<int>(r.x.size()) != N + 1 || static_cast<int>(r.u.size()) != N) return false;
  for (const auto& v : r.x)
    if (v.size() != nx_ || !v.allFinite()) return false;
  for (const auto& v : r.u)
    if (v.size() != nu_ || !v.allFinite()) return false;
  return true;
}

void Nmpc::loadProblem(const NmpcReference& ref, const ContactSchedule& schedule) {
  model_->setSchedule(schedule);
  ocp::OcpProblem& P = *problem_;
  for (int k = 0; k <= cfg_.horizon; ++k) {
    P.cost[k].x_ref = ref.x[k];
    if (k < cfg_.horizon) P.cost[k].u_ref = ref.u[k];
  }
}

void Nmpc::applyWarmStart() {
  sol_.stats.warm_started = false;
  if (!have_solution_ || cfg_.warm_start == NmpcWarmStart::Cold) {
    solver_->reset();
    return;
  }
  if (cfg_.warm_start == NmpcWarmStart::Shift) {
    // Shift the primal-dual solution one stage ourselves: the solvers' shift() gives the last
    // stage the terminal stage's (unrelated) inequality multipliers, which costs iterations.
    // Stage N-1 keeps its own values (the schedule repeats its last mode); rows keep their order
    // across the shift (NmpcStageModel lists the k >= 1-only rows last).
    const ocp::OcpSolution& s = solver_->solution();
    const int N = cfg_.horizon;
    auto copyHead = [](Eigen::VectorXd& dst, const Eigen::VectorXd& src) {
      const Eigen::Index n = std::min(dst.size(), src.size());
      dst.head(n) = src.head(n);
      dst.tail(dst.size() - n).setZero();
    };
    for (int k = 0; k <= N; ++k) {
      const int j = k < N - 1 ? k + 1 : k;  // source stage
      guess_.x[k] = s.x[std::min(k + 1, N)];
      guess_.lam[k] = s.lam[std::min(k + 1, N)];
      copyHead(guess_.mu[k], s.mu[j]);
      copyHead(guess_.z[k], s.z[j]);
      guess_.z_x_lb[k] = s.z_x_lb[std::min(k + 1, N)];
      guess_.z_x_ub[k] = s.z_x_ub[std::min(k + 1, N)];
      if (k < N) {
        guess_.u[k] = s.u[j];
        guess_.z_u_lb[k] = s.z_u_lb[j];
        guess_.z_u_ub[k] = s.z_u_ub[j];
      }
    }
    solver_->setInitialGuess(guess_);
    solver_->markGuessShifted();
  }
  sol_.stats.warm_started = true;
}

void Nmpc::copySolution(NmpcStatus status, const char* why) {
  const ocp::OcpSolution& s = solver_->solution();
  const int N = cfg_.horizon;
  for (int k = 0; k <= N; ++k) sol_.x[k] = s.x[k];
  for (int k = 0; k < N; ++k) sol_.u[k] = s.u[k];
  sol_.u0 = s.u[0];
  sol_.status = status;
  sol_.fallback = false;
  sol_.message = why;
  for (int k = 0; k <= N; ++k) plan_x_[k] = sol_.x[k];
  for (int k = 0; k < N; ++k) plan_u_[k] = sol_.u[k];
  have_plan_ = true;
  plan_age_ = 0;
  have_solution_ = true;
}

void Nmpc::fallback(NmpcStatus status, const char* why) {
  const int N = cfg_.horizon;
  sol_.status = status;
  sol_.fallback = true;
  sol_.message = why;
  if (have_plan_ && plan_age_ + 1 < N) {
    ++plan_age_;
    for (int k = 0; k <= N; ++k) sol_.x[k] = plan_x_[std::min(N, k + plan_age_)];
    for (int k = 0; k < N; ++k) sol_.u[k] = plan_u_[std::min(N - 1, k + plan_age_)];
  } else {
    have_plan_ = false;
    for (int k = 0; k <= N; ++k) sol_.x[k] = term_.x_nominal;
    for (int k = 0; k < N; ++k) sol_.u[k] = term_.u_nominal;
  }
  sol_.u0 = sol_.u[0];
  have_solution_ = false;  // the next solve starts cold
  prepared_ = false;
}

NmpcStatus Nmpc::checkCommand(const Eigen::Ref<const VectorXd>& x0, const char** why) {
  const ocp::OcpSolution& s = solver_->solution();
  const int N = cfg_.horizon;
  for (int k = 0; k <= N; ++k) {
    if (!allFiniteEntries(s.x[k]) || (k < N && !allFiniteEntries(s.u[k]))) {
      *why = "the solver's trajectory is not finite";
      return NmpcStatus::NumericalFailure;
    }
  }
  const NmpcLimits& L = cfg_.limits;
  // The slack: what an accepted iterate may violate, plus rounding relative to the limit.
  const auto slack = [&](double limit) {
    return cfg_.accept_primal_residual + 1e-6 * std::max(1.0, limit);
  };
  const double f_max = L.leg_force_max + slack(L.leg_force_max);
  const double t_max = L.wheel_torque_max + slack(L.wheel_torque_max);
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < 2; ++i) {
      if (!(s.u[k].segment<3>(trb::legForce(i)).cwiseAbs().maxCoeff() <= f_max)) {
        *why = "a leg force exceeds limits.leg_force_max";
        return NmpcStatus::CommandOutOfLimits;
      }
      if (!(std::abs(s.u[k][trb::wheelTorque(i)]) <= t_max)) {
        *why = "a wheel torque exceeds limits.wheel_torque_max";
        return NmpcStatus::CommandOutOfLimits;
      }
    }
  }
  // u_0 is applied at x0: its contact-force rows (rows <= 0) hold there.
  const int n0 = model_->numInequalities(0);
  auto g0 = stage0_rows_.head(n0);
  if (n0 > 0 && !model_->inequalities(0, x0, s.u[0], g0, no_jacobian_, no_jacobian_, false)) {
    *why = "the contact force rows could not be evaluated";
    return NmpcStatus::NumericalFailure;
  }
  if (n0 > 0 && !(g0.maxCoeff() <= slack(L.lambda_z_max))) {
    *why = "u0's contact force is outside the friction pyramid or limits.lambda_z_max";
    return NmpcStatus::CommandOutOfLimits;
  }
  return NmpcStatus::Solved;
}

// ---------------------------------------------------------------------------------------------
const NmpcSolution& Nmpc::solve(const Eigen::Ref<const VectorXd>& x0, const NmpcReference& ref,
                                const ContactSchedule& schedule) {
  const auto t0 = Clock::now();
  sol_.stats = NmpcStats{};
  prepared_ = false;
  const char* why = "";
  if (x0.size() != nx_ || !x0.allFinite()) {
    fallback(NmpcStatus::InvalidState, "x0 has the wrong size or is not finite");
  } else if (!checkReference(ref)) {
    fallback(NmpcStatus::InvalidReference, "reference sizes wrong or not finite");
  } else if (checkSchedule(schedule, &why) != NmpcStatus::Solved) {
    fallback(NmpcStatus::InvalidSchedule, why);
  } else {
    loadProblem(ref, schedule);
    problem_->x0 = x0;
    applyWarmStart();
    const bool warm = sol_.stats.warm_started;
    const ocp::SolverStatus s = solver_->solve();
    const ocp::SolverStats& st = solver_->stats();
    const char* unsafe = "";
    const NmpcStatus command = s == ocp::SolverStatus::Solved ||
                                       s == ocp::SolverStatus::MaxIterations ||
                                       s == ocp::SolverStatus::TimeLimit
                                   ? checkCommand(x0, &unsafe)
                                   : NmpcStatus::Solved;
    switch (s) {
      case ocp::SolverStatus::Solved:
        if (command != NmpcStatus::Solved)
          fallback(command, unsafe);
        else
          copySolution(NmpcStatus::Solved, "solved");
        break;
      case ocp::SolverStatus::MaxIterations:
        if (command == NmpcStatus::NumericalFailure)
          fallback(command, unsafe);
        else if (!(st.primal_residual <= cfg_.accept_primal_residual))
          fallback(NmpcStatus::MaxIterations, "iteration limit: best iterate infeasible");
        else if (command != NmpcStatus::Solved)
          fallback(command, unsafe);
        else
          copySolution(NmpcStatus::MaxIterations, "iteration limit: best iterate");
        break;
      case ocp::SolverStatus::TimeLimit:
        if (command == NmpcStatus::NumericalFailure)
          fallback(command, unsafe);
        else if (!(st.primal_residual <= cfg_.accept_primal_residual))
          fallback(NmpcStatus::TimeLimit, "time limit: best iterate infeasible");
        else if (command != NmpcStatus::Solved)
          fallback(command, unsafe);
        else
          copySolution(NmpcStatus::TimeLimit, "time limit: best iterate");
        break;
      case ocp::SolverStatus::Infeasible:
        fallback(NmpcStatus::Infeasible, "the solver found the problem locally infeasible");
        break;
      case ocp::SolverStatus::NumericalFailure:
      case ocp::SolverStatus::InvalidInput:
      case ocp::SolverStatus::NotSupported:
        fallback(NmpcStatus::NumericalFailure, ocp::toString(s));
        break;
    }
    sol_.stats.warm_started = warm;
    sol_.stats.solver_status = s;
    sol_.stats.iterations = st.iterations;
    sol_.stats.primal_residual = st.primal_residual;
    sol_.stats.dual_residual = st.dual_residual;
    sol_.stats.complementarity = st.complementarity;
    sol_.stats.objective = st.objective;
    sol_.stats.solver_time_s = st.solve_time_s;
    sol_.stats.model_time_s = st.model_time_s;
    sol_.stats.hessian_time_s = st.hessian_time_s;
    sol_.stats.newton_time_s = st.newton_time_s;
    sol_.stats.chord_steps = st.chord_steps;
    sol_.stats.curvature_evaluations = st.curvature_evaluations;
  }
  sol_.stats.solve_time_s = since(t0);
  return sol_;
}

NmpcStatus Nmpc::prepare(const NmpcReference& ref, const ContactSchedule& schedule) {
  prepared_ = false;
  if (!solver_->supportsRealTimeIteration()) return NmpcStatus::NotPrepared;
  if (!checkReference(ref)) return NmpcStatus::InvalidReference;
  if (checkSchedule(schedule) != NmpcStatus::Solved) return NmpcStatus::InvalidSchedule;
  loadProblem(ref, schedule);
  if (!have_solution_ || cfg_.warm_start == NmpcWarmStart::Cold) {
    solver_->reset();
    problem_->x0 = ref.x[0];
  } else if (cfg_.warm_start == NmpcWarmStart::Shift) {
    solver_->shift();  // shifts the slacks too, which prepare() does not recompute
  }
  const ocp::SolverStatus s = solver_->prepare();
  if (s != ocp::SolverStatus::Solved) return NmpcStatus::NumericalFailure;
  prepared_ = true;
  return NmpcStatus::Solved;
}

const NmpcSolution& Nmpc::feedback(const Eigen::Ref<const VectorXd>& x0) {
  const auto t0 = Clock::now();
  sol_.stats = NmpcStats{};
  if (!prepared_) {
    fallback(NmpcStatus::NotPrepared, "feedback() without a successful prepare()");
  } else if (x0.size() != nx_ || !x0.allFinite()) {
    fallback(NmpcStatus::InvalidState, "x0 has the wrong size or is not finite");
  } else {
    const ocp::SolverStatus s = solver_->feedback(x0);
    const char* unsafe = "";
    const NmpcStatus command =
        s == ocp::SolverStatus::Solved ? checkCommand(x0, &unsafe) : NmpcStatus::NumericalFailure;
    if (s != ocp::SolverStatus::Solved)
      fallback(NmpcStatus::NumericalFailure, "real-time iteration failed");
    else if (command != NmpcStatus::Solved)
      fallback(command, unsafe);
    else
      copySolution(NmpcStatus::RtiStep, "real-time iteration");
    sol_.stats.solver_status = s;
    sol_.stats.iterations = 1;
    sol_.stats.warm_started = true;
    sol_.stats.solver_time_s = solver_->stats().solve_time_s;
  }
  prepared_ = false;
  sol_.stats.solve_time_s = since(t0);
  return sol_;
}

void Nmpc::reset() {
  solver_->reset();
  have_solution_ = false;
  have_plan_ = false;
  plan_age_ = 0;
  prepared_ = false;
}

}  // namespace pedi
