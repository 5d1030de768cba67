#pragma once
// Hand-written nonlinear OCP test problems with exact Jacobians (checked against finite
// differences in test_ocp_models.cpp). Used by the OCP tests and benchmarks.
//
//  * WheeledPlanarModel (nx = 10, nu = 5): a sagittal torso + wheel, leg force f = (fx, fz) on the
//    torso (its reaction on the wheel), wheel torque reaction tau on the torso, ground force
//    lambda = (lx, lz) on the wheel. Stance stages: vertical wheel acceleration = 0 (equality)
//    and a friction pyramid; swing stages: lambda = 0; a waypoint stage with a state-only
//    equality (torso above the wheel) and state-only terminal equalities. Leg-length limits are
//    nonlinear state inequalities.
//  * MassChainModel (nx = 28, nu = 14, TRB size): 7 point masses in a vertical plane on
//    nonlinear springs from a fixed anchor, force input on every mass. "Contact" masses have an
//    acceleration-level equality a_i(x, u) = 0 (2 rows each, schedule per stage), friction-like
//    pyramids on the inputs, nonlinear maximum spring lengths.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>

#include "pedi/ocp/ocp_problem.hpp"
#include "pedi/ocp/stage_model.hpp"

namespace pedi::ocp::testing {

// ---------------------------------------------------------------------------------------------
class WheeledPlanarModel : public StageModel {
 public:
  static constexpr int kNx = 10, kNu = 5;
  double mb = 10.0, mw = 1.0, Ib = 0.5, g = 9.81, mu = 0.4, dt = 0.02, Lmin = 0.2, Lmax = 0.45;
  int N;
  int swing_begin, swing_end;  ///< stages [begin, end) are in swing
  int waypoint;                ///< stage with the state-only equality xb - xw = 0

  explicit WheeledPlanarModel(int N_)
      : StageModel(kNx, kNu), N(N_), swing_begin(N_ / 3), swing_end(N_ / 3 + 4), waypoint(N_ - 5) {}

  bool swing(int k) const { return k >= swing_begin && k < swing_end; }

  // accelerations [axb, azb, ath, axw, azw] and their Jacobians w.r.t. q (5) and u (5)
  void accel(const double* x, const double* u, double* a, double* Jq, double* Ju) const {
    const double rx = x[3] - x[0], rz = x[4] - x[1];
    const double fx = u[0], fz = u[1], tau = u[2], lx = u[3], lz = u[4];
    a[0] = fx / mb;
    a[1] = fz / mb - g;
    a[2] = (rx * fz - rz * fx - tau) / Ib;
    a[3] = (-fx + lx) / mw;
    a[4] = (-fz + lz) / mw - g;
    if (!Jq) return;
    for (int i = 0; i < 25; ++i) Jq[i] = 0.0, Ju[i] = 0.0;
    auto JQ = [&](int r, int c) -> double& { return Jq[r + 5 * c]; };
    auto JU = [&](int r, int c) -> double& { return Ju[r + 5 * c]; };
    JQ(2, 0) = -fz / Ib;
    JQ(2, 3) = fz / Ib;
    JQ(2, 1) = fx / Ib;
    JQ(2, 4) = -fx / Ib;
    JU(0, 0) = 1.0 / mb;
    JU(1, 1) = 1.0 / mb;
    JU(2, 0) = -rz / Ib;
    JU(2, 1) = rx / Ib;
    JU(2, 2) = -1.0 / Ib;
    JU(3, 0) = -1.0 / mw;
    JU(3, 3) = 1.0 / mw;
    JU(4, 1) = -1.0 / mw;
    JU(4, 4) = 1.0 / mw;
  }

