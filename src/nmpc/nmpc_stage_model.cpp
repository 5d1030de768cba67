#include "pedi/nmpc/nmpc_stage_model.hpp"

#include <algorithm>
#include <cmath>

#include "pedi/generated/trb.hpp"
#include "pedi/generated/trbo1d.hpp"
#include "pedi/model/trb_index.hpp"

namespace pedi {

namespace {
using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace g = generated;

constexpr int kObjIdx = trbo1d::kObjectPos;   // s_o in q
constexpr int kFo = trbo1d::kObjectFriction;  // f_o in u
constexpr int kKinBlock = 19;                 // values per wheel in *_contact_kinematics
constexpr int kKinPc = 12, kKinVc = 15;       // contact point / velocity offsets

template <class M>
void fillPattern(M& P, int nnz, const int* rows, const int* cols) {
  P.setConstant(false);
  for (int i = 0; i < nnz; ++i) P(rows[i], cols[i]) = true;
}
}  // namespace

NmpcStageModel::NmpcStageModel(const TrbParams& params, const NmpcConfig& config)
    : ocp::StageModel(config.model == NmpcModel::Trbo1d ? trbo1d::kNx : trb::kNx,
                      config.model == NmpcModel::Trbo1d ? trbo1d::kNu : trb::kNu),
      params_(params),
      cfg_(config),
      trbo_(config.model == NmpcModel::Trbo1d),
      N_(config.horizon) {
  nx_ = nx();
  nu_ = nu();
  nq_ = nx_ / 2;
  velOff_ = nq_;
  params_.validate();
  e_o_ = params_.object_axis_W;
  std::array<double, g::kNumParams> p0{};
  params_.toArray(p0.data());
  p_.assign(N_ + 1, p0);
  mode_.assign(N_ + 1, StageMode{});
  nEq_.assign(N_ + 1, 0);
  nIn_.assign(N_ + 1, 0);
  eqRow_.assign(N_ + 1, {});
  inRow_.assign(N_ + 1, {});
  scratch_.resize(kMaxWorkers);
  for (Scratch& sc : scratch_) {
    sc.A.setZero(nx_, nx_);
    sc.B.setZero(nx_, nu_);
    sc.acc.setZero(6);
    sc.fl.setZero(6);
    sc.kin.setZero(2 * kKinBlock);
    sc.acc_x.setZero(6, nx_);
    sc.acc_u.setZero(6, nu_);
    sc.fl_x.setZero(6, nx_);
    sc.fl_u.setZero(6, nu_);
    sc.kin_x.setZero(2 * kKinBlock, nx_);
    sc.wq.setZero(nq_);
    sc.wacc.setZero(6);
    sc.wfl.setZero(6);
    sc.wkin.setZero(2 * kKinBlock);
    sc.hnz.assign(
        std::max({g::trb_qdd_hess_nnz, g::trb_contact_acc_hess_nnz,
                  g::trb_contact_force_local_hess_nnz, g::trb_contact_kinematics_hess_nnz,
                  g::trbo1d_qdd_hess_nnz, g::trbo1d_contact_acc_hess_nnz,
                  g::trbo1d_contact_force_local_hess_nnz, g::trbo1d_contact_kinematics_hess_nnz}),
        0.0);
  }
  if (trbo_) {
    qddHess_ = {g::trbo1d_qdd_hess_nnz, g::trbo1d_qdd_hess_rows, g::trbo1d_qdd_hess_cols, nx_};
    accHess_ = {g::trbo1d_contact_acc_hess_nnz, g::trbo1d_contact_acc_hess_rows,
                g::trbo1d_contact_acc_hess_cols, nx_};
    flHess_ = {g::trbo1d_contact_force_local_hess_nnz, g::trbo1d_contact_force_local_hess_rows,
               g::trbo1d_contact_force_local_hess_cols, nx_};
    kinHess_ = {g::trbo1d_contact_kinematics_hess_nnz, g::trbo1d_contact_kinematics_hess_rows,
                g::trbo1d_contact_kinematics_hess_cols, nx_};
  } else {
    qddHess_ = {g::trb_qdd_hess_nnz, g::trb_qdd_hess_rows, g::trb_qdd_hess_cols, nx_};
    accHess_ = {g::trb_contact_acc_hess_nnz, g::trb_contact_acc_hess_rows,
                g::trb_contact_acc_hess_cols, nx_};
    flHess_ = {g::trb_contact_force_local_hess_nnz, g::trb_contact_force_local_hess_rows,
               g::trb_contact_force_local_hess_cols, nx_};
    kinHess_ = {g::trb_contact_kinematics_hess_nnz, g::trb_contact_kinematics_hess_rows,
                g::trb_contact_kinematics_hess_cols, nx_};
  }
  qddPx_.resize(nq_, nx_);
  qddPu_.resize(nq_, nu_);
  accPx_.resize(6, nx_);
  accPu_.resize(6, nu_);
  flPx_.resize(6, nx_);
  flPu_.resize(6, nu_);
  kinPx_.resize(2 * kKinBlock, nx_);
  if (trbo_) {
    fillPattern(qddPx_, g::trbo1d_qdd_x_nnz, g::trbo1d_qdd_x_rows, g::trbo1d_qdd_x_cols);
    fillPattern(qddPu_, g::trbo1d_qdd_u_nnz, g::trbo1d_qdd_u_rows, g::trbo1d_qdd_u_cols);
    fillPattern(accPx_, g::trbo1d_contact_acc_x_nnz, g::trbo1d_contact_acc_x_rows,
                g::trbo1d_contact_acc_x_cols);
    fillPattern(accPu_, g::trbo1d_contact_acc_u_nnz, g::trbo1d_contact_acc_u_rows,
                g::trbo1d_contact_acc_u_cols);
    fillPattern(flPx_, g::trbo1d_contact_force_local_x_nnz, g::trbo1d_contact_force_local_x_rows,
                g::trbo1d_contact_force_local_x_cols);
    fillPattern(flPu_, g::trbo1d_contact_force_local_u_nnz, g::trbo1d_contact_force_local_u_rows,
                g::trbo1d_contact_force_local_u_cols);
    fillPattern(kinPx_, g::trbo1d_contact_kinematics_x_nnz, g::trbo1d_contact_kinematics_x_rows,
                g::trbo1d_contact_kinematics_x_cols);
  } else {
    fillPattern(qddPx_, g::trb_qdd_x_nnz, g::trb_qdd_x_rows, g::trb_qdd_x_cols);
    fillPattern(qddPu_, g::trb_qdd_u_nnz, g::trb_qdd_u_rows, g::trb_qdd_u_cols);
    fillPattern(accPx_, g::trb_contact_acc_x_nnz, g::trb_contact_acc_x_rows,
                g::trb_contact_acc_x_cols);
    fillPattern(accPu_, g::trb_contact_acc_u_nnz, g::trb_contact_acc_u_rows,
                g::trb_contact_acc_u_cols);
    fillPattern(flPx_, g::trb_contact_force_local_x_nnz, g::trb_contact_force_local_x_rows,
                g::trb_contact_force_local_x_cols);
    fillPattern(flPu_, g::trb_contact_force_local_u_nnz, g::trb_contact_force_local_u_rows,
                g::trb_contact_force_local_u_cols);
    fillPattern(kinPx_, g::trb_contact_kinematics_x_nnz, g::trb_contact_kinematics_x_rows,
                g::trb_contact_kinematics_x_cols);
  }
  for (int o = 0; o < 6; ++o) {
    for (int c = 0; c < nx_; ++c)
      if (flPx_(o, c)) flColsX_[o].push_back(c);
    for (int c = 0; c < nu_; ++c)
      if (flPu_(o, c)) flColsU_[o].push_back(c);
  }
  setSchedule(ContactSchedule(N_));
}

double NmpcStageModel::mu(ContactMode m) const {
  const double mu0 =
      m == ContactMode::Object ? cfg_.limits.mu_wheel_object : cfg_.limits.mu_wheel_ground;
  return cfg_.limits.friction_pyramid_inscribed ? mu0 / std::sqrt(2.0) : mu0;
}

int NmpcStageModel::maxEqualities(int k) const {
  if (k >= N_) return 0;
  return 6 + (k >= 1 ? 8 : 0) + (trbo_ ? 1 : 0);
}

int NmpcStageModel::maxInequalities(int k) const {
  if (k >= N_) return 2;
  return 10 + (trbo_ ? 2 : 0);
}

void NmpcStageModel::setSchedule(const ContactSchedule& s) {
  const int n = std::min(N_, s.size());
  for (int k = 0; k < n; ++k) mode_[k] = s[k];
  for (int k = n; k <= N_; ++k) mode_[k] = n > 0 ? s[n - 1] : StageMode{};
  for (int k = 0; k <= N_; ++k) {
    p_[k][g::kPOnObject0] = mode_[k].wheel[0] == ContactMode::Object ? 1.0 : 0.0;
    p_[k][g::kPOnObject1] = mode_[k].wheel[1] == ContactMode::Object ? 1.0 : 0.0;
  }
  for (int k = 0; k <= N_; ++k) buildRows(k);
}

void NmpcStageModel::buildRows(int k) {
  int ne = 0, ni = 0;
  auto eq = [&](Row kind, int wheel, int comp, double value) {
    eqRow_[k][ne++] = RowSpec{kind, wheel, comp, value};
  };
  auto in = [&](Row kind, int wheel, int comp, double value) {
    inRow_[k][ni++] = RowSpec{kind, wheel, comp, value};
  };
  const NmpcLimits& L = cfg_.limits;
  if (k < N_) {
    const StageMode& m = mode_[k];
    for (int i = 0; i < 2; ++i)
      for (int a = 0; a < 3; ++a)
        eq(m.wheel[i] == ContactMode::Swing ? Row::SwingForce : Row::RollingContact, i, a, 0.0);
    if (trbo_) {
      if (m.object == ObjectMode::Stick)
        eq(Row::ObjectStick, 0, 0, 0.0);
      else
        eq(Row::ObjectSlip, 0, 0, static_cast<double>(m.slide_direction));
    }
    if (k >= 1)
      for (int i = 0; i < 2; ++i)
        if (mode_[k - 1].wheel[i] == ContactMode::Swing && m.wheel[i] != ContactMode::Swing) {
          const bool obj = trbo_ && m.wheel[i] == ContactMode::Object;
          for (int a = 0; a < 3; ++a) eq(Row::TouchdownVel, i, a, obj ? 1.0 : 0.0);
          eq(Row::TouchdownHeight, i, 0,
             m.wheel[i] == ContactMode::Object ? L.object_top_height : L.ground_height);
        }
    for (int i = 0; i < 2; ++i)
      if (m.wheel[i] != ContactMode::Swing) {
        const double mui = mu(m.wheel[i]);
        for (int f = 0; f < 4; ++f) in(Row::FrictionFace, i, f, mui);
        in(Row::NormalMax, i, 0, L.lambda_z_max);
      }
    if (trbo_) {
      if (m.object == ObjectMode::Stick) {
        in(Row::CoulombStick, 0, +1, 0.0);
        in(Row::CoulombStick, 0, -1, 0.0);
      } else {
        in(Row::SlipDirection, 0, 0, static_cast<double>(m.slide_direction));
      }
    }
  }
  // Swing clearance on the interior states x_k of a swing phase (docs/nmpc.md).
  if (k >= 1 && L.swing_clearance > 0.0) {
    for (int i = 0; i < 2; ++i) {
      auto swing = [&](int s) { return mode_[std::min(s, N_ - 1)].wheel[i] == ContactMode::Swing; };
      if (!swing(k - 1) || (k < N_ && !swing(k))) continue;
      int a = k - 1;
      while (a > 0 && swing(a - 1)) --a;  // first swing stage (lift-off state x_a)
      int b = k;
      while (b < N_ && swing(b)) ++b;  // first contact stage after the swing (touchdown x_b)
      const int j = k - a;
      const int l = b < N_ ? b - k : 1 << 20;
      const int r = std::min(j, l - 1);
      if (r < 1) continue;
      const double ramp = std::max(1, L.swing_ramp_stages);
      in(Row::Clearance, i, 0, L.swing_clearance * std::min(1.0, r / ramp));
    }
  }
  nEq_[k] = ne;
  nIn_[k] = ni;
}

bool NmpcStageModel::dynamics(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u,
                              ocp::VecRef x_next, ocp::MatRef A, ocp::MatRef B, bool jac) {
  Scratch& sc = scratch();
  const double* p = p_[k].data();
  if (!jac) {
    if (trbo_)
      g::trbo1d_step(x.data(), u.data(), p, cfg_.dt, x_next.data());
    else
      g::trb_step(x.data(), u.data(), p, cfg_.dt, x_next.data());
    return true;
  }
  const bool directA = A.innerStride() == 1 && A.outerStride() == A.rows();
  const bool directB = B.innerStride() == 1 && B.outerStride() == B.rows();
  double* Ad = directA ? A.data() : sc.A.data();
  double* Bd = directB ? B.data() : sc.B.data();
  if (trbo_)
    g::trbo1d_step_jac(x.data(), u.data(), p, cfg_.dt, x_next.data(), Ad, Bd);
  else
    g::trb_step_jac(x.data(), u.data(), p, cfg_.dt, x_next.data(), Ad, Bd);
  if (!directA) A = sc.A;
  if (!directB) B = sc.B;
  return true;
}

void NmpcStageModel::evalContactKinematics(const double* x, const double* p, bool jac) {
  Scratch& sc = scratch();
  if (jac) {
    if (trbo_)
      g::trbo1d_contact_kinematics_jac(x, p, sc.kin.data(), sc.kin_x.data());
    else
      g::trb_contact_kinematics_jac(x, p, sc.kin.data(), sc.kin_x.data());
  } else {
    if (trbo_)
      g::trbo1d_contact_kinematics(x, p, sc.kin.data());
    else
      g::trb_contact_kinematics(x, p, sc.kin.data());
  }
}

bool NmpcStageModel::equalities(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u,
                                ocp::VecRef c, ocp::MatRef Cx, ocp::MatRef Cu, bool jac) {
  Scratch& sc = scratch();
  const int n = nEq_[k];
  if (n == 0) return true;
  const double* p = p_[k].data();
  bool need_acc = false, need_kin = false;
  for (int r = 0; r < n; ++r) {
    const Row kind = eqRow_[k][r].kind;
    need_acc |= kind == Row::RollingContact;
    need_kin |= kind == Row::TouchdownVel || kind == Row::TouchdownHeight;
  }
  if (need_acc) {
    if (jac) {
      if (trbo_)
        g::trbo1d_contact_acc_jac(x.data(), u.data(), p, sc.acc.data(), sc.acc_x.data(),
                                  sc.acc_u.data());
      else
        g::trb_contact_acc_jac(x.data(), u.data(), p, sc.acc.data(), sc.acc_x.data(),
                               sc.acc_u.data());
    } else {
      if (trbo_)
        g::trbo1d_contact_acc(x.data(), u.data(), p, sc.acc.data());
      else
        g::trb_contact_acc(x.data(), u.data(), p, sc.acc.data());
    }
  }
  if (need_kin) evalContactKinematics(x.data(), p, jac);
  const double dt = cfg_.dt, mo = params_.object_mass_kg, muo = cfg_.limits.mu_object_ground,
               grav = params_.gravity_mps2;
  const int sdot = velOff_ + kObjIdx;
  double on[2] = {p[g::kPOnObject0], p[g::kPOnObject1]};
  for (int r = 0; r < n; ++r) {
    const RowSpec& s = eqRow_[k][r];
    const int i = s.wheel, a = s.comp;
    if (jac) {
      Cx.row(r).setZero();
      Cu.row(r).setZero();
    }
    switch (s.kind) {
      case Row::RollingContact:
        c[r] = sc.acc[3 * i + a];
        if (jac) {
          Cx.row(r) = sc.acc_x.row(3 * i + a);
          Cu.row(r) = sc.acc_u.row(3 * i + a);
        }
        break;
      case Row::SwingForce:
        c[r] = u[trb::grf(i) + a];
        if (jac) Cu(r, trb::grf(i) + a) = 1.0;
        break;
      case Row::TouchdownVel: {
        const bool obj = s.value != 0.0;
        c[r] = sc.kin[kKinBlock * i + kKinVc + a] - (obj ? x[sdot] * e_o_[a] : 0.0);
        if (jac) {
          Cx.row(r) = sc.kin_x.row(kKinBlock * i + kKinVc + a);
          if (obj) Cx(r, sdot) -= e_o_[a];
        }
        break;
      }
      case Row::TouchdownHeight:
        c[r] = sc.kin[kKinBlock * i + kKinPc + 2] - s.value;
        if (jac) Cx.row(r) = sc.kin_x.row(kKinBlock * i + kKinPc + 2);
        break;
      case Row::ObjectStick: {
        double lr = 0.0;
        for (int w = 0; w < 2; ++w) lr += on[w] * e_o_.dot(u.segment<3>(trb::grf(w)));
        c[r] = x[sdot] + dt * (u[kFo] - lr) / mo;
        if (jac) {
          Cx(r, sdot) = 1.0;
          Cu(r, kFo) = dt / mo;
          for (int w = 0; w < 2; ++w)
            for (int b = 0; b < 3; ++b) Cu(r, trb::grf(w) + b) = -dt * on[w] * e_o_[b] / mo;
        }
        break;
      }
      case Row::ObjectSlip: {
        double Nn = mo * grav;
        for (int w = 0; w < 2; ++w) Nn += on[w] * u[trb::grf(w) + 2];
        c[r] = u[kFo] + s.value * muo * Nn;
        if (jac) {
          Cu(r, kFo) = 1.0;
          for (int w = 0; w < 2; ++w) Cu(r, trb::grf(w) + 2) = s.value * muo * on[w];
        }
        break;
      }
      default:
        return false;
    }
  }
  return true;
}

bool NmpcStageModel::inequalities(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u,
                                  ocp::VecRef gv, ocp::MatRef Gx, ocp::MatRef Gu, bool jac) {
  Scratch& sc = scratch();
  const int n = nIn_[k];
  if (n == 0) return true;
  const double* p = p_[k].data();
  bool need_fl = false, need_kin = false;
  for (int r = 0; r < n; ++r) {
    const Row kind = inRow_[k][r].kind;
    need_fl |= kind == Row::FrictionFace || kind == Row::NormalMax;
    need_kin |= kind == Row::Clearance;
  }
  if (need_fl) {
    if (jac) {
      if (trbo_)
        g::trbo1d_contact_force_local_jac(x.data(), u.data(), p, sc.fl.data(), sc.fl_x.data(),
                                          sc.fl_u.data());
      else
        g::trb_contact_force_local_jac(x.data(), u.data(), p, sc.fl.data(), sc.fl_x.data(),
                                       sc.fl_u.data());
    } else {
      if (trbo_)
        g::trbo1d_contact_force_local(x.data(), u.data(), p, sc.fl.data());
      else
        g::trb_contact_force_local(x.data(), u.data(), p, sc.fl.data());
    }
  }
  if (need_kin) evalContactKinematics(x.data(), p, jac);
  const double dt = cfg_.dt, mo = params_.object_mass_kg, muo = cfg_.limits.mu_object_ground,
               grav = params_.gravity_mps2;
  const int sdot = velOff_ + kObjIdx;
  const bool has_u = k < N_;
  double on[2] = {p[g::kPOnObject0], p[g::kPOnObject1]};
  if (jac) {  // by columns (contiguous); the rows below write their non-zeros only
    Gx.setZero();
    if (has_u) Gu.setZero();
  }
  // G(r, :) += a * (row o of contact_force_local's Jacobian), over its possible non-zeros
  auto addForceRow = [&](int r, int o, double a) {
    for (int c : flColsX_[o]) Gx(r, c) += a * sc.fl_x(o, c);
    if (has_u)
      for (int c : flColsU_[o]) Gu(r, c) += a * sc.fl_u(o, c);
  };
  for (int r = 0; r < n; ++r) {
    const RowSpec& s = inRow_[k][r];
    const int i = s.wheel;
    switch (s.kind) {
      case Row::FrictionFace: {
        const int t = s.comp < 2 ? 0 : 1;                  // tangential axis x or y
        const double sg = (s.comp % 2 == 0) ? 1.0 : -1.0;  // +l_t or -l_t
        const int rt = 3 * i + t, rz = 3 * i + 2;
        gv[r] = sg * sc.fl[rt] - s.value * sc.fl[rz];
        if (jac) {
          addForceRow(r, rt, sg);
          addForceRow(r, rz, -s.value);
        }
        break;
      }
      case Row::NormalMax:
        gv[r] = sc.fl[3 * i + 2] - s.value;
        if (jac) addForceRow(r, 3 * i + 2, 1.0);
        break;
      case Row::Clearance:
        gv[r] = s.value - sc.kin[kKinBlock * i + kKinPc + 2];
        if (jac) Gx.row(r) = -sc.kin_x.row(kKinBlock * i + kKinPc + 2);
        break;
      case Row::CoulombStick: {
        double Nn = mo * grav;
        for (int w = 0; w < 2; ++w) Nn += on[w] * u[trb::grf(w) + 2];
        const double sg = static_cast<double>(s.comp);
        gv[r] = sg * u[kFo] - muo * Nn;
        if (jac) {
          Gu(r, kFo) = sg;
          for (int w = 0; w < 2; ++w) Gu(r, trb::grf(w) + 2) = -muo * on[w];
        }
        break;
      }
      case Row::SlipDirection: {
        double lr = 0.0;
        for (int w = 0; w < 2; ++w) lr += on[w] * e_o_.dot(u.segment<3>(trb::grf(w)));
        const double sdn = x[sdot] + dt * (u[kFo] - lr) / mo;
        gv[r] = -s.value * sdn;
        if (jac) {
          Gx(r, sdot) = -s.value;
          Gu(r, kFo) = -s.value * dt / mo;
          for (int w = 0; w < 2; ++w)
            for (int b = 0; b < 3; ++b)
              Gu(r, trb::grf(w) + b) = s.value * dt * on[w] * e_o_[b] / mo;
        }
        break;
      }
      default:
        return false;
    }
  }
  return true;
}

// Every constraint row is linear in (x, u) and in the outputs of the generated contact functions,
// so its curvature is a weighted sum of the generated weighted Hessians. This lists, once for
// both the weights and the sparsity pattern, each (row, output, coefficient) of stage k:
// f(equality, row, output, output index, coefficient).
template <class F>
void NmpcStageModel::forEachCurvedTerm(int k, F&& f) const {
  for (int r = 0; r < nEq_[k]; ++r) {
    const RowSpec& s = eqRow_[k][r];
    const int i = s.wheel, a = s.comp;
    switch (s.kind) {
      case Row::RollingContact:
        f(true, r, CurvedOutput::ContactAcc, 3 * i + a, 1.0);
        break;
      case Row::TouchdownVel:
        f(true, r, CurvedOutput::ContactKinematics, kKinBlock * i + kKinVc + a, 1.0);
        break;
      case Row::TouchdownHeight:
        f(true, r, CurvedOutput::ContactKinematics, kKinBlock * i + kKinPc + 2, 1.0);
        break;
      default:  // linear rows
        break;
    }
  }
  for (int r = 0; r < nIn_[k]; ++r) {
    const RowSpec& s = inRow_[k][r];
    const int i = s.wheel;
    switch (s.kind) {
      case Row::FrictionFace: {
        const int t = s.comp < 2 ? 0 : 1;
        const double sg = (s.comp % 2 == 0) ? 1.0 : -1.0;
        f(false, r, CurvedOutput::ContactForceLocal, 3 * i + t, sg);
        f(false, r, CurvedOutput::ContactForceLocal, 3 * i + 2, -s.value);
        break;
      }
      case Row::NormalMax:
        f(false, r, CurvedOutput::ContactForceLocal, 3 * i + 2, 1.0);
        break;
      case Row::Clearance:
        f(false, r, CurvedOutput::ContactKinematics, kKinBlock * i + kKinPc + 2, -1.0);
        break;
      default:  // linear rows
        break;
    }
  }
}

void NmpcStageModel::outputWeights(int k, const ocp::ConstVecRef& mu, const ocp::ConstVecRef& z,
                                   bool& acc, bool& fl, bool& kin) {
  Scratch& sc = scratch();
  sc.wacc.setZero();
  sc.wfl.setZero();
  sc.wkin.setZero();
  acc = fl = kin = false;
  forEachCurvedTerm(k, [&](bool eq, int r, CurvedOutput out, int idx, double coef) {
    const double y = coef * (eq ? mu[r] : z[r]);
    switch (out) {
      case CurvedOutput::ContactAcc:
        sc.wacc[idx] += y, acc = true;
        break;
      case CurvedOutput::ContactForceLocal:
        sc.wfl[idx] += y, fl = true;
        break;
      case CurvedOutput::ContactKinematics:
        sc.wkin[idx] += y, kin = true;
        break;
    }
  });
}

NmpcStageModel::HessianScatter::HessianScatter(int nnz, const int* rows, const int* cols, int nx) {
  for (int t = 0; t < nnz; ++t) {
    const int r = rows[t], c = cols[t];  // lower triangle of z = [x; u]: r >= c
    if (r < nx)
      (r == c ? xx_diag : xx_off).push_back({t, r, c});
    else if (c < nx)
      xu.push_back({t, c, r - nx});
    else
      (r == c ? uu_diag : uu_off).push_back({t, r - nx, c - nx});
  }
}

void NmpcStageModel::HessianScatter::add(const double* nz, ocp::MatRef& Hxx, ocp::MatRef& Hxu,
                                         ocp::MatRef& Huu) const {
  // raw pointers and strides: through the Ref objects every store would make the compiler
  // reload them
  const auto addTo = [nz](ocp::MatRef& H, const std::vector<Entry>& diag,
                          const std::vector<Entry>& off) {
    double* h = H.data();
    const std::ptrdiff_t ld = H.outerStride();
    for (const Entry& e : diag) h[e.r + e.c * ld] += nz[e.t];
    for (const Entry& e : off) {
      const double v = nz[e.t];
      h[e.r + e.c * ld] += v;
      h[e.c + e.r * ld] += v;
    }
  };
  addTo(Hxx, xx_diag, xx_off);
  addTo(Hxu, xu, {});
  addTo(Huu, uu_diag, uu_off);
}

bool NmpcStageModel::constraintHessian(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u,
                                       const ocp::ConstVecRef& lam_next, const ocp::ConstVecRef& mu,
                                       const ocp::ConstVecRef& z, ocp::MatRef Hxx, ocp::MatRef Hxu,
                                       ocp::MatRef Huu) {
  Scratch& sc = scratch();
  if (mu.size() != nEq_[k] || z.size() != nIn_[k]) return false;
  const double* p = p_[k].data();
  const bool has_u = k < N_;
  double* nz = sc.hnz.data();
#define PEDI_HESS(fn, scatter, ...)              \
  do {                                           \
    if (trbo_)                                   \
      g::trbo1d_##fn##_hess_nz(__VA_ARGS__, nz); \
    else                                         \
      g::trb_##fn##_hess_nz(__VA_ARGS__, nz);    \
    scatter.add(nz, Hxx, Hxu, Huu);              \
  } while (0)
  if (has_u) {
    if (lam_next.size() != nx_) return false;
    // lam' F with q+ = q + dt (v + dt qdd), v+ = v + dt qdd: only qdd is curved
    const double dt = cfg_.dt;
    for (int i = 0; i < nq_; ++i) sc.wq[i] = dt * dt * lam_next[i] + dt * lam_next[nq_ + i];
    PEDI_HESS(qdd, qddHess_, x.data(), u.data(), p, sc.wq.data());
  }
  bool acc, fl, kin;
  outputWeights(k, mu, z, acc, fl, kin);
  if (has_u && acc) PEDI_HESS(contact_acc, accHess_, x.data(), u.data(), p, sc.wacc.data());
  if (has_u && fl) PEDI_HESS(contact_force_local, flHess_, x.data(), u.data(), p, sc.wfl.data());
  if (kin) PEDI_HESS(contact_kinematics, kinHess_, x.data(), p, sc.wkin.data());
#undef PEDI_HESS
  return true;
}

// A structural superset: d2 y_i can only be non-zero where both variables are in the support of
// row i of the Jacobian (the patterns already held for the constraint Jacobians).
void NmpcStageModel::constraintHessianSparsity(int k, Eigen::Ref<ocp::BoolMatrix> Hxx,
                                               Eigen::Ref<ocp::BoolMatrix> Hxu,
                                               Eigen::Ref<ocp::BoolMatrix> Huu) const {
  Hxx.setConstant(false);
  Hxu.setConstant(false);
  Huu.setConstant(false);
  const bool has_u = k < N_;
  auto addRow = [&](const Pattern& Px, const Pattern* Pu, int r) {
    for (int a = 0; a < nx_; ++a) {
      if (!Px(r, a)) continue;
      for (int b = 0; b < nx_; ++b) Hxx(a, b) = Hxx(a, b) || Px(r, b);
      if (has_u && Pu)
        for (int b = 0; b < nu_; ++b) Hxu(a, b) = Hxu(a, b) || (*Pu)(r, b);
    }
    if (has_u && Pu)
      for (int a = 0; a < nu_; ++a) {
        if (!(*Pu)(r, a)) continue;
        for (int b = 0; b < nu_; ++b) Huu(a, b) = Huu(a, b) || (*Pu)(r, b);
      }
  };
  if (has_u)
    for (int r = 0; r < nq_; ++r) addRow(qddPx_, &qddPu_, r);
  forEachCurvedTerm(k, [&](bool, int, CurvedOutput out, int idx, double) {
    switch (out) {
      case CurvedOutput::ContactAcc:
        addRow(accPx_, &accPu_, idx);
        break;
      case CurvedOutput::ContactForceLocal:
        addRow(flPx_, &flPu_, idx);
        break;
      case CurvedOutput::ContactKinematics:
        addRow(kinPx_, nullptr, idx);
        break;
    }
  });
}

void NmpcStageModel::rowSparsity(const RowSpec& s, Eigen::Ref<ocp::BoolMatrix> Px,
                                 Eigen::Ref<ocp::BoolMatrix> Pu, int r, bool has_u) const {
  Px.row(r).setConstant(false);
  if (has_u) Pu.row(r).setConstant(false);
  const int i = s.wheel;
  const int sdot = velOff_ + kObjIdx;
  // the OnObject flags are values, not structure: mark both wheels' forces
  auto objectGrf = [&](bool all) {
    for (int w = 0; w < 2; ++w)
      for (int b = all ? 0 : 2; b < 3; ++b) Pu(r, trb::grf(w) + b) = true;
  };
  switch (s.kind) {
    case Row::RollingContact:
      Px.row(r) = accPx_.row(3 * i + s.comp);
      Pu.row(r) = accPu_.row(3 * i + s.comp);
      break;
    case Row::SwingForce:
      Pu(r, trb::grf(i) + s.comp) = true;
      break;
    case Row::TouchdownVel:
      Px.row(r) = kinPx_.row(kKinBlock * i + kKinVc + s.comp);
      if (s.value != 0.0) Px(r, sdot) = true;
      break;
    case Row::TouchdownHeight:
    case Row::Clearance:
      Px.row(r) = kinPx_.row(kKinBlock * i + kKinPc + 2);
      break;
    case Row::ObjectStick:
    case Row::SlipDirection:
      Px(r, sdot) = true;
      Pu(r, kFo) = true;
      objectGrf(true);
      break;
    case Row::ObjectSlip:
    case Row::CoulombStick:
      Pu(r, kFo) = true;
      objectGrf(false);
      break;
    case Row::FrictionFace: {
      const int t = s.comp < 2 ? 0 : 1;
      Px.row(r) = flPx_.row(3 * i + t).array() || flPx_.row(3 * i + 2).array();
      Pu.row(r) = flPu_.row(3 * i + t).array() || flPu_.row(3 * i + 2).array();
      break;
    }
    case Row::NormalMax:
      Px.row(r) = flPx_.row(3 * i + 2);
      Pu.row(r) = flPu_.row(3 * i + 2);
      break;
  }
}

void NmpcStageModel::constraintSparsity(int k, Eigen::Ref<ocp::BoolMatrix> Cx,
                                        Eigen::Ref<ocp::BoolMatrix> Cu,
                                        Eigen::Ref<ocp::BoolMatrix> Gx,
                                        Eigen::Ref<ocp::BoolMatrix> Gu) const {
  const bool has_u = k < N_;
  for (int r = 0; r < nEq_[k]; ++r) rowSparsity(eqRow_[k][r], Cx, Cu, r, has_u);
  for (int r = 0; r < nIn_[k]; ++r) rowSparsity(inRow_[k][r], Gx, Gu, r, has_u);
}

void NmpcStageModel::dynamicsSparsity(int, Eigen::Ref<ocp::BoolMatrix> A,
                                      Eigen::Ref<ocp::BoolMatrix> B) const {
  A.setConstant(false);
  B.setConstant(false);
  for (int i = 0; i < nq_; ++i) {
    A(i, i) = true;
    A(i, nq_ + i) = true;
    A(nq_ + i, nq_ + i) = true;
  }
  for (int j = 0; j < nx_; ++j)
    for (int i = 0; i < nq_; ++i)
      if (qddPx_(i, j)) A(i, j) = A(nq_ + i, j) = true;
  for (int j = 0; j < nu_; ++j)
    for (int i = 0; i < nq_; ++i)
      if (qddPu_(i, j)) B(i, j) = B(nq_ + i, j) = true;
}

}  // namespace pedi
