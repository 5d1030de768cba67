// Ipopt back end for OcpProblem (sparse NLP transcription).
#include "pedi/solvers/ipopt_ocp_solver.hpp"
#include "pedi/solvers/riccati_ipm_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace pedi::ocp {

namespace {
constexpr double kIpoptInf = 2e19;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Ipopt::Index;
using Ipopt::Number;

struct Triplet {
  int row, col;
};

// The NLP seen by Ipopt. Variables: stage k at offset k*(nx+nu): [x_k; u_k] (x_N last).
// Constraints: x_0 - x0 = 0; per stage k: F_k - x_{k+1} = 0 (k<N), c_k = 0, g_k <= 0.
class OcpTnlp : public Ipopt::TNLP {
 public:
  OcpTnlp(OcpProblem& p, OcpSolution& sol, SolverStats& st, bool sparse)
      : p_(p), sol_(sol), st_(st), sparse_(sparse), N_(p.N()), nx_(p.nx()), nu_(p.nu()) {
    const int N = N_;
    f_.assign(N, VectorXd::Zero(nx_));
    A_.assign(N, MatrixXd::Zero(nx_, nx_));
    B_.assign(N, MatrixXd::Zero(nx_, nu_));
    c_.resize(N + 1);
    Cx_.resize(N + 1);
    Cu_.resize(N + 1);
    g_.resize(N + 1);
    Gx_.resize(N + 1);
    Gu_.resize(N + 1);
    nc_.resize(N + 1);
    ng_.resize(N + 1);
    con_off_.resize(N + 2);
  }

  bool warm = false;
  bool have_duals = false;

  int nuk(int k) const { return k < N_ ? nu_ : 0; }
  int nc(int k) const { return nc_[k]; }  ///< active equalities of the last setup()
  int ng(int k) const { return ng_[k]; }  ///< active inequalities of the last setup()
  int voff(int k) const { return k * (nx_ + nu_); }