  bool dynamics(int, const ConstVecRef& x, const ConstVecRef& u, VecRef xn, MatRef A, MatRef B,
                bool jac) override {
    double a[5], Jq[25], Ju[25];
    accel(x.data(), u.data(), a, jac ? Jq : nullptr, jac ? Ju : nullptr);
    for (int i = 0; i < 5; ++i) {
      xn[5 + i] = x[5 + i] + dt * a[i];
      xn[i] = x[i] + dt * xn[5 + i];
    }
    if (!jac) return true;
    A.setZero();
    B.setZero();
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        A(5 + i, j) = dt * Jq[i + 5 * j];
        A(i, j) = dt * dt * Jq[i + 5 * j];
        B(5 + i, j) = dt * Ju[i + 5 * j];
        B(i, j) = dt * dt * Ju[i + 5 * j];
      }
      A(i, i) += 1.0;
      A(5 + i, 5 + i) += 1.0;
      A(i, 5 + i) += dt;
    }
    return true;
  }

  int maxEqualities(int k) const override {
    if (k == N) return 2;
    return (swing(k) ? 2 : 1) + (k == waypoint ? 1 : 0);
  }
  bool equalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef c, MatRef Cx, MatRef Cu,
                  bool jac) override {
    if (jac) {
      Cx.setZero();
      Cu.setZero();
    }
    if (k == N) {  // terminal: vzb = 0, wth = 0
      c[0] = x[6];
      c[1] = x[7];
      if (jac) Cx(0, 6) = 1.0, Cx(1, 7) = 1.0;
      return true;
    }
    int r = 0;
    if (swing(k)) {
      c[r] = u[3];
      if (jac) Cu(r, 3) = 1.0;
      ++r;
      c[r] = u[4];
      if (jac) Cu(r, 4) = 1.0;
      ++r;
    } else {  // vertical wheel acceleration = 0 (scaled by mw)
      c[r] = -u[1] + u[4] - mw * g;
      if (jac) Cu(r, 1) = -1.0, Cu(r, 4) = 1.0;
      ++r;
    }
    if (k == waypoint) {
      c[r] = x[0] - x[3];
      if (jac) Cx(r, 0) = 1.0, Cx(r, 3) = -1.0;
      ++r;
    }
    return true;
  }

  int maxInequalities(int k) const override { return (k < N && !swing(k)) ? 4 : 2; }
  bool inequalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef gv, MatRef Gx,
                    MatRef Gu, bool jac) override {
    if (jac) {
      Gx.setZero();
      Gu.setZero();
    }
    const double rx = x[3] - x[0], rz = x[4] - x[1];
    const double L2 = rx * rx + rz * rz;
    gv[0] = L2 - Lmax * Lmax;
    gv[1] = Lmin * Lmin - L2;
    if (jac) {
      Gx(0, 0) = -2 * rx, Gx(0, 3) = 2 * rx, Gx(0, 1) = -2 * rz, Gx(0, 4) = 2 * rz;
      Gx.row(1) = -Gx.row(0);
    }
    if (k < N && !swing(k)) {
      gv[2] = u[3] - mu * u[4];
      gv[3] = -u[3] - mu * u[4];
      if (jac) Gu(2, 3) = 1.0, Gu(2, 4) = -mu, Gu(3, 3) = -1.0, Gu(3, 4) = -mu;
    }
    return true;
  }

  void dynamicsSparsity(int, Eigen::Ref<BoolMatrix> A, Eigen::Ref<BoolMatrix> B) const override {
    A.setConstant(false);
    B.setConstant(false);
    for (int i = 0; i < 5; ++i) {
      A(i, i) = A(5 + i, 5 + i) = A(i, 5 + i) = true;
    }
    for (int r : {2, 7})
      for (int c : {0, 1, 3, 4}) A(r, c) = true;
    for (int r = 0; r < 10; ++r)
      for (int c = 0; c < 5; ++c) B(r, c) = true;
  }

  /// A ready problem: accelerate from rest to vx_ref, raise the torso (leg-length limit active).
  /// With `mpc`, a shift-invariant variant for closed-loop use: no swing phase, no waypoint,
  /// velocity (not position) tracking in x.
  static OcpProblem makeProblem(int N, double vx_ref = 1.0, bool mpc = false) {
    auto model = std::make_shared<WheeledPlanarModel>(N);
    if (mpc) model->swing_begin = model->swing_end = model->waypoint = -1;
    OcpProblem p(N, model);
    Eigen::VectorXd x0(kNx);
    x0 << 0.0, 0.5, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0;
    p.x0 = x0;
    Eigen::VectorXd q(kNx);
    q << 1.0, 50.0, 20.0, 1.0, 50.0, 10.0, 1.0, 1.0, 10.0, 10.0;
    if (mpc) q[0] = q[3] = 0.0;
    Eigen::VectorXd r(kNu);
    r << 1e-3, 1e-3, 1e-2, 1e-3, 1e-3;
    for (int k = 0; k <= N; ++k) {
      Eigen::VectorXd xr = x0;
      xr[0] = vx_ref * model->dt * k;
      xr[3] = xr[0];
      xr[1] = 0.6;
      xr[5] = vx_ref;
      xr[8] = vx_ref;
      p.cost[k].x_ref = xr;
      p.cost[k].Q = q.asDiagonal();
      if (k < N) {
        p.cost[k].R = r.asDiagonal();
        p.cost[k].u_ref << 0.0, model->mb * model->g, 0.0, 0.0, (model->mb + model->mw) * model->g;
      }
    }
    p.cost[N].Q *= 10.0;
    Eigen::VectorXd lb(kNu), ub(kNu);
    lb << -100.0, -100.0, -5.0, -1e3, -std::numeric_limits<double>::infinity();
    ub << 100.0, 300.0, 5.0, 1e3, 400.0;
    p.setInputBounds(lb, ub);
    for (int k = 1; k <= N; ++k) p.x_lb[k][4] = 0.05;  // wheel stays above 5 cm
    return p;
  }
};

