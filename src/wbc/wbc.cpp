#include "pedi/wbc/wbc.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "pedi/rbd/algorithms.hpp"
#include "pedi/rbd/robot_model.hpp"

namespace pedi {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRowsPerWheel = 5;    // 4 pyramid faces + the normal-force range
constexpr int kMaxTaskRows = 18;    // torso linear + angular, 2 x (wheel centre + contact point)
constexpr double kLimitTol = 1e-6;  // relative slack of checkCommand() (the QP's is ~1e-9)

// Upper limit `limit` with the slack of checkCommand().
double withSlack(double limit) { return limit + kLimitTol * std::max(1.0, std::abs(limit)); }

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }
}  // namespace

const char* toString(WbcStatus status) {
  switch (status) {
    case WbcStatus::Solved:
      return "Solved";
    case WbcStatus::InvalidInput:
      return "InvalidInput";
    case WbcStatus::QpFailed:
      return "QpFailed";
    case WbcStatus::CommandOutOfLimits:
      return "CommandOutOfLimits";
  }
  return "Unknown";
}

struct Wbc::Impl {
  Impl(const rbd::RobotModel& m, const WbcConfig& c)
      : model(m),
        cfg((c.validate(), c)),
        data(m),
        wheels{rbd::WheelContact(m, c.wheel_frames[0], c.wheel_radius_m),
               rbd::WheelContact(m, c.wheel_frames[1], c.wheel_radius_m)},
        nv(m.nv()),
        nj(m.numJoints()),
        reduced(c.eliminate_dynamics),
        n_tl(nj + 6),
        n(reduced ? n_tl : nv + n_tl),
        n_eq(reduced ? 0 : nv),
        n_ineq(2 * kRowsPerWheel),
        off_tau(reduced ? 0 : nv),
        off_lambda(off_tau + nj),
        llt_M(nv),
        qp(n, n_eq, n_ineq),
        solver(n, n_eq, n_ineq) {
    if (nv != 6 + nj) {
      throw std::invalid_argument(
          "Wbc: the model must have a free-flyer root and one dof per joint");
    }
    base_frame = model.frameId(cfg.base_frame);  // throws naming an unknown frame
    base_body = model.frames()[static_cast<std::size_t>(base_frame)].body;
    if (base_body != 0) {
      throw std::invalid_argument("Wbc: base_frame '" + cfg.base_frame +
                                  "' is not on the floating root body");
    }
    tau_dof.resize(static_cast<std::size_t>(nj));
    tau_limit.resize(nj);
    for (int j = 0; j < nj; ++j) {
      const rbd::Joint& jt = model.joints()[static_cast<std::size_t>(j)];
      tau_dof[static_cast<std::size_t>(j)] = jt.idx_v;
      tau_limit[j] = cfg.torque_limit_scale * jt.effort_limit;
    }
    solver.settings().max_iterations = cfg.qp_max_iterations;
    solver.settings().warm_start = cfg.qp_warm_start;
    J_base.setZero(6, nv);
    J_torso.setZero(3, nv);
    A_stack.setZero(kMaxTaskRows, nv);
    b_stack.setZero(kMaxTaskRows);
    AK.setZero(kMaxTaskRows + nv, n_tl);
    bK.setZero(kMaxTaskRows + nv);
    for (auto& J : J_contact) J.setZero(3, nv);
    B.setZero(nv, n_tl);
    K.setZero(nv, n_tl);
    k0.setZero(nv);
    residual.setZero(nv);
    cmd.tau.setZero(nj);
    cmd.qdd.setZero(nv);
    // Constant parts: the torque selection S^T and the bounds on tau.
    qp.A_eq.setZero();
    for (int j = 0; j < nj; ++j) {
      B(tau_dof[static_cast<std::size_t>(j)], j) = 1.0;
      if (!reduced) qp.A_eq(tau_dof[static_cast<std::size_t>(j)], nv + j) = -1.0;
    }
    qp.lb.setConstant(-kInf);
    qp.ub.setConstant(kInf);
    qp.lb.segment(off_tau, nj) = -tau_limit;
    qp.ub.segment(off_tau, nj) = tau_limit;
    for (auto& R : frames) R.setIdentity();
  }