  // Per-solve structure (active constraint sizes, sparsity, Hessian pattern).
  void setup() {
    StageModel& m = p_.model();
    int r = nx_;
    for (int k = 0; k <= N_; ++k) {
      nc_[k] = m.numEqualities(k);
      ng_[k] = m.numInequalities(k);
      c_[k].setZero(nc_[k]);
      Cx_[k].setZero(nc_[k], nx_);
      Cu_[k].setZero(nc_[k], nuk(k));
      g_[k].setZero(ng_[k]);
      Gx_[k].setZero(ng_[k], nx_);
      Gu_[k].setZero(ng_[k], nuk(k));
      con_off_[k] = r;
      r += (k < N_ ? nx_ : 0) + nc_[k] + ng_[k];
    }
    m_ = r;
    n_ = N_ * (nx_ + nu_) + nx_;
    // Jacobian pattern
    jac_.clear();
    jac_src_.clear();
    for (int i = 0; i < nx_; ++i) addJ(i, i, Src{-1, 0, i, i});  // initial state
    BoolMatrix pa(nx_, nx_), pb(nx_, nu_);
    for (int k = 0; k <= N_; ++k) {
      int r0 = con_off_[k];
      if (k < N_) {
        pa.setConstant(true);
        pb.setConstant(true);
        if (sparse_) m.dynamicsSparsity(k, pa, pb);
        for (int j = 0; j < nx_; ++j)
          for (int i = 0; i < nx_; ++i)
            if (pa(i, j)) addJ(r0 + i, voff(k) + j, Src{k, 1, i, j});
        for (int j = 0; j < nu_; ++j)
          for (int i = 0; i < nx_; ++i)
            if (pb(i, j)) addJ(r0 + i, voff(k) + nx_ + j, Src{k, 2, i, j});
        for (int i = 0; i < nx_; ++i) addJ(r0 + i, voff(k + 1) + i, Src{k, 0, i, i});
        r0 += nx_;
      }
      BoolMatrix cx(nc_[k], nx_), cu(nc_[k], nuk(k)), gx(ng_[k], nx_), gu(ng_[k], nuk(k));
      cx.setConstant(true), cu.setConstant(true), gx.setConstant(true), gu.setConstant(true);
      if (sparse_) m.constraintSparsity(k, cx, cu, gx, gu);
      for (int i = 0; i < nc_[k]; ++i) {
        for (int j = 0; j < nx_; ++j)
          if (cx(i, j)) addJ(r0 + i, voff(k) + j, Src{k, 3, i, j});
        for (int j = 0; j < nuk(k); ++j)
          if (cu(i, j)) addJ(r0 + i, voff(k) + nx_ + j, Src{k, 4, i, j});
      }
      r0 += nc_[k];
      for (int i = 0; i < ng_[k]; ++i) {
        for (int j = 0; j < nx_; ++j)
          if (gx(i, j)) addJ(r0 + i, voff(k) + j, Src{k, 5, i, j});
        for (int j = 0; j < nuk(k); ++j)
          if (gu(i, j)) addJ(r0 + i, voff(k) + nx_ + j, Src{k, 6, i, j});
      }
    }
    // Hessian pattern: lower triangle of each stage block [x; u] of the cost Hessian, plus the
    // constraint curvature's pattern with the exact Hessian
    hes_.clear();
    hes_val_.clear();
    hes_ij_.clear();
    Hk_.resize(N_ + 1);
    for (int k = 0; k <= N_; ++k) {
      const StageCost& c = p_.cost[k];
      const int nv = nx_ + nuk(k);
      MatrixXd H(nv, nv);
      H.topLeftCorner(nx_, nx_) = c.Q;
      H.topRightCorner(nx_, nuk(k)) = c.M;
      H.bottomLeftCorner(nuk(k), nx_) = c.M.transpose();
      H.bottomRightCorner(nuk(k), nuk(k)) = c.R;
      BoolMatrix pat = BoolMatrix::Constant(nv, nv, false);
      if (exact_hessian) {
        BoolMatrix pxx(nx_, nx_), pxu(nx_, nuk(k)), puu(nuk(k), nuk(k));
        pxx.setConstant(true), pxu.setConstant(true), puu.setConstant(true);
        if (sparse_) m.constraintHessianSparsity(k, pxx, pxu, puu);
        pat.topLeftCorner(nx_, nx_) = pxx;
        pat.bottomLeftCorner(nuk(k), nx_) = pxu.transpose();
        pat.bottomRightCorner(nuk(k), nuk(k)) = puu;
        Hk_[k].setZero(nv, nv);
      }
      for (int j = 0; j < nv; ++j)
        for (int i = j; i < nv; ++i) {
          const double v = 0.5 * (H(i, j) + H(j, i));
          if (v != 0.0 || pat(i, j) || pat(j, i)) {
            hes_.push_back({voff(k) + i, voff(k) + j});
            hes_val_.push_back(v);
            hes_ij_.push_back(Src{k, 0, i, j});
          }
        }
    }
  }