// ---------------------------------------------------------------------------------------------
class MassChainModel : public StageModel {
 public:
  static constexpr int kM = 7, kNx = 28, kNu = 14;
  double m = 1.0, kspring = 50.0, L0 = 0.25, damp = 0.5, g = 9.81, dt = 0.02, Lmax = 0.32, mu = 0.6,
         fric_offset = 15.0;
  int N;
  int phase = 0;  ///< time shift of the contact schedule (an MPC advances it by one per step)

  explicit MassChainModel(int N_) : StageModel(kNx, kNu), N(N_) {}

  /// Masses in "contact" (acceleration equality) at stage k: masses [first, kM).
  int contactFirst(int k) const {
    if (k >= N) return kM;
    return ((k + phase) % 10) < 6 ? 4 : 6;  // 3 masses (6 rows) or 1 mass (2 rows)
  }

  // Spring force on mass j from the spring to its predecessor (anchor for j = 0):
  // F(d) = -k (|d| - L0) d/|d|, d = p_j - p_{j-1}; dF/dd = -k I + k L0 (I/|d| - d d'/|d|^3).
  void spring(const double* d, double* F, double* J) const {
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1]);
    const double s = -kspring * (n - L0) / n;
    F[0] = s * d[0];
    F[1] = s * d[1];
    if (!J) return;
    const double a = -kspring + kspring * L0 / n, b = -kspring * L0 / (n * n * n);
    J[0] = a + b * d[0] * d[0];
    J[1] = b * d[0] * d[1];
    J[2] = J[1];
    J[3] = a + b * d[1] * d[1];
  }

  // Accelerations a (14) and da/dp (14x14, col-major) at (p, v, u); da/dv = -damp/m I,
  // da/du = I/m.
  void accel(const double* x, const double* u, double* a, Eigen::Matrix<double, 14, 14>* Jp) const {
    const double* p = x;
    const double* v = x + 14;
    for (int i = 0; i < 14; ++i) a[i] = (u[i] - damp * v[i]) / m;
    for (int i = 1; i < 14; i += 2) a[i] -= g;
    if (Jp) Jp->setZero();
    for (int j = 0; j < kM; ++j) {
      double d[2] = {p[2 * j], p[2 * j + 1]};
      if (j > 0) d[0] -= p[2 * j - 2], d[1] -= p[2 * j - 1];
      double F[2], J[4];
      spring(d, F, Jp ? J : nullptr);
      a[2 * j] += F[0] / m;
      a[2 * j + 1] += F[1] / m;
      if (j > 0) a[2 * j - 2] -= F[0] / m, a[2 * j - 1] -= F[1] / m;
      if (!Jp) continue;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
          const double Jrc = J[r + 2 * c] / m;
          (*Jp)(2 * j + r, 2 * j + c) += Jrc;
          if (j > 0) {
            (*Jp)(2 * j + r, 2 * j - 2 + c) -= Jrc;
            (*Jp)(2 * j - 2 + r, 2 * j + c) -= Jrc;
            (*Jp)(2 * j - 2 + r, 2 * j - 2 + c) += Jrc;
          }
        }
    }
  }

  bool dynamics(int, const ConstVecRef& x, const ConstVecRef& u, VecRef xn, MatRef A, MatRef B,
                bool jac) override {
    double a[14];
    Eigen::Matrix<double, 14, 14> Jp;
    accel(x.data(), u.data(), a, jac ? &Jp : nullptr);
    for (int i = 0; i < 14; ++i) {
      xn[14 + i] = x[14 + i] + dt * a[i];
      xn[i] = x[i] + dt * xn[14 + i];
    }
    if (!jac) return true;
    const double cv = 1.0 - dt * damp / m;  // d v+/d v
    A.setZero();
    B.setZero();
    A.block<14, 14>(14, 0) = dt * Jp;
    A.block<14, 14>(0, 0) = dt * dt * Jp;
    for (int i = 0; i < 14; ++i) {
      A(i, i) += 1.0;
      A(14 + i, 14 + i) = cv;
      A(i, 14 + i) = dt * cv;
      B(14 + i, i) = dt / m;
      B(i, i) = dt * dt / m;
    }
    return true;
  }

  int maxEqualities(int k) const override { return k == N ? 2 : 6; }
  int numEqualities(int k) const override { return k == N ? 2 : 2 * (kM - contactFirst(k)); }
  bool equalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef c, MatRef Cx, MatRef Cu,
                  bool jac) override {
    if (jac) {
      Cx.setZero();
      Cu.setZero();
    }
    if (k == N) {  // middle mass at rest
      c[0] = x[14 + 6];
      c[1] = x[14 + 7];
      if (jac) Cx(0, 20) = 1.0, Cx(1, 21) = 1.0;
      return true;
    }
    double a[14];
    Eigen::Matrix<double, 14, 14> Jp;
    accel(x.data(), u.data(), a, jac ? &Jp : nullptr);
    const int f = contactFirst(k);
    for (int r = 0; r < 2 * (kM - f); ++r) {
      const int i = 2 * f + r;
      c[r] = a[i];
      if (jac) {
        Cx.block(r, 0, 1, 14) = Jp.row(i);
        Cx(r, 14 + i) = -damp / m;
        Cu(r, i) = 1.0 / m;
      }
    }
    return true;
  }

  // 14 friction-like rows |u_ix| <= mu (u_iy + offset), 6 spring length rows |d_j|^2 <= Lmax^2
  int maxInequalities(int k) const override { return k < N ? 20 : 6; }
  bool inequalities(int k, const ConstVecRef& x, const ConstVecRef& u, VecRef gv, MatRef Gx,
                    MatRef Gu, bool jac) override {
    if (jac) {
      Gx.setZero();
      Gu.setZero();
    }
    for (int j = 1; j < kM; ++j) {
      const double dx = x[2 * j] - x[2 * j - 2], dy = x[2 * j + 1] - x[2 * j - 1];
      gv[j - 1] = dx * dx + dy * dy - Lmax * Lmax;
      if (jac) {
        Gx(j - 1, 2 * j) = 2 * dx, Gx(j - 1, 2 * j - 2) = -2 * dx;
        Gx(j - 1, 2 * j + 1) = 2 * dy, Gx(j - 1, 2 * j - 1) = -2 * dy;
      }
    }
    if (k < N) {
      for (int i = 0; i < kM; ++i) {
        gv[6 + 2 * i] = u[2 * i] - mu * (u[2 * i + 1] + fric_offset);
        gv[7 + 2 * i] = -u[2 * i] - mu * (u[2 * i + 1] + fric_offset);
        if (jac) {
          Gu(6 + 2 * i, 2 * i) = 1.0, Gu(6 + 2 * i, 2 * i + 1) = -mu;
          Gu(7 + 2 * i, 2 * i) = -1.0, Gu(7 + 2 * i, 2 * i + 1) = -mu;
        }
      }
    }
    return true;
  }

  void dynamicsSparsity(int, Eigen::Ref<BoolMatrix> A, Eigen::Ref<BoolMatrix> B) const override {
    A.setConstant(false);
    B.setConstant(false);
    for (int r = 0; r < 14; ++r)
      for (int c = 0; c < 14; ++c)
        if (std::abs(r / 2 - c / 2) <= 1) A(r, c) = A(14 + r, c) = true;
    for (int i = 0; i < 14; ++i) {
      A(i, 14 + i) = A(14 + i, 14 + i) = true;
      B(i, i) = B(14 + i, i) = true;
    }
  }

  void constraintSparsity(int k, Eigen::Ref<BoolMatrix> Cx, Eigen::Ref<BoolMatrix> Cu,
                          Eigen::Ref<BoolMatrix> Gx, Eigen::Ref<BoolMatrix> Gu) const override {
    Cx.setConstant(false);
    Cu.setConstant(false);
    Gx.setConstant(false);
    Gu.setConstant(false);
    if (k == N) {
      Cx(0, 20) = Cx(1, 21) = true;
    } else {
      const int f = contactFirst(k);
      for (int r = 0; r < 2 * (kM - f); ++r) {
        const int i = 2 * f + r, j = i / 2;
        for (int c = 0; c < 14; ++c)
          if (std::abs(c / 2 - j) <= 1) Cx(r, c) = true;
        Cx(r, 14 + i) = true;
        Cu(r, i) = true;
      }
    }
    for (int j = 1; j < kM; ++j)
      for (int c = 2 * j - 2; c < 2 * j + 2; ++c) Gx(j - 1, c) = true;
    if (k < N)
      for (int i = 0; i < kM; ++i)
        for (int r = 6 + 2 * i; r < 8 + 2 * i; ++r) Gu(r, 2 * i) = Gu(r, 2 * i + 1) = true;
  }

  /// Static equilibrium-ish initial chain hanging diagonally; the reference lifts the chain
  /// into a horizontal line, and the friction pyramids / spring limits become active.
  static Eigen::VectorXd initialState() {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx);
    for (int j = 0; j < kM; ++j) {
      x[2 * j] = 0.2 * (j + 1);
      x[2 * j + 1] = -0.15 * (j + 1);
    }
    return x;
  }

  static OcpProblem makeProblem(int N) {
    auto model = std::make_shared<MassChainModel>(N);
    OcpProblem p(N, model);
    p.x0 = initialState();
    Eigen::VectorXd xr = Eigen::VectorXd::Zero(kNx);
    for (int j = 0; j < kM; ++j) {
      xr[2 * j] = 0.23 * (j + 1);
      xr[2 * j + 1] = -0.1 * (j + 1);
    }
    Eigen::VectorXd q = Eigen::VectorXd::Constant(kNx, 1.0);
    q.head(14).setConstant(20.0);
    Eigen::MatrixXd R = 1e-2 * Eigen::MatrixXd::Identity(kNu, kNu);
    p.setStageWeights(q.asDiagonal(), R);
    p.setTerminalWeight(10.0 * Eigen::MatrixXd(q.asDiagonal()));
    p.setStateReference(xr);
    Eigen::VectorXd uref(kNu);
    for (int i = 0; i < kM; ++i) uref[2 * i] = 0.0, uref[2 * i + 1] = model->m * model->g;
    for (int k = 0; k < N; ++k) p.cost[k].u_ref = uref;
    p.setInputBounds(Eigen::VectorXd::Constant(kNu, -12.0), Eigen::VectorXd::Constant(kNu, 12.0));
    for (int k = 1; k <= N; ++k)
      for (int j = 0; j < kM; ++j) p.x_lb[k][2 * j + 1] = -1.2;
    return p;
  }
};

}  // namespace pedi::ocp::testing
