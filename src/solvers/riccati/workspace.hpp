#pragma once
// The Riccati IPM's per-stage buffers: iterate, function values, Newton-system workspace. All
// sized once, at construction (StageWork::allocate); nothing here allocates after that.
// Notation as in docs/ocp_solver.md: w = [u; x], nv = nu + nx, [B A] the dynamics Jacobian.
#include <Eigen/Core>
#include <vector>

// internal to the library: no exported symbols, direct calls between its files
#pragma GCC visibility push(hidden)

namespace pedi::ocp::riccati {

using Eigen::MatrixXd;
using Eigen::VectorXd;
// constraint rows and their row operations are worked on row by row
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One stage of the primal-dual iterate.
struct StageVars {
  VectorXd x, u;
  VectorXd lam;   // dynamics multiplier lambda_k
  VectorXd mu;    // equality multipliers
  VectorXd s, z;  // inequality slacks and multipliers: general rows, then bound rows
};

/// Function (and Jacobian) values at one stage.
struct StageEval {
  VectorXd dyn;        // F_k(x, u)
  MatrixXd dyn_jac;    // [B A]
  VectorXd eq;         // c (nc active rows)
  MatrixXd eq_jac;     // [Cu Cx]
  VectorXd ineq;       // g (ng active rows)
  MatrixXd ineq_jac;   // [Gu Gx]
  VectorXd cost_grad;  // [r; q] + H_cost (w - w_ref) (only with Jacobians)
  double cost = 0.0;
};

/// The Newton system, its factorisation and the step of one stage.
struct StageWork {
  // sizes: nv = nu + nx (nu = 0 at k = N); inequality rows ni = ng + nb
  int nu = 0, nv = 0, nc_max = 0, ng_max = 0, ni_max = 0, m_max = 0;
  int nc = 0, ng = 0, nb = 0;  // this solve's (setupStage)

  // bound rows: +1: w_i - v <= 0 (upper), -1: v - w_i <= 0 (lower)
  std::vector<int> bound_index;  // into w
  std::vector<double> bound_sign;
  std::vector<double> bound_value;
  // per inequality row: re-initialise slack and multiplier as in a cold start (shift() sets it
  // where stage k+1 has no such row)
  std::vector<char> cold_row;

  // cost
  bool cost_diagonal = false;  // [R M'; M Q] is diagonal
  VectorXd cost_hess_diag;     // its diagonal
  VectorXd ref;                // w_ref = [u_ref; x_ref]
  VectorXd cost_lin;           // [r; q]
  VectorXd ref_offset;         // w - w_ref (scratch of evaluateStage)
  VectorXd cost_grad_scratch;  // the cost gradient of an evaluation without Jacobians
  VectorXd lagr_grad;          // grad_w L at the current iterate (residuals(); chord steps)

  // condensed Newton system
  MatrixXd hess;            // H: cost + curvature + G' Sigma G (lower triangle)
  MatrixXd curv;            // the constraint curvature of the last exact condensation (lower)
  bool curv_valid = false;  // curv belongs to this stage (shiftCurvature() moves it along)
  VectorXd grad;            // h
  VectorXd defect;          // b = F_k - x_{k+1}
  VectorXd sigma;           // Sigma = z / s per inequality row
  VectorXd grad_coef;       // mu / s + Sigma (g + s): the row's weight in h
  VectorXd ineq_res;        // g + s
  VectorXd slack_fact;      // s at the factorisation (chord steps)
  VectorXd tmp_x;           // nx scratch
  VectorXd aug_grad;        // h + [B A]'(P_{k+1} b + p_{k+1})

  // constraint elimination: E = [C c; Gp_{k+1} [B A], Gp_{k+1} b + gp_{k+1}]
  RowMatrix rows;             // E, nrows x (nv + 1), reduced in place
  RowMatrix row_ops;          // L: the row operations (L E_original = E)
  std::vector<int> u_perm;    // permuted u position -> u index
  std::vector<int> perm_idx;  // permuted position -> index in [u; x; 1]
  int rank_u = 0;             // rho: pivots on u
  int nrows = 0;              // m: own equalities + nrows_next
  int nrows_x = 0;            // state-only rows propagated to stage k-1 (Gp rows)
  int nrows_next = 0;         // rows propagated from stage k+1
  bool elim_done = false;     // eliminate(k, 0) ran in this factorisation's condensation
  double inconsistency = 0.0;
  MatrixXd w_map_t;  // W' ((nv+1) x nu): u1 = W [u2; x; 1] (first rho columns)
  MatrixXd hp1_t;    // Hp1' ((nv+1) x nu): pivot rows of the augmented Hessian, permuted
  MatrixXd z_t;      // Z' ((nv+1) x nu): Hp12 + 1/2 Hp11 W (first rho columns)