  /// Exact Lagrangian Hessian (the model must have constraintHessian()); set before setup().
  bool exact_hessian = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = static_cast<Index>(jac_.size());
    nnz_h_lag = static_cast<Index>(hes_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    auto clip = [](double v) { return std::isinf(v) ? (v > 0 ? kIpoptInf : -kIpoptInf) : v; };
    for (int k = 0; k <= N_; ++k) {
      for (int i = 0; i < nx_; ++i) {
        x_l[voff(k) + i] = k > 0 ? clip(p_.x_lb[k][i]) : -kIpoptInf;
        x_u[voff(k) + i] = k > 0 ? clip(p_.x_ub[k][i]) : kIpoptInf;
      }
      for (int i = 0; i < nuk(k); ++i) {
        x_l[voff(k) + nx_ + i] = clip(p_.u_lb[k][i]);
        x_u[voff(k) + nx_ + i] = clip(p_.u_ub[k][i]);
      }
    }
    for (int i = 0; i < m_; ++i) g_l[i] = g_u[i] = 0.0;
    for (int k = 0; k <= N_; ++k) {
      const int r0 = con_off_[k] + (k < N_ ? nx_ : 0) + nc_[k];
      for (int i = 0; i < ng_[k]; ++i) g_l[r0 + i] = -kIpoptInf;
    }
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index, bool init_lambda, Number* lambda) override {
    if (init_x) {
      for (int k = 0; k <= N_; ++k) {
        for (int i = 0; i < nx_; ++i) x[voff(k) + i] = warm ? sol_.x[k][i] : p_.x0[i];
        for (int i = 0; i < nuk(k); ++i)
          x[voff(k) + nx_ + i] = warm ? sol_.u[k][i] : p_.cost[k].u_ref[i];
      }
    }
    if (init_z) {
      for (int k = 0; k <= N_; ++k) {
        for (int i = 0; i < nx_; ++i) {
          z_L[voff(k) + i] = have_duals ? sol_.z_x_lb[k][i] : 0.0;
          z_U[voff(k) + i] = have_duals ? sol_.z_x_ub[k][i] : 0.0;
        }
        for (int i = 0; i < nuk(k); ++i) {
          z_L[voff(k) + nx_ + i] = have_duals ? sol_.z_u_lb[k][i] : 0.0;
          z_U[voff(k) + nx_ + i] = have_duals ? sol_.z_u_ub[k][i] : 0.0;
        }
      }
    }
    if (init_lambda) {
      for (int i = 0; i < nx_; ++i) lambda[i] = have_duals ? -sol_.lam[0][i] : 0.0;
      for (int k = 0; k <= N_; ++k) {
        int r0 = con_off_[k];
        if (k < N_) {
          for (int i = 0; i < nx_; ++i) lambda[r0 + i] = have_duals ? sol_.lam[k + 1][i] : 0.0;
          r0 += nx_;
        }
        for (int i = 0; i < nc_[k]; ++i) lambda[r0 + i] = have_duals ? sol_.mu[k][i] : 0.0;
        r0 += nc_[k];
        for (int i = 0; i < ng_[k]; ++i) lambda[r0 + i] = have_duals ? sol_.z[k][i] : 0.0;
      }
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    double f = 0.0;
    for (int k = 0; k <= N_; ++k) {
      const StageCost& c = p_.cost[k];
      Eigen::Map<const VectorXd> xk(x + voff(k), nx_);
      const VectorXd dx = xk - c.x_ref;
      f += 0.5 * dx.dot(c.Q * dx) + c.q.dot(xk);
      if (k < N_) {
        Eigen::Map<const VectorXd> uk(x + voff(k) + nx_, nu_);
        const VectorXd du = uk - c.u_ref;
        f += 0.5 * du.dot(c.R * du) + dx.dot(c.M * du) + c.r.dot(uk);
      }
    }
    obj = f;
    return std::isfinite(f);
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    for (int k = 0; k <= N_; ++k) {
      const StageCost& c = p_.cost[k];
      Eigen::Map<const VectorXd> xk(x + voff(k), nx_);
      Eigen::Map<VectorXd> gx(grad + voff(k), nx_);
      const VectorXd dx = xk - c.x_ref;
      gx = c.Q * dx + c.q;
      if (k < N_) {
        Eigen::Map<const VectorXd> uk(x + voff(k) + nx_, nu_);
        Eigen::Map<VectorXd> gu(grad + voff(k) + nx_, nu_);
        const VectorXd du = uk - c.u_ref;
        gx += c.M * du;
        gu = c.R * du + c.M.transpose() * dx + c.r;
      }
    }
    return true;
  }

  bool evalModel(const Number* x, bool jac) {
    StageModel& m = p_.model();
    const VectorXd empty(0);
    for (int k = 0; k <= N_; ++k) {
      Eigen::Map<const VectorXd> xk(x + voff(k), nx_);
      const VectorXd xv = xk;
      const VectorXd uv =
          k < N_ ? VectorXd(Eigen::Map<const VectorXd>(x + voff(k) + nx_, nu_)) : empty;
      if (k < N_ && !m.dynamics(k, xv, uv, f_[k], A_[k], B_[k], jac)) return false;
      if (nc_[k] > 0 && !m.equalities(k, xv, uv, c_[k], Cx_[k], Cu_[k], jac)) return false;
      if (ng_[k] > 0 && !m.inequalities(k, xv, uv, g_[k], Gx_[k], Gu_[k], jac)) return false;
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    if (!evalModel(x, false)) return false;
    for (int i = 0; i < nx_; ++i) g[i] = x[i] - p_.x0[i];
    for (int k = 0; k <= N_; ++k) {
      int r0 = con_off_[k];
      if (k < N_) {
        for (int i = 0; i < nx_; ++i) g[r0 + i] = f_[k][i] - x[voff(k + 1) + i];
        r0 += nx_;
      }
      for (int i = 0; i < nc_[k]; ++i) g[r0 + i] = c_[k][i];
      r0 += nc_[k];
      for (int i = 0; i < ng_[k]; ++i) g[r0 + i] = g_[k][i];
    }
    for (int i = 0; i < m_; ++i)
      if (!std::isfinite(g[i])) return false;
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (size_t i = 0; i < jac_.size(); ++i) iRow[i] = jac_[i].row, jCol[i] = jac_[i].col;
      return true;
    }
    if (!evalModel(x, true)) return false;
    for (size_t i = 0; i < jac_.size(); ++i) {
      const Src& s = jac_src_[i];
      double v = 0.0;
      switch (s.what) {
        case 0:
          v = s.k < 0 ? 1.0 : -1.0;
          break;
        case 1:
          v = A_[s.k](s.i, s.j);
          break;
        case 2:
          v = B_[s.k](s.i, s.j);
          break;
        case 3:
          v = Cx_[s.k](s.i, s.j);
          break;
        case 4:
          v = Cu_[s.k](s.i, s.j);
          break;
        case 5:
          v = Gx_[s.k](s.i, s.j);
          break;
        case 6:
          v = Gu_[s.k](s.i, s.j);
          break;
      }
      values[i] = v;
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (size_t i = 0; i < hes_.size(); ++i) iRow[i] = hes_[i].row, jCol[i] = hes_[i].col;
      return true;
    }
    if (!exact_hessian) {
      for (size_t i = 0; i < hes_.size(); ++i) values[i] = obj_factor * hes_val_[i];
      return true;
    }
    // constraint curvature per stage: Ipopt's lambda rows are [x_0 - x0; per stage k:
    // F_k - x_{k+1}, c_k, g_k], so the dynamics multiplier of stage k is lam_{k+1}
    StageModel& m = p_.model();
    const VectorXd empty(0);
    for (int k = 0; k <= N_; ++k) {
      const VectorXd xv = Eigen::Map<const VectorXd>(x + voff(k), nx_);
      const VectorXd uv =
          k < N_ ? VectorXd(Eigen::Map<const VectorXd>(x + voff(k) + nx_, nu_)) : empty;
      int r0 = con_off_[k];
      const VectorXd lam = k < N_ ? VectorXd(Eigen::Map<const VectorXd>(lambda + r0, nx_)) : empty;
      r0 += k < N_ ? nx_ : 0;
      const VectorXd mu = Eigen::Map<const VectorXd>(lambda + r0, nc_[k]);
      const VectorXd z = Eigen::Map<const VectorXd>(lambda + r0 + nc_[k], ng_[k]);
      MatrixXd& H = Hk_[k];
      H.setZero();
      const int nu = nuk(k);
      if (!m.constraintHessian(k, xv, uv, lam, mu, z, H.topLeftCorner(nx_, nx_),
                               H.topRightCorner(nx_, nu), H.bottomRightCorner(nu, nu)))
        return false;
    }
    for (size_t i = 0; i < hes_.size(); ++i) {
      const Src& s = hes_ij_[i];
      const MatrixXd& H = Hk_[s.k];
      // (i >= j): the u-x block is the transpose of the Hxu block written above
      const double c = s.j >= nx_ ? H(s.i, s.j) : (s.i >= nx_ ? H(s.j, s.i) : H(s.i, s.j));
      values[i] = obj_factor * hes_val_[i] + c;
    }
    return std::all_of(values, values + hes_.size(), [](double v) { return std::isfinite(v); });
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number* z_L,
                         const Number* z_U, Index, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    ret_ = status;
    for (int k = 0; k <= N_; ++k) {
      for (int i = 0; i < nx_; ++i) {
        sol_.x[k][i] = x[voff(k) + i];
        sol_.z_x_lb[k][i] = z_L[voff(k) + i];
        sol_.z_x_ub[k][i] = z_U[voff(k) + i];
      }
      for (int i = 0; i < nuk(k); ++i) {
        sol_.u[k][i] = x[voff(k) + nx_ + i];
        sol_.z_u_lb[k][i] = z_L[voff(k) + nx_ + i];
        sol_.z_u_ub[k][i] = z_U[voff(k) + nx_ + i];
      }
    }
    for (int i = 0; i < nx_; ++i) sol_.lam[0][i] = -lambda[i];
    for (int k = 0; k <= N_; ++k) {
      int r0 = con_off_[k];
      if (k < N_) {
        for (int i = 0; i < nx_; ++i) sol_.lam[k + 1][i] = lambda[r0 + i];
        r0 += nx_;
      }
      sol_.mu[k].setZero();
      sol_.z[k].setZero();
      for (int i = 0; i < nc_[k]; ++i) sol_.mu[k][i] = lambda[r0 + i];
      r0 += nc_[k];
      for (int i = 0; i < ng_[k]; ++i) sol_.z[k][i] = lambda[r0 + i];
    }
    st_.objective = obj_value;
    if (ip_data) st_.iterations = ip_data->iter_count();
    if (ip_cq && ip_data) {
      try {
        st_.primal_residual = ip_cq->curr_nlp_constraint_violation(Ipopt::NORM_MAX);
        st_.dual_residual = ip_cq->curr_dual_infeasibility(Ipopt::NORM_MAX);
        st_.complementarity = ip_cq->curr_complementarity(0.0, Ipopt::NORM_MAX);
        st_.barrier = ip_data->curr_mu();
      } catch (...) {
      }
    }
  }

  Ipopt::SolverReturn ret_ = Ipopt::INTERNAL_ERROR;

 private:
  struct Src {
    int k, what, i, j;
  };
  void addJ(int r, int c, Src s) {
    jac_.push_back({r, c});
    jac_src_.push_back(s);
  }

  OcpProblem& p_;
  OcpSolution& sol_;
  SolverStats& st_;
  bool sparse_;
  int N_, nx_, nu_;
  int n_ = 0, m_ = 0;
  std::vector<VectorXd> f_;
  std::vector<MatrixXd> A_, B_;
  std::vector<VectorXd> c_, g_;
  std::vector<MatrixXd> Cx_, Cu_, Gx_, Gu_;
  std::vector<int> nc_, ng_, con_off_;
  std::vector<Triplet> jac_, hes_;
  std::vector<Src> jac_src_;
  std::vector<double> hes_val_;
  std::vector<Src> hes_ij_;   ///< stage and [x; u] entry of each Hessian non-zero
  std::vector<MatrixXd> Hk_;  ///< per-stage constraint curvature scratch ([x; u])
};

}  // namespace

struct IpoptOcpSolver::Impl {
  OcpProblem& prob;
  Options opt;
  OcpSolution sol;
  SolverStats st;
  SolverStatus status = SolverStatus::InvalidInput;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<OcpTnlp> nlp;
  bool have_guess = false, have_duals = false;