  bool validInput(const WbcState& s, const WbcReference& r) const {
    if (s.q.size() != model.nq() || s.v.size() != nv) return false;
    if (!s.q.allFinite() || !s.v.allFinite()) return false;
    const double qn = s.q.segment<4>(3).norm();
    if (!(std::abs(qn - 1.0) < 1e-2)) return false;
    if (!finite3(r.torso_position) || !finite3(r.torso_velocity) ||
        !finite3(r.torso_acceleration) || !r.torso_rotation.allFinite() ||
        !finite3(r.torso_angular_velocity) || !finite3(r.torso_angular_acceleration)) {
      return false;
    }
    const Eigen::Matrix3d RtR = r.torso_rotation.transpose() * r.torso_rotation;
    if ((RtR - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        r.torso_rotation.determinant() < 0.0) {
      return false;
    }
    for (const auto& w : r.wheels) {
      if (w.mode != ContactMode::Ground && w.mode != ContactMode::Object &&
          w.mode != ContactMode::Swing) {
        return false;
      }
      if (!finite3(w.position) || !finite3(w.velocity) || !finite3(w.acceleration) ||
          !finite3(w.force) || !finite3(w.terrain_normal) || !finite3(w.surface_velocity) ||
          !finite3(w.surface_acceleration)) {
        return false;
      }
      if (!(w.terrain_normal.norm() > 0.5 && w.terrain_normal.norm() < 2.0)) return false;
    }
    return true;
  }

  // Appends the task |J qdd + jdotv - a_des|^2_W (J: 3 x nv) as rows sqrt(W) J, sqrt(W) b of
  // the stacked least-squares system; assembleTasks() turns the stack into H and g at once.
  void addTask(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Vector3d& jdotv,
               const Eigen::Vector3d& a_des, const Eigen::Vector3d& W) {
    const Eigen::Vector3d w = W.cwiseSqrt();
    A_stack.middleRows<3>(rows).noalias() = w.asDiagonal() * J;
    b_stack.segment<3>(rows) = w.cwiseProduct(jdotv - a_des);
    rows += 3;
  }

  // H += A' A and g += A' b over the stacked tasks (coefficient-based products: at these sizes
  // they beat Eigen's blocked GEMM, whose packing dominates). In the reduced QP qdd = K x + k0, so
  // the rows become (A K) x + (A k0 + b), and w_qdd |qdd|^2 adds the rows sqrt(w_qdd) (K x + k0).
  void assembleTasks() {
    const int m = rows;
    if (reduced) {
      const double sw = std::sqrt(cfg.w_joint_acceleration);
      AK.topRows(m).noalias() = A_stack.topRows(m).lazyProduct(K);
      bK.head(m) = b_stack.head(m);
      bK.head(m).noalias() += A_stack.topRows(m) * k0;
      AK.middleRows(m, nv) = sw * K;
      bK.segment(m, nv) = sw * k0;
      const int mt = m + nv;
      qp.H.noalias() += AK.topRows(mt).transpose().lazyProduct(AK.topRows(mt));
      qp.g.noalias() += AK.topRows(mt).transpose() * bK.head(mt);
    } else {
      qp.H.topLeftCorner(nv, nv).noalias() += A_stack.topRows(m).transpose() * A_stack.topRows(m);
      qp.g.head(nv).noalias() += A_stack.topRows(m).transpose() * b_stack.head(m);
      qp.H.diagonal().head(nv).array() += cfg.w_joint_acceleration;
    }
  }

  void fallback(const WbcState& s, WbcStatus status) {
    cmd.status = status;
    cmd.fallback = true;
    const bool v_ok = s.v.size() == nv;
    for (int j = 0; j < nj; ++j) {
      const double qd = v_ok ? s.v[tau_dof[static_cast<std::size_t>(j)]] : 0.0;
      const double t = std::isfinite(qd) ? -cfg.fallback_joint_damping * qd : 0.0;
      cmd.tau[j] = std::clamp(t, -tau_limit[j], tau_limit[j]);
    }
    cmd.qdd.setZero();
    for (auto& f : cmd.force) f.setZero();
    cmd.dynamics_residual = 0.0;
  }

  // Whether the command about to be handed out is finite and inside every limit of the QP.
  bool commandWithinLimits(const WbcReference& r) const {
    if (!cmd.tau.allFinite() || !cmd.qdd.allFinite() || !std::isfinite(cmd.dynamics_residual))
      return false;
    for (int j = 0; j < nj; ++j) {
      if (!(std::abs(cmd.tau[j]) <= withSlack(tau_limit[j]))) return false;
    }
    for (int i = 0; i < 2; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      const Eigen::Vector3d& f = cmd.force[iu];
      if (!f.allFinite()) return false;
      const WbcWheelReference& wr = r.wheels[iu];
      if (wr.mode == ContactMode::Swing) {
        if (!(f.cwiseAbs().maxCoeff() <= withSlack(0.0))) return false;
        continue;
      }
      const Eigen::Matrix3d& F = frames[iu];
      const double fn = F.col(2).dot(f);
      if (!(fn >= -withSlack(-cfg.normal_force_min_N) && fn <= withSlack(cfg.normal_force_max_N)))
        return false;
      const double mu0 = wr.mode == ContactMode::Object ? cfg.friction_object : cfg.friction_ground;
      const double mu = cfg.friction_pyramid_inscribed ? mu0 / std::sqrt(2.0) : mu0;
      for (int k = 0; k < 2; ++k) {
        if (!(std::abs(F.col(k).dot(f)) - mu * fn <= withSlack(0.0) * std::max(1.0, fn)))
          return false;
      }
    }
    return true;
  }

  const WbcCommand& solve(const WbcState& s, const WbcReference& r) {
    cmd.qp_iterations = 0;
    if (!validInput(s, r)) {
      cmd.qp_status = QpStatus::InvalidInput;
      fallback(s, WbcStatus::InvalidInput);
      return cmd;
    }
    rbd::update(model, data, s.q, s.v);

    // ---- kinematics: torso, wheels, contact frames ----
    const rbd::Placement X = rbd::framePlacement(model, data, base_frame);
    const Eigen::Vector3d p_torso = X.act(cfg.torso_point_in_base);
    rbd::pointJacobian(model, data, base_body, p_torso, J_torso);
    const Eigen::Vector3d jdotv_torso =
        rbd::pointClassicalAcceleration(model, data, base_body, p_torso);
    const Eigen::Vector3d v_torso = J_torso * s.v;
    rbd::frameJacobian(model, data, base_frame, J_base);
    const Eigen::Vector3d jdotv_rot =
        rbd::frameClassicalAcceleration(model, data, base_frame).tail<3>();
    const Eigen::Vector3d omega = J_base.bottomRows<3>() * s.v;
    std::array<Eigen::Vector3d, 2> normals;
    for (int i = 0; i < 2; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      normals[iu] = r.wheels[iu].terrain_normal.normalized();
      wheels[iu].compute(model, data, normals[iu]);
      J_contact[iu] = wheels[iu].J_point;
    }

    // ---- dynamics: equality rows, or the affine map qdd = K [tau; lambda] + k0 ----
    if (reduced) {
      for (int i = 0; i < 2; ++i) {
        B.block(0, nj + 3 * i, nv, 3) = J_contact[static_cast<std::size_t>(i)].transpose();
      }
      llt_M.compute(data.M);
      if (llt_M.info() != Eigen::Success) {
        cmd.qp_status = QpStatus::NumericalFailure;
        fallback(s, WbcStatus::QpFailed);
        return cmd;
      }
      K = B;
      llt_M.solveInPlace(K);
      k0 = -data.nle;
      llt_M.solveInPlace(k0);
    } else {
      qp.b_eq = -data.nle;
      qp.A_eq.topLeftCorner(nv, nv) = data.M;
      for (int i = 0; i < 2; ++i) {
        qp.A_eq.block(0, nv + nj + 3 * i, nv, 3) =
            -J_contact[static_cast<std::size_t>(i)].transpose();
      }
    }

    // ---- cost ----
    qp.H.setZero();
    qp.g.setZero();
    rows = 0;

    const Eigen::Vector3d a_torso = r.torso_acceleration +
                                    cfg.kp_torso_position.cwiseProduct(r.torso_position - p_torso) +
                                    cfg.kd_torso_position.cwiseProduct(r.torso_velocity - v_torso);
    addTask(J_torso, jdotv_torso, a_torso, cfg.w_torso_position);

    const Eigen::AngleAxisd err(r.torso_rotation * X.R.transpose());
    const Eigen::Vector3d e_rot = err.angle() * err.axis();
    const Eigen::Vector3d alpha =
        r.torso_angular_acceleration + cfg.kp_torso_orientation.cwiseProduct(e_rot) +
        cfg.kd_torso_orientation.cwiseProduct(r.torso_angular_velocity - omega);
    addTask(J_base.bottomRows<3>(), jdotv_rot, alpha, cfg.w_torso_orientation);

    for (int i = 0; i < 2; ++i) {
      const auto iu = static_cast<std::size_t>(i);
      const WbcWheelReference& wr = r.wheels[iu];
      const rbd::WheelContact& wc = wheels[iu];
      const Eigen::Vector3d& nrm = normals[iu];
      const bool stance = wr.mode != ContactMode::Swing;
      const int col = off_lambda + 3 * i;

      if (wr.track_position) {
        const Eigen::Vector3d v_w = wc.J_centre * s.v;
        const Eigen::Vector3d a_w = wr.acceleration +
                                    cfg.kp_wheel_position.cwiseProduct(wr.position - wc.centre_W) +
                                    cfg.kd_wheel_position.cwiseProduct(wr.velocity - v_w);
        addTask(wc.J_centre, wc.jdotv_centre, a_w,
                stance ? cfg.w_wheel_position : cfg.w_wheel_position_swing);
      }
      if (stance) {
        const Eigen::Vector3d v_c = wc.J_point * s.v;
        const Eigen::Vector3d a_c = wr.surface_acceleration -
                                    cfg.kd_contact_velocity.cwiseProduct(v_c - wr.surface_velocity);
        addTask(wc.J_point, wc.jdotv_point, a_c, cfg.w_contact_velocity);
      }

      // GRF tracking.
      qp.H.diagonal().segment<3>(col) += cfg.w_force;
      qp.g.segment<3>(col) -= cfg.w_force.cwiseProduct(wr.force);

      // Friction pyramid in the terrain-aligned contact frame (t1 rolling, t2 lateral, n).
      Eigen::Matrix3d& F = frames[iu];
      Eigen::Vector3d t1 = wc.R_contact.col(0);
      t1 = (t1 - t1.dot(nrm) * nrm).normalized();
      F.col(0) = t1;
      F.col(1) = nrm.cross(t1);
      F.col(2) = nrm;
      const int row = kRowsPerWheel * i;
      qp.C.middleRows(row, kRowsPerWheel).setZero();
      if (stance) {
        const double mu0 =
            wr.mode == ContactMode::Object ? cfg.friction_object : cfg.friction_ground;
        const double mu = cfg.friction_pyramid_inscribed ? mu0 / std::sqrt(2.0) : mu0;
        for (int k = 0; k < 2; ++k) {
          const Eigen::Vector3d t = F.col(k);
          qp.C.block<1, 3>(row + 2 * k, col) = (t - mu * nrm).transpose();
          qp.l[row + 2 * k] = -kInf;
          qp.u[row + 2 * k] = 0.0;
          qp.C.block<1, 3>(row + 2 * k + 1, col) = (t + mu * nrm).transpose();
          qp.l[row + 2 * k + 1] = 0.0;
          qp.u[row + 2 * k + 1] = kInf;
        }
        qp.C.block<1, 3>(row + 4, col) = nrm.transpose();
        qp.l[row + 4] = cfg.normal_force_min_N;
        qp.u[row + 4] = cfg.normal_force_max_N;
        qp.lb.segment<3>(col).setConstant(-kInf);
        qp.ub.segment<3>(col).setConstant(kInf);
      } else {
        qp.l.segment(row, kRowsPerWheel).setConstant(-kInf);
        qp.u.segment(row, kRowsPerWheel).setConstant(kInf);
        qp.lb.segment<3>(col).setZero();
        qp.ub.segment<3>(col).setZero();
      }
    }

    assembleTasks();
    qp.H.diagonal().segment(off_tau, nj).array() += cfg.w_torque;

    const DenseQpResult& res = solver.solve(qp);
    cmd.qp_status = res.status;
    cmd.qp_iterations = res.iterations;
    if (res.status != QpStatus::Solved) {
      fallback(s, WbcStatus::QpFailed);
      return cmd;
    }
    cmd.status = WbcStatus::Solved;
    cmd.fallback = false;
    cmd.tau = res.z.segment(off_tau, nj);
    for (int i = 0; i < 2; ++i) {
      cmd.force[static_cast<std::size_t>(i)] = res.z.segment<3>(off_lambda + 3 * i);
    }
    if (reduced) {
      cmd.qdd = k0;
      cmd.qdd.noalias() += K * res.z;
    } else {
      cmd.qdd = res.z.head(nv);
    }
    residual.noalias() = data.M * cmd.qdd;
    residual += data.nle;
    for (int j = 0; j < nj; ++j) residual[tau_dof[static_cast<std::size_t>(j)]] -= cmd.tau[j];
    for (int i = 0; i < 2; ++i) {
      residual.noalias() -= J_contact[static_cast<std::size_t>(i)].transpose() *
                            cmd.force[static_cast<std::size_t>(i)];
    }
    cmd.dynamics_residual = residual.lpNorm<Eigen::Infinity>();
    if (!commandWithinLimits(r)) fallback(s, WbcStatus::CommandOutOfLimits);
    return cmd;
  }

  const rbd::RobotModel& model;
  WbcConfig cfg;
  rbd::RobotData data;
  std::array<rbd::WheelContact, 2> wheels;
  int nv, nj;
  bool reduced;
  int n_tl, n, n_eq, n_ineq, off_tau, off_lambda;
  int base_frame = -1, base_body = 0;
  std::vector<int> tau_dof;
  Eigen::VectorXd tau_limit;
  Eigen::MatrixXd J_base, J_torso;
  Eigen::MatrixXd A_stack, AK;  // stacked task rows (kMaxTaskRows x nv), and times K
  Eigen::VectorXd b_stack, bK;
  int rows = 0;
  std::array<Eigen::MatrixXd, 2> J_contact;
  std::array<Eigen::Matrix3d, 2> frames;
  Eigen::LLT<Eigen::MatrixXd> llt_M;
  Eigen::MatrixXd B, K;
  Eigen::VectorXd k0, residual;
  DenseQpData qp;
  DenseQpSolver solver;
  WbcCommand cmd;
};

Wbc::Wbc(const rbd::RobotModel& model, const WbcConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}
Wbc::~Wbc() = default;

const WbcCommand& Wbc::solve(const WbcState& state, const WbcReference& reference) {
  return impl_->solve(state, reference);
}
const WbcCommand& Wbc::command() const { return impl_->cmd; }
const WbcConfig& Wbc::config() const { return impl_->cfg; }
int Wbc::nv() const { return impl_->nv; }
int Wbc::numJoints() const { return impl_->nj; }
int Wbc::qpVariables() const { return impl_->n; }
int Wbc::qpEqualities() const { return impl_->n_eq; }
int Wbc::qpInequalities() const { return impl_->n_ineq; }
const DenseQpData& Wbc::lastQp() const { return impl_->qp; }
const Eigen::VectorXd& Wbc::torqueLimits() const { return impl_->tau_limit; }
const Eigen::MatrixXd& Wbc::contactJacobian(int wheel) const {
  return impl_->J_contact[static_cast<std::size_t>(wheel == 0 ? 0 : 1)];
}
const Eigen::Matrix3d& Wbc::contactFrame(int wheel) const {
  return impl_->frames[static_cast<std::size_t>(wheel == 0 ? 0 : 1)];
}
void Wbc::resetWarmStart() { impl_->solver.resetWarmStart(); }

}  // namespace pedi
