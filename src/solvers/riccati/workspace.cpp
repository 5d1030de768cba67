// Construction: every buffer is sized here, once.
#include "solvers/riccati/impl.hpp"

#include <algorithm>
#include <memory>

namespace pedi::ocp {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace riccati {

void StageWork::allocate(int nu_k, int nx, int nc_max_k, int ng_max_k, bool terminal) {
  nu = nu_k;
  nv = nu + nx;
  nc_max = nc_max_k;
  ng_max = ng_max_k;
  ni_max = ng_max + 2 * nv;
  // rows of E: own equalities + rows propagated from k+1 (at most nx after reduction)
  m_max = nc_max + (terminal ? 0 : nx);
  bound_index.assign(2 * nv, 0);
  bound_sign.assign(2 * nv, 0.0);
  bound_value.assign(2 * nv, 0.0);
  cold_row.assign(ni_max, 0);
  g_rowptr.assign(ng_max + 1, 0);
  g_col.assign(static_cast<size_t>(ng_max) * nv, 0);
  g_val.assign(static_cast<size_t>(ng_max) * nv, 0.0);
  gc_row.assign(static_cast<size_t>(ng_max) * nv, 0);
  gc_col.assign(static_cast<size_t>(ng_max) * nv, 0);
  gc_val.assign(static_cast<size_t>(ng_max) * nv, 0.0);
  gc_start.assign(nv + 1, 0);
  axpy_coef.assign(std::max(nv, 2 * nu) + 1, 0.0);
  axpy_src.assign(std::max(nv, 2 * nu) + 1, nullptr);
  cost_hess_diag = VectorXd::Zero(nv);
  ref = VectorXd::Zero(nv);
  cost_lin = VectorXd::Zero(nv);
  ref_offset = VectorXd::Zero(nv);
  lagr_grad = VectorXd::Zero(nv);
  cost_grad_scratch = VectorXd::Zero(nv);
  hess = MatrixXd::Zero(nv, nv);
  curv = MatrixXd::Zero(nv, nv);
  grad = VectorXd::Zero(nv);
  defect = VectorXd::Zero(nx);
  sigma = VectorXd::Zero(ni_max);
  grad_coef = VectorXd::Zero(ni_max);
  ineq_res = VectorXd::Zero(ni_max);
  slack_fact = VectorXd::Zero(ni_max);
  tmp_x = VectorXd::Zero(nx);
  aug_grad = VectorXd::Zero(nv);
  rows = RowMatrix::Zero(std::max(m_max, 1), nv + 1);
  row_ops = RowMatrix::Zero(std::max(m_max, 1), std::max(m_max, 1));
  u_perm.assign(std::max(nu, 1), 0);
  perm_idx.assign(nv + 1, 0);
  w_map_t = MatrixXd::Zero(nv + 1, std::max(nu, 1));
  hp1_t = MatrixXd::Zero(nv + 1, std::max(nu, 1));
  gain_t = MatrixXd::Zero(nx + 1, std::max(nu, 1));
  z_t = MatrixXd::Zero(nv + 1, std::max(nu, 1));
  ruu_chol = MatrixXd::Zero(std::max(nu, 1), std::max(nu, 1));
  ctg_hess = MatrixXd::Zero(nx, nx);
  ctg_grad = VectorXd::Zero(nx);
  x_rows = MatrixXd::Zero(nx, nx);
  x_rows_rhs = VectorXd::Zero(nx);
  dx = VectorXd::Zero(nx);
  du = VectorXd::Zero(nu);
  dw = VectorXd::Zero(nv);
  lam_new = VectorXd::Zero(nx);
  mu_new = VectorXd::Zero(nc_max);
  ds = VectorXd::Zero(ni_max);
  dz = VectorXd::Zero(ni_max);
  perm_step = VectorXd::Zero(nv + 1);
  row_mult = VectorXd::Zero(std::max(m_max, 1));
  row_mult_ech = VectorXd::Zero(std::max(m_max, 1));
  pivot_grad = VectorXd::Zero(std::max(nu, 1));
  x_row_mult = VectorXd::Zero(nx);
}

void RecursionScratch::allocate(int nu, int nx) {
  const int nv = nu + nx;
  p_ba = MatrixXd::Zero(nx, nv);
  p_ba_t = MatrixXd::Zero(nv, nx);
  p_chol = MatrixXd::Zero(nx, nx);
  aug_hess = MatrixXd::Zero(nv + 1, nv + 1);
  red_aff = VectorXd::Zero(nv + 1);
  chord_v = VectorXd::Zero(std::max(nu, 1));
  red_hess = MatrixXd::Zero(nv + 1, nv + 1);
}

}  // namespace riccati

RiccatiIpmSolver::Impl::Impl(OcpProblem& p, const Options& o)
    : prob(p), opt(o), N(p.N()), nx(p.nx()), nu(p.nu()) {
  cur.resize(N + 1);
  trial.resize(N + 1);
  best.resize(N + 1);
  ev.resize(N + 1);
  evt.resize(N + 1);
  wk.resize(N + 1);
  cost_diagonal.assign(N + 1, 0);
  stage_check.assign(N + 1, ProblemCheck::Ok);
  measures.resize(N + 1);
  empty_u.resize(0);
  for (int k = 0; k <= N; ++k) {
    StageWork& w = wk[k];
    w.allocate(k < N ? nu : 0, nx, p.maxEqualities(k), p.maxInequalities(k), k == N);
    for (auto* vs : {&cur, &trial, &best}) {
      StageVars& v = (*vs)[k];
      v.x = VectorXd::Zero(nx);
      v.u = VectorXd::Zero(w.nu);
      v.lam = VectorXd::Zero(nx);
      v.mu = VectorXd::Zero(w.nc_max);
      v.s = VectorXd::Ones(w.ni_max);
      v.z = VectorXd::Ones(w.ni_max);
    }
    for (auto* es : {&ev, &evt}) {
      StageEval& e = (*es)[k];
      e.dyn = VectorXd::Zero(nx);
      e.dyn_jac = MatrixXd::Zero(nx, w.nv);
      e.eq = VectorXd::Zero(w.nc_max);
      e.eq_jac = MatrixXd::Zero(w.nc_max, w.nv);
      e.ineq = VectorXd::Zero(w.ng_max);
      e.ineq_jac = MatrixXd::Zero(w.ng_max, w.nv);
      e.cost_grad = VectorXd::Zero(w.nv);
    }
  }
  rs.allocate(nu, nx);
  filter.assign(256, {0.0, 0.0});
  sol.resize(p);
  readDynamicsSparsity();
  if (std::min(opt.num_threads, p.model().maxConcurrentStages()) >= 2) {
    ready = std::make_unique<std::atomic<int>[]>(N + 1);
    stepped = std::make_unique<std::atomic<int>[]>(N + 1);
    helper = std::make_unique<HelperThread>(1);
  }
}

void RiccatiIpmSolver::Impl::readDynamicsSparsity() {
  BoolMatrix pa(nx, nx), pb(nx, nu);
  for (int k = 0; k < N; ++k) {
    StageWork& w = wk[k];
    pa.setConstant(true);
    pb.setConstant(true);
    prob.model().dynamicsSparsity(k, pa, pb);
    const int nnz = static_cast<int>(pa.count() + pb.count());
    w.p_next_cols.resize(nx);
    for (int j = 0; j < nx; ++j) w.p_next_cols[j] = &wk[k + 1].ctg_hess(0, j);
    w.sparse_ba = nnz < opt.sparse_dynamics_density * nx * w.nv;
    if (!w.sparse_ba) continue;
    w.ba_colptr.assign(w.nv + 1, 0);
    w.ba_row.clear();
    w.ba_row.reserve(nnz);
    for (int j = 0; j < w.nv; ++j) {
      for (int i = 0; i < nx; ++i)
        if (j < nu ? pb(i, j) : pa(i, j - nu)) w.ba_row.push_back(i);
      w.ba_colptr[j + 1] = static_cast<int>(w.ba_row.size());
    }
    w.ba_offset.resize(nnz);
    w.ba_values.assign(nnz, 0.0);
    w.ba_p_cols.resize(nnz);
    w.ba_pbat_cols.resize(nnz);
    for (int j = 0; j < w.nv; ++j)
      for (int t = w.ba_colptr[j]; t < w.ba_colptr[j + 1]; ++t) {
        const int r = w.ba_row[t];
        w.ba_offset[t] = r + j * nx;
        w.ba_p_cols[t] = &wk[k + 1].ctg_hess(0, r);
        w.ba_pbat_cols[t] = &rs.p_ba_t(j, r);
      }
  }
}

}  // namespace pedi::ocp