  Impl(OcpProblem& p, const Options& o) : prob(p), opt(o), sol(p) {
    app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    nlp = new OcpTnlp(prob, sol, st, opt.exploit_sparsity);
  }

  SolverStatus solve() {
    const auto t0 = std::chrono::steady_clock::now();
    st = SolverStats{};
    if (prob.check() != ProblemCheck::Ok || !opt.check().ok())
      return status = SolverStatus::InvalidInput;
    try {
      Ipopt::OptionsList& o = *app->Options();
      o.SetIntegerValue("print_level", opt.print_level);
      o.SetStringValue("sb", "yes");
      o.SetIntegerValue("max_iter", opt.max_iterations);
      o.SetNumericValue("max_cpu_time", opt.time_limit_s);
      o.SetNumericValue("tol", opt.tol);
      // Ipopt's own defaults accept unscaled violations up to 1e-4: hold them to tol as well,
      // so that Solved means what stats() reports (the dual test stays Ipopt's scaled one).
      o.SetNumericValue("constr_viol_tol", opt.tol);
      o.SetNumericValue("compl_inf_tol", opt.tol);
      o.SetNumericValue("bound_relax_factor", opt.bound_relax_factor);
      o.SetStringValue("linear_solver", opt.linear_solver);
      const bool exact = opt.exact_hessian && prob.model().hasConstraintHessian();
      o.SetStringValue("hessian_constant", exact ? "no" : "yes");
      o.SetStringValue("mu_strategy", "monotone");
      if (have_guess) {
        o.SetStringValue("warm_start_init_point", "yes");
        o.SetNumericValue("warm_start_bound_push", opt.warm_start_bound_push);
        o.SetNumericValue("warm_start_mult_bound_push", opt.warm_start_mult_bound_push);
        o.SetNumericValue("mu_init", opt.mu_init_warm);
      } else {
        o.SetStringValue("warm_start_init_point", "no");
        o.SetNumericValue("mu_init", opt.mu_init);
      }
      if (app->Initialize() != Ipopt::Solve_Succeeded) return status = SolverStatus::InvalidInput;
      nlp->warm = have_guess;
      nlp->have_duals = have_guess && have_duals;
      nlp->exact_hessian = exact;
      nlp->setup();
      const Ipopt::ApplicationReturnStatus r = app->OptimizeTNLP(nlp);
      switch (r) {
        case Ipopt::Solve_Succeeded:
          status = SolverStatus::Solved;
          break;
        case Ipopt::Solved_To_Acceptable_Level:  // a looser tolerance than tol: not Solved
          status = SolverStatus::MaxIterations;
          break;
        case Ipopt::Maximum_Iterations_Exceeded:
          status = SolverStatus::MaxIterations;
          break;
        case Ipopt::Maximum_CpuTime_Exceeded:
          status = SolverStatus::TimeLimit;
          break;
        case Ipopt::Infeasible_Problem_Detected:
          status = SolverStatus::Infeasible;
          break;
        case Ipopt::Invalid_Problem_Definition:
        case Ipopt::Invalid_Option:
        case Ipopt::Not_Enough_Degrees_Of_Freedom:
          status = SolverStatus::InvalidInput;
          break;
        default:
          status = SolverStatus::NumericalFailure;
      }
      have_guess = true;
      have_duals = true;
    } catch (...) {
      status = SolverStatus::NumericalFailure;
    }
    st.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return status;
  }