  // Riccati factorisation
  MatrixXd ruu_chol;    // Cholesky factor of the reduced Ruu (nz x nz, lower)
  MatrixXd gain_t;      // K' ((nx+1) x nu): u2 = K [x; 1] (first nz columns)
  MatrixXd ctg_hess;    // P_k
  VectorXd ctg_grad;    // p_k
  MatrixXd x_rows;      // Gp_k: state-only constraint rows (nrows_x of them)
  VectorXd x_rows_rhs;  // gp_k

  // step
  VectorXd dx, du, ds, dz;
  VectorXd dw;            // [du; dx]
  VectorXd lam_new;       // lambda_k + d lambda_k
  VectorXd mu_new;        // mu_k + d mu_k
  VectorXd perm_step;     // [u1; u2; x; 1] in permuted order
  VectorXd row_mult;      // eta = L' eta~: multipliers of E's original rows
  VectorXd row_mult_ech;  // eta~: multipliers of the reduced rows
  VectorXd pivot_grad;    // Hp1 [u; x; 1] (rank_u rows)
  VectorXd x_row_mult;    // nu_k: multipliers of the rows stage k-1 propagated

  // G's non-zeros at the factorisation, row-compressed: row i holds columns g_col[t], values
  // g_val[t] for t in [g_rowptr[i], g_rowptr[i+1])
  std::vector<int> g_rowptr, g_col;
  std::vector<double> g_val;
  // the same in column order: G v as one flat loop, no two consecutive updates of one row
  std::vector<int> gc_row, gc_col;
  std::vector<double> gc_val;
  std::vector<int> gc_start;  // the counting sort's column starts (scratch)

  std::vector<double> axpy_coef;           // multiAxpy coefficients (scratch)
  std::vector<const double*> axpy_src;     // multiAxpy sources (scratch)
  std::vector<const double*> p_next_cols;  // the columns of P_{k+1}

  // [B A]'s structural non-zeros, column-compressed, when sparse products pay off
  bool sparse_ba = false;
  std::vector<int> ba_colptr, ba_row;
  std::vector<int> ba_offset;  // per non-zero: its offset in dyn_jac's storage
  // per non-zero: the columns it scales in P_{k+1} [B A] (P_{k+1}'s) and in [B A]' (P [B A])
  // ((P [B A])''s): fixed addresses, so the pointer lists are built once
  std::vector<const double*> ba_p_cols, ba_pbat_cols;
  // the non-zeros at the factorisation, gathered by the condensation: a contiguous read for the
  // recursion instead of scattered lines of a matrix another core has just written
  std::vector<double> ba_values;

  /// Sizes every buffer (nu = 0 at the terminal stage).
  void allocate(int nu, int nx, int nc_max, int ng_max, bool terminal);
};

/// Matrices the backward recursion needs only while it works on one stage: one set for all
/// stages, so that they stay in the cache.
struct RecursionScratch {
  MatrixXd p_ba;      // P_{k+1} [B A] (nx x nv)
  MatrixXd p_ba_t;    // its transpose (sparse path)
  MatrixXd p_chol;    // Cholesky factor of P_{k+1}
  MatrixXd aug_hess;  // [H h; h' 0] + [B A]' P [B A] terms, (nv+1)^2, original order (lower)
  MatrixXd red_hess;  // the reduction onto [u2; x; 1] (lower)
  VectorXd red_aff;   // chord step: the affine row of red_hess
  VectorXd chord_v;   // chord step: L^-1 r_u

  void allocate(int nu, int nx);
};

}  // namespace pedi::ocp::riccati

#pragma GCC visibility pop