  // x_k <- x_{k+1}, u_k <- u_{k+1}, lam_k <- lam_{k+1} (the last stage's repeated). The other
  // duals move from k+1 to k where stage k+1 has the same rows (equality / inequality counts of
  // the last solve; the same finite bound), else they are reset to the cold-start value 0 (as
  // get_starting_point without duals); all of stage N-1's are (the terminal stage's differ).
  void shift() {
    const int N = prob.N();
    auto bound = [](double b) { return std::isfinite(b); };
    for (int k = 0; k < N; ++k) {
      const bool last = k + 1 == N;
      sol.x[k] = sol.x[k + 1];
      sol.lam[k] = sol.lam[k + 1];
      const int nc = nlp->nc(k), ng = nlp->ng(k);
      const bool eq = !last && nc == nlp->nc(k + 1), in = !last && ng == nlp->ng(k + 1);
      if (eq) sol.mu[k].head(nc) = sol.mu[k + 1].head(nc);
      sol.mu[k].tail(sol.mu[k].size() - (eq ? nc : 0)).setZero();
      if (in) sol.z[k].head(ng) = sol.z[k + 1].head(ng);
      sol.z[k].tail(sol.z[k].size() - (in ? ng : 0)).setZero();
      for (int i = 0; i < prob.nx(); ++i) {
        const bool lb = !last && k > 0 && bound(prob.x_lb[k][i]) && bound(prob.x_lb[k + 1][i]);
        const bool ub = !last && k > 0 && bound(prob.x_ub[k][i]) && bound(prob.x_ub[k + 1][i]);
        sol.z_x_lb[k][i] = lb ? sol.z_x_lb[k + 1][i] : 0.0;
        sol.z_x_ub[k][i] = ub ? sol.z_x_ub[k + 1][i] : 0.0;
      }
      for (int i = 0; i < prob.nu(); ++i) {
        if (last) {
          sol.z_u_lb[k][i] = sol.z_u_ub[k][i] = 0.0;
          continue;
        }
        sol.u[k][i] = sol.u[k + 1][i];
        const bool lb = bound(prob.u_lb[k][i]) && bound(prob.u_lb[k + 1][i]);
        const bool ub = bound(prob.u_ub[k][i]) && bound(prob.u_ub[k + 1][i]);
        sol.z_u_lb[k][i] = lb ? sol.z_u_lb[k + 1][i] : 0.0;
        sol.z_u_ub[k][i] = ub ? sol.z_u_ub[k + 1][i] : 0.0;
      }
    }
  }
};

OptionCheck IpoptOcpOptions::check() const {
  const OptionCheck common = CommonSolverOptions::check();
  if (!common.ok()) return common;
  if (print_level < 0 || print_level > 12) return {"print_level", "must be in [0, 12]"};
  if (linear_solver.empty()) return {"linear_solver", "must name a linear solver"};
  if (!(std::isfinite(bound_relax_factor) && bound_relax_factor >= 0.0))
    return {"bound_relax_factor", "must be finite and >= 0"};
  if (!(std::isfinite(warm_start_bound_push) && warm_start_bound_push > 0.0))
    return {"warm_start_bound_push", "must be finite and > 0"};
  if (!(std::isfinite(warm_start_mult_bound_push) && warm_start_mult_bound_push > 0.0))
    return {"warm_start_mult_bound_push", "must be finite and > 0"};
  return {};
}

IpoptOcpSolver::IpoptOcpSolver(OcpProblem& problem, const Options& options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
IpoptOcpSolver::~IpoptOcpSolver() = default;
SolverStatus IpoptOcpSolver::solve() { return impl_->solve(); }
void IpoptOcpSolver::reset() {
  impl_->have_guess = false;
  impl_->have_duals = false;
}
void IpoptOcpSolver::setInitialGuess(const OcpSolution& g) {
  const OcpProblem& p = impl_->prob;
  if (static_cast<int>(g.x.size()) != p.N() + 1 || static_cast<int>(g.u.size()) != p.N()) return;
  for (int k = 0; k <= p.N(); ++k) {
    if (g.x[k].size() != p.nx()) return;
    if (k < p.N() && g.u[k].size() != p.nu()) return;
  }
  for (int k = 0; k <= p.N(); ++k) {
    impl_->sol.x[k] = g.x[k];
    if (k < p.N()) impl_->sol.u[k] = g.u[k];
  }
  bool duals = g.lam.size() == impl_->sol.lam.size() && g.mu.size() == impl_->sol.mu.size() &&
               g.z.size() == impl_->sol.z.size() && g.z_u_lb.size() == impl_->sol.z_u_lb.size() &&
               g.z_x_lb.size() == impl_->sol.z_x_lb.size();
  for (size_t k = 0; duals && k < g.mu.size(); ++k)
    duals = g.mu[k].size() == impl_->sol.mu[k].size() && g.z[k].size() == impl_->sol.z[k].size();
  if (duals) {
    impl_->sol.lam = g.lam;
    impl_->sol.mu = g.mu;
    impl_->sol.z = g.z;
    impl_->sol.z_u_lb = g.z_u_lb;
    impl_->sol.z_u_ub = g.z_u_ub;
    impl_->sol.z_x_lb = g.z_x_lb;
    impl_->sol.z_x_ub = g.z_x_ub;
  }
  impl_->have_guess = true;
  impl_->have_duals = duals;
}
void IpoptOcpSolver::shift() { impl_->shift(); }
SolverStatus IpoptOcpSolver::prepare() { return SolverStatus::NotSupported; }
SolverStatus IpoptOcpSolver::feedback(const Eigen::Ref<const Eigen::VectorXd>&) {
  return SolverStatus::NotSupported;
}
const OcpSolution& IpoptOcpSolver::solution() const { return impl_->sol; }
const SolverStats& IpoptOcpSolver::stats() const { return impl_->st; }
SolverStatus IpoptOcpSolver::status() const { return impl_->status; }
OcpProblem& IpoptOcpSolver::problem() { return impl_->prob; }
IpoptOcpSolver::Options& IpoptOcpSolver::options() { return impl_->opt; }

// ---------------------------------------------------------------------------------------------
std::unique_ptr<OcpSolver> makeOcpSolver(SolverBackend backend, OcpProblem& problem,
                                         const CommonSolverOptions& options) {
  if (backend == SolverBackend::Ipopt) {
    IpoptOcpOptions o;
    static_cast<CommonSolverOptions&>(o) = options;
    return std::make_unique<IpoptOcpSolver>(problem, o);
  }
  RiccatiIpmOptions o;
  static_cast<CommonSolverOptions&>(o) = options;
  return std::make_unique<RiccatiIpmSolver>(problem, o);
}

}  // namespace pedi::ocp
