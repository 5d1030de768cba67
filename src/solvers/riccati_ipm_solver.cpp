// Riccati-based primal-dual interior-point OCP solver. See docs/ocp_solver.md for the math.
#include "pedi/solvers/riccati_ipm_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>

#include "common/finite_block.hpp"
#include "common/target_clones.hpp"
#include "helper_thread.hpp"

namespace pedi::ocp {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Clock = std::chrono::steady_clock;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// BA' P BA as a symmetric rank update through P = L L' (fewer flops) pays off with SSE2 only;
// with AVX, Eigen's general GEMM kernel is faster than its triangular ones at these sizes.
#if defined(__AVX2__) || defined(__AVX512F__)
constexpr bool kCholeskyProduct = false;
#else
constexpr bool kCholeskyProduct = true;
#endif

// sum_{t < M} c[t] p[t][i], summed pairwise (two halves, recursively).
template <int M>
__attribute__((always_inline)) inline double pairwiseSum(const double* c, const double* const* p,
                                                         int i) {
  if constexpr (M == 1) {
    return c[0] * p[0][i];
  } else {
    constexpr int H = M > 4 ? 4 : (M > 2 ? 2 : 1);
    return pairwiseSum<H>(c, p, i) + pairwiseSum<M - H>(c + H, p + H, i);
  }
}
// One pass of multiAxpyFrom(): y[0, n) = src[0, n) + sum_{t < M} a[t] x[t][off, off + n).
// Always inlined, so it is vectorised for the caller's clone; `ivdep` because the x[t] never
// overlap y (y == src is the in-place case, same index).
template <int M>
__attribute__((always_inline)) inline void multiAxpyPass(int n, const double* a,
                                                         const double* const* x, const double* src,
                                                         double* y, int off) {
  double c[M];
  const double* p[M];
  for (int t = 0; t < M; ++t) c[t] = a[t], p[t] = x[t] + off;
#if defined(__clang__)
#pragma clang loop vectorize(assume_safety)
#else
#pragma GCC ivdep
#endif
  for (int i = 0; i < n; ++i) y[i] = src[i] + pairwiseSum<M>(c, p, i);
}

// y[0, n) = y0[0, n) + sum_{t < m} a[t] x[t][off, off + n). Raw loops on purpose: at the lengths
// in this recursion (5-45) the per-expression overhead of an Eigen block operation costs more
// than the arithmetic (and a packed GEMM with an inner dimension of 6-14 is worse still); the
// compiler vectorises these. Up to eight terms per pass over y and the last 1-7 in one more:
// y is loaded and stored once per pass, which is what makes these short column updates
// arithmetic-bound. y0 may be y itself (an update in place, multiAxpy() below) or nullptr (y =
// the sum): the first pass reads y0 instead of y, which saves a separate copy or fill of y.
// (`off` lets a caller walk down the columns x[t] without rebuilding the pointer list.) With
// its x86-64-v3 clone (common/target_clones.hpp): -15 % backward-recursion cycles on the
// AVX-512 Xeon in a default build.
constexpr int kZerosLength = 128;
alignas(64) constexpr double kZeros[kZerosLength] = {};
PEDI_HOT_CLONES void multiAxpyFrom(int n, int m, const double* a, const double* const* x,
                                   const double* y0, double* y, int off = 0) {
  const double* src = y0;
  if (src == nullptr) {
    if (n <= kZerosLength) {
      src = kZeros;
    } else {
      std::fill(y, y + n, 0.0);
      src = y;
    }
  }
  if (m == 0) {
    if (src != y) std::copy_n(src, n, y);
    return;
  }
  for (; m >= 8; m -= 8, a += 8, x += 8, src = y) multiAxpyPass<8>(n, a, x, src, y, off);
  switch (m) {
    case 7:
      multiAxpyPass<7>(n, a, x, src, y, off);
      break;
    case 6:
      multiAxpyPass<6>(n, a, x, src, y, off);
      break;
    case 5:
      multiAxpyPass<5>(n, a, x, src, y, off);
      break;
    case 4:
      multiAxpyPass<4>(n, a, x, src, y, off);
      break;
    case 3:
      multiAxpyPass<3>(n, a, x, src, y, off);
      break;
    case 2:
      multiAxpyPass<2>(n, a, x, src, y, off);
      break;
    case 1:
      multiAxpyPass<1>(n, a, x, src, y, off);
      break;
    default:
      break;
  }
}
// y[0, n) += sum_{t < m} a[t] x[t][off, off + n).
inline void multiAxpy(int n, int m, const double* a, const double* const* x, double* y,
                      int off = 0) {
  multiAxpyFrom(n, m, a, x, y, y, off);
}

// Two-source shuffle of 4-double vectors: __builtin_shufflevector (Clang, GCC >= 12) or
// __builtin_shuffle (older GCC).
typedef double V4 __attribute__((vector_size(32)));
#if defined(__clang__) || __GNUC__ >= 12
#define PEDI_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shufflevector(a, b, i0, i1, i2, i3)
#else
typedef long long M4 __attribute__((vector_size(32)));
#define PEDI_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shuffle(a, b, M4{i0, i1, i2, i3})
#endif

// dst(j, i) = src(i, j) for i < rows, j < cols (both column-major, leading dimensions lds, ldd),
// in 4 x 4 blocks of register shuffles: a scalar transpose makes one strided access per entry,
// which cost ~1.5 cycles an entry in the recursion (vector extensions, so the default clone
// gets SSE2 pairs).
PEDI_HOT_CLONES void transposeInto(int rows, int cols, const double* src, int lds, double* dst,
                                   int ldd) {
  int j = 0;
  for (; j + 4 <= cols; j += 4) {
    const double* c = src + static_cast<std::ptrdiff_t>(j) * lds;
    int i = 0;
    for (; i + 4 <= rows; i += 4) {
      V4 r0, r1, r2, r3;
      std::memcpy(&r0, c + i, sizeof r0);
      std::memcpy(&r1, c + lds + i, sizeof r1);
      std::memcpy(&r2, c + 2 * lds + i, sizeof r2);
      std::memcpy(&r3, c + 3 * lds + i, sizeof r3);
      const V4 t0 = PEDI_SHUFFLE4(r0, r1, 0, 4, 2, 6);
      const V4 t1 = PEDI_SHUFFLE4(r0, r1, 1, 5, 3, 7);
      const V4 t2 = PEDI_SHUFFLE4(r2, r3, 0, 4, 2, 6);
      const V4 t3 = PEDI_SHUFFLE4(r2, r3, 1, 5, 3, 7);
      const V4 o[4] = {PEDI_SHUFFLE4(t0, t2, 0, 1, 4, 5), PEDI_SHUFFLE4(t1, t3, 0, 1, 4, 5),
                       PEDI_SHUFFLE4(t0, t2, 2, 3, 6, 7), PEDI_SHUFFLE4(t1, t3, 2, 3, 6, 7)};
      for (int r = 0; r < 4; ++r)
        std::memcpy(dst + static_cast<std::ptrdiff_t>(i + r) * ldd + j, &o[r], sizeof o[r]);
    }
    for (; i < rows; ++i)
      for (int q = 0; q < 4; ++q)
        dst[static_cast<std::ptrdiff_t>(i) * ldd + j + q] = c[q * lds + i];
  }
  for (; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      dst[static_cast<std::ptrdiff_t>(i) * ldd + j] = src[static_cast<std::ptrdiff_t>(j) * lds + i];
}

// The strictly upper triangle of the n x n column-major a from its lower triangle.
void copyLowerToUpper(int n, double* a, int lda) {
  for (int jb = 0; jb < n; jb += 4) {
    const int bw = std::min(4, n - jb);
    for (int j = jb; j < jb + bw; ++j)  // diagonal block
      for (int i = j + 1; i < jb + bw; ++i)
        a[static_cast<std::ptrdiff_t>(i) * lda + j] = a[static_cast<std::ptrdiff_t>(j) * lda + i];
    if (jb + bw < n)
      transposeInto(n - jb - bw, bw, a + static_cast<std::ptrdiff_t>(jb) * lda + jb + bw, lda,
                    a + static_cast<std::ptrdiff_t>(jb + bw) * lda + jb, lda);
  }
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

struct RiccatiIpmSolver::Impl {
  // One stage of the primal-dual iterate.
  struct Vars {
    VectorXd x, u, lam, mu, s, z;
  };
  // Function (and Jacobian) values at one stage.
  struct Eval {
    VectorXd f;      // F_k(x, u)
    MatrixXd BA;     // [B A]
    VectorXd c;      // equalities (nc active rows)
    MatrixXd C;      // [Cu Cx]
    VectorXd g;      // general inequalities (ng active rows)
    MatrixXd G;      // [Gu Gx]
    VectorXd gradf;  // cost gradient [r; q] (only with jac)
    double cost = 0.0;
  };
  // Riccati workspace of one stage.
  struct Work {
    int nu = 0, nv = 0, nc_max = 0, ng_max = 0, ni_max = 0, m_max = 0;
    // per-solve sizes
    int nc = 0, ng = 0, nb = 0;
    std::vector<int> bidx;     // bound rows: index into w = [u; x]
    std::vector<double> bsgn;  // +1: w - v <= 0 (upper), -1: v - w <= 0 (lower)
    std::vector<double> bval;
    VectorXd hdiag;  // diagonal of the cost Hessian [u; x] order (all of it when hcost_diagonal)
    VectorXd wref;   // [u_ref; x_ref]
    VectorXd lin;    // [r; q]
    VectorXd dwr;    // scratch nv
    VectorXd ctmp;   // scratch nv
    // Newton system
    MatrixXd H;               // condensed Hessian (nv x nv)
    MatrixXd Hcurv;           // the constraint curvature of the last exact condensation (lower)
    bool curv_valid = false;  // Hcurv belongs to this stage (shiftCurvature() moves it along)
    VectorXd h;               // condensed gradient
    VectorXd b;               // dynamics defect
    VectorXd sig, coef, rg;   // per inequality row
    VectorXd sfact;           // per inequality row: the slack at the factorisation (chord steps)
    VectorXd tx;              // nx scratch
    VectorXd hg;              // gradient of the stage problem
    RowMatrix E;              // constraint rows m_max x (nv+1) (row operations: row-major)
    RowMatrix L;              // row operations m_max x m_max
    std::vector<int> perm;    // permuted u position -> original u index
    int rho = 0, m = 0, mk = 0, m_next = 0;
    bool elim_done = false;  // eliminate(k, 0) ran in this factorisation's condensation
    double inconsistency = 0.0;
    std::vector<int> pidx;  // permuted position -> original index in [u; x; 1]
    MatrixXd Wt;            // (nv+1) x nu: u1 = Wt' [u2; x; 1] (first rho columns)
    MatrixXd Hp1t;          // (nv+1) x nu: permuted rows [0, rho) of Ha, transposed
    MatrixXd Kt;            // (nx+1) x nu: u2 = Kt' [x; 1] (first nz columns)
    MatrixXd Zt;            // (nv+1) x nu: Z' (first rho columns)
    MatrixXd Lr;            // nu x nu: Cholesky factor of the reduced Ruu (first nz, lower)
    MatrixXd P;
    VectorXd p;
    MatrixXd Gp;  // nx x nx (mk rows)
    VectorXd gp;
    // step
    VectorXd dx, du, lamN, muN, ds, dz, up, eta, etat, gv, nuv;
    VectorXd dw;  // [du; dx] (slack step)
    // per inequality row: its slack and multiplier are re-initialised as in a cold start at the
    // next initialisation (set by shift() where the row has no counterpart in stage k+1)
    std::vector<char> cold;
    // G's non-zeros at the last condensation (the factorisation point), row-compressed: row i
    // holds columns gcol[t] and values gval[t] for t in [growptr[i], growptr[i+1])
    std::vector<int> growptr, gcol;
    std::vector<double> gval;
    // the same non-zeros in column order (row gcr[t], column gcc[t], value gcv[t]): a flat loop
    // over them computes G v without the short per-row loops and with no two consecutive
    // updates of one row
    std::vector<int> gcr, gcc;
    std::vector<double> gcv;
    std::vector<int> gcstart;   // the counting sort's column starts (scratch of condenseStage)
    std::vector<double> mcoef;  // multiAxpy coefficients (scratch)
    std::vector<const double*> mptr;  // multiAxpy sources (scratch)
    bool hcost_diagonal = false;
    // structural non-zeros of [B A] (column-compressed) when sparse products pay off
    bool sparse_ba = false;
    std::vector<int> ba_colptr, ba_row;
    // per structural non-zero t (column-compressed order): its offset in BA's storage and the
    // columns it scales in P BA (P_{k+1}) and in BA' (P BA) ((P BA)') — fixed addresses, so the
    // pointer lists are built once
    std::vector<int> ba_lin;
    std::vector<const double*> ba_p, ba_pt;
    // BA's structural non-zeros at the last condensation, gathered there (on the helper thread
    // in a look-ahead): a contiguous read for the recursion instead of ~150 scattered lines of a
    // matrix another core has just written
    std::vector<double> ba_val;
    std::vector<const double*> pn_cols;  // the columns of P_{k+1} (P_{k+1} v as a multi-axpy)
  };

  // Matrices the backward recursion needs only while it works on one stage: one set for all
  // stages, so that they stay in the cache (per-stage copies made the recursion's working set
  // ~2 MB at N = 25).
  struct RecursionScratch {
    MatrixXd PBA;     // P BA (nx x nv)
    MatrixXd PBAt;    // (P BA)' (nv x nx), sparse path
    MatrixXd Lp;      // Cholesky factor of P_{k+1}
    MatrixXd Ha;      // augmented [H h; h' 0] (nv+1)^2 in original order (lower)
    MatrixXd Hr;      // reduced (nv+1)^2, lower triangle
    VectorXd hr, v1;  // chord step: the affine row of Hr, L^-1 r_u
  } rs;

  OcpProblem& prob;
  Options opt;
  int N, nx, nu;
  std::vector<Vars> cur, trial, best;
  std::vector<Eval> ev, evt;
  std::vector<Work> wk;
  VectorXd empty_u;
  OcpSolution sol;
  SolverStats st;
  SolverStatus status = SolverStatus::InvalidInput;
  bool have_guess = false;
  bool curv_shifted = false;       // shiftCurvature() since the last solve / guess
  bool curv_reuse_active = false;  // this condensation reuses the shifted curvature
  // condenseStage() also eliminates the constraint rows (eliminate()): set by newtonSystem()
  // when the condensation evaluates no curvature (it then runs faster than the recursion)
  bool elim_in_condensation = false;
  std::vector<char> cost_diagonal;        // per stage, from checkAndSetup()
  std::vector<ProblemCheck> stage_check;  // per stage, checkAndSetup() with a helper
  bool rti_cold = false;  // prepare(): no guess before this call, slacks initialised cold
  bool have_duals = false;
  bool prepared = false;
  bool chord_step = false;  // the step in wk is a chord step (forward's dz)
  double mu = 0.1;
  double delta_w_last = 0.0;
  int nreg = 0;
  std::atomic<int> curvature_evaluations{0};  // this call's (both threads)
  // filter
  std::vector<std::pair<double, double>> filter;
  int nfilter = 0;
  // helper thread (num_threads = 2 and a model that allows concurrent stages) and the per-stage
  // flags of its look-ahead condensation
  std::unique_ptr<HelperThread> helper;
  std::unique_ptr<std::atomic<int>[]> ready;  // per stage: 0 pending, 1 condensed, 2 failed
  // per stage: the forward pass has written its du and dx (the helper's slack steps follow)
  std::unique_ptr<std::atomic<int>[]> stepped;
  struct LookAhead {
    std::atomic<bool> failed{false};
    double mu = 0.0;
    bool exact = false;
    bool active = false;    // backward() waits for the flags
    bool evaluate = false;  // RTI: evaluate each stage (prepareStage) before condensing it
  } la;
  // Time spent on one thread in the look-ahead's per-stage work.
  struct LookAheadTimes {
    double hess_s = 0.0;
    double model_s = 0.0;
  };

  Impl(OcpProblem& p, const Options& o) : prob(p), opt(o), N(p.N()), nx(p.nx()), nu(p.nu()) {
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
      Work& w = wk[k];
      w.nu = k < N ? nu : 0;
      w.nv = w.nu + nx;
      w.nc_max = p.maxEqualities(k);
      w.ng_max = p.maxInequalities(k);
      w.ni_max = w.ng_max + 2 * w.nv;
      // rows of E: own equalities + propagated rows from k+1 (at most nx after reduction)
      w.m_max = w.nc_max + (k < N ? nx : 0);
      for (auto* vs : {&cur, &trial, &best}) {
        Vars& v = (*vs)[k];
        v.x = VectorXd::Zero(nx);
        v.u = VectorXd::Zero(w.nu);
        v.lam = VectorXd::Zero(nx);
        v.mu = VectorXd::Zero(w.nc_max);
        v.s = VectorXd::Ones(w.ni_max);
        v.z = VectorXd::Ones(w.ni_max);
      }
      for (auto* es : {&ev, &evt}) {
        Eval& e = (*es)[k];
        e.f = VectorXd::Zero(nx);
        e.BA = MatrixXd::Zero(nx, w.nv);
        e.c = VectorXd::Zero(w.nc_max);
        e.C = MatrixXd::Zero(w.nc_max, w.nv);
        e.g = VectorXd::Zero(w.ng_max);
        e.G = MatrixXd::Zero(w.ng_max, w.nv);
        e.gradf = VectorXd::Zero(w.nv);
      }
      w.bidx.assign(2 * w.nv, 0);
      w.bsgn.assign(2 * w.nv, 0.0);
      w.bval.assign(2 * w.nv, 0.0);
      w.cold.assign(w.ni_max, 0);
      w.growptr.assign(w.ng_max + 1, 0);
      w.gcol.assign(static_cast<size_t>(w.ng_max) * w.nv, 0);
      w.gval.assign(static_cast<size_t>(w.ng_max) * w.nv, 0.0);
      w.gcr.assign(static_cast<size_t>(w.ng_max) * w.nv, 0);
      w.gcc.assign(static_cast<size_t>(w.ng_max) * w.nv, 0);
      w.gcv.assign(static_cast<size_t>(w.ng_max) * w.nv, 0.0);
      w.gcstart.assign(w.nv + 1, 0);
      w.mcoef.assign(std::max(w.nv, 2 * w.nu) + 1, 0.0);
      w.mptr.assign(std::max(w.nv, 2 * w.nu) + 1, nullptr);
      w.hdiag = VectorXd::Zero(w.nv);
      w.wref = VectorXd::Zero(w.nv);
      w.lin = VectorXd::Zero(w.nv);
      w.dwr = VectorXd::Zero(w.nv);
      w.ctmp = VectorXd::Zero(w.nv);
      w.H = MatrixXd::Zero(w.nv, w.nv);
      w.Hcurv = MatrixXd::Zero(w.nv, w.nv);
      w.h = VectorXd::Zero(w.nv);
      w.b = VectorXd::Zero(nx);
      w.sig = VectorXd::Zero(w.ni_max);
      w.coef = VectorXd::Zero(w.ni_max);
      w.rg = VectorXd::Zero(w.ni_max);
      w.sfact = VectorXd::Zero(w.ni_max);
      w.tx = VectorXd::Zero(nx);
      w.hg = VectorXd::Zero(w.nv);
      w.E = RowMatrix::Zero(std::max(w.m_max, 1), w.nv + 1);
      w.L = RowMatrix::Zero(std::max(w.m_max, 1), std::max(w.m_max, 1));
      w.perm.assign(std::max(w.nu, 1), 0);
      w.pidx.assign(w.nv + 1, 0);
      w.Wt = MatrixXd::Zero(w.nv + 1, std::max(w.nu, 1));
      w.Hp1t = MatrixXd::Zero(w.nv + 1, std::max(w.nu, 1));
      w.Kt = MatrixXd::Zero(nx + 1, std::max(w.nu, 1));
      w.Zt = MatrixXd::Zero(w.nv + 1, std::max(w.nu, 1));
      w.Lr = MatrixXd::Zero(std::max(w.nu, 1), std::max(w.nu, 1));
      w.P = MatrixXd::Zero(nx, nx);
      w.p = VectorXd::Zero(nx);
      w.Gp = MatrixXd::Zero(nx, nx);
      w.gp = VectorXd::Zero(nx);
      w.dx = VectorXd::Zero(nx);
      w.du = VectorXd::Zero(w.nu);
      w.dw = VectorXd::Zero(w.nv);
      w.lamN = VectorXd::Zero(nx);
      w.muN = VectorXd::Zero(w.nc_max);
      w.ds = VectorXd::Zero(w.ni_max);
      w.dz = VectorXd::Zero(w.ni_max);
      w.up = VectorXd::Zero(w.nv + 1);
      w.eta = VectorXd::Zero(std::max(w.m_max, 1));
      w.etat = VectorXd::Zero(std::max(w.m_max, 1));
      w.gv = VectorXd::Zero(std::max(w.nu, 1));
      w.nuv = VectorXd::Zero(nx);
    }
    {
      const int nv = nu + nx;
      rs.PBA = MatrixXd::Zero(nx, nv);
      rs.PBAt = MatrixXd::Zero(nv, nx);
      rs.Lp = MatrixXd::Zero(nx, nx);
      rs.Ha = MatrixXd::Zero(nv + 1, nv + 1);
      rs.hr = VectorXd::Zero(nv + 1);
      rs.v1 = VectorXd::Zero(std::max(nu, 1));
      rs.Hr = MatrixXd::Zero(nv + 1, nv + 1);
    }
    filter.assign(256, {0.0, 0.0});
    sol.resize(p);
    readDynamicsSparsity();
    if (std::min(opt.num_threads, p.model().maxConcurrentStages()) >= 2) {
      ready = std::make_unique<std::atomic<int>[]>(N + 1);
      stepped = std::make_unique<std::atomic<int>[]>(N + 1);
      helper = std::make_unique<HelperThread>(1);
    }
  }

  void readDynamicsSparsity() {
    BoolMatrix pa(nx, nx), pb(nx, nu);
    for (int k = 0; k < N; ++k) {
      Work& w = wk[k];
      pa.setConstant(true);
      pb.setConstant(true);
      prob.model().dynamicsSparsity(k, pa, pb);
      const int nnz = static_cast<int>(pa.count() + pb.count());
      w.pn_cols.resize(nx);
      for (int j = 0; j < nx; ++j) w.pn_cols[j] = &wk[k + 1].P(0, j);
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
      w.ba_lin.resize(nnz);
      w.ba_val.assign(nnz, 0.0);
      w.ba_p.resize(nnz);
      w.ba_pt.resize(nnz);
      for (int j = 0; j < w.nv; ++j)
        for (int t = w.ba_colptr[j]; t < w.ba_colptr[j + 1]; ++t) {
          const int r = w.ba_row[t];
          w.ba_lin[t] = r + j * nx;
          w.ba_p[t] = &wk[k + 1].P(0, r);
          w.ba_pt[t] = &rs.PBAt(j, r);
        }
    }
  }

  // The problem's data check, which also finds the stages whose cost Hessian is diagonal (in
  // the same pass over the weights: the solver's working set evicts them between calls), then
  // setup(); per stage on both threads when there is a helper (streaming the weights, ~300 KB
  // at N = 25, back into the caches is most of the check's time).
  bool checkAndSetup() {
    if (!helper) return prob.check(&cost_diagonal) == ProblemCheck::Ok && setup();
    if (prob.checkSizes() != ProblemCheck::Ok) return false;
    forEachStage([&](int k) {
      stage_check[k] = prob.checkStage(k, &cost_diagonal[k]);
      if (stage_check[k] == ProblemCheck::Ok && !setupStage(k, true))
        stage_check[k] = ProblemCheck::WrongSize;
    });
    for (int k = 0; k <= N; ++k)
      if (stage_check[k] != ProblemCheck::Ok) return false;
    return true;
  }

  // ---------------------------------------------------------------------------------------
  // Per-solve setup: active sizes, bound rows, cost Hessian. Returns false on a size problem.
  // with_cost = false: only the sizes and bound rows (what setInitialGuess() needs to place the
  // bound multipliers); solve() / prepare() run the whole setup anyway.
  bool setup(bool with_cost = true) {
    for (int k = 0; k <= N; ++k)
      if (!setupStage(k, with_cost)) return false;
    return true;
  }
  bool setupStage(int k, bool with_cost) {
    StageModel& model = prob.model();
    Work& w = wk[k];
    w.nc = model.numEqualities(k);
    w.ng = model.numInequalities(k);
    if (w.nc < 0 || w.nc > w.nc_max || w.ng < 0 || w.ng > w.ng_max) return false;
    w.nb = 0;
    auto addBound = [&](int idx, double sgn, double val) {
      w.bidx[w.nb] = idx;
      w.bsgn[w.nb] = sgn;
      w.bval[w.nb] = val;
      ++w.nb;
    };
    if (k < N) {
      for (int i = 0; i < nu; ++i) {
        if (prob.u_lb[k][i] > -kInf) addBound(i, -1.0, prob.u_lb[k][i]);
        if (prob.u_ub[k][i] < kInf) addBound(i, 1.0, prob.u_ub[k][i]);
      }
    }
    if (k > 0) {
      for (int i = 0; i < nx; ++i) {
        if (prob.x_lb[k][i] > -kInf) addBound(w.nu + i, -1.0, prob.x_lb[k][i]);
        if (prob.x_ub[k][i] < kInf) addBound(w.nu + i, 1.0, prob.x_ub[k][i]);
      }
    }
    if (!with_cost) return true;
    const StageCost& c = prob.cost[k];
    // The cost Hessian [R M'; M Q] is read from prob.cost where needed (not copied here);
    // diagonal (the usual case) when R, Q have exact zeros off the diagonal and M is zero.
    // Must follow the data check (checkAndSetup()).
    w.hdiag.head(w.nu) = c.R.diagonal();
    w.hdiag.tail(nx) = c.Q.diagonal();
    w.hcost_diagonal = cost_diagonal[k] != 0;  // from the data check
    w.wref.head(w.nu) = c.u_ref;
    w.wref.tail(nx) = c.x_ref;
    w.lin.head(w.nu) = c.r;
    w.lin.tail(nx) = c.q;
    return true;
  }

  int ni(int k) const { return wk[k].ng + wk[k].nb; }

  double wval(const Vars& v, int k, int idx) const {
    return idx < wk[k].nu ? v.u[idx] : v.x[idx - wk[k].nu];
  }

  // out = p_{k+1} + P_{k+1} v, the gradient of the cost-to-go of stage k+1 at v (k < N), as
  // one multi-axpy over P_{k+1}'s columns.
  void costToGoGradient(int k, const VectorXd& v, VectorXd& out) const {
    multiAxpyFrom(nx, nx, v.data(), wk[k].pn_cols.data(), wk[k + 1].p.data(), out.data());
  }

  // Calls f(value) with value(t) = the t-th structural non-zero of e's BA: read from `val` (e's
  // non-zeros already gathered, as condenseStage() leaves them in w.ba_val for the
  // factorisation's e) or, without it, from e.BA.
  template <class F>
  static void withBaValues(const Work& w, const Eval& e, const double* val, F f) {
    if (val) {
      f([val](int t) { return val[t]; });
    } else {
      const int* lin = w.ba_lin.data();
      const double* ba = e.BA.data();
      f([lin, ba](int t) { return ba[lin[t]]; });
    }
  }

  // y += [B A]' v (nv), over BA's structural non-zeros when sparse (`val`: withBaValues()).
  void addBAtransposeTimes(const Work& w, const Eval& e, const VectorXd& v, VectorXd& y,
                           const double* val = nullptr) const {
    if (!w.sparse_ba) {
      y.noalias() += e.BA.transpose() * v;
      return;
    }
    const int* cp = w.ba_colptr.data();
    const int* ri = w.ba_row.data();
    auto columnDots = [&](auto value) {  // value(t): the t-th non-zero
      for (int j = 0; j < w.nv; ++j) {
        // two partial sums: the columns hold ~6 non-zeros, one chain would be latency-bound
        double acc0 = 0.0, acc1 = 0.0;
        int t = cp[j];
        for (; t + 1 < cp[j + 1]; t += 2)
          acc0 += value(t) * v[ri[t]], acc1 += value(t + 1) * v[ri[t + 1]];
        if (t < cp[j + 1]) acc0 += value(t) * v[ri[t]];
        y[j] += acc0 + acc1;
      }
    };
    withBaValues(w, e, val, columnDots);
  }
  // y += B du + A dx (nx), the same way.
  void addBATimes(const Work& w, const Eval& e, const VectorXd& du, const VectorXd& dx, VectorXd& y,
                  const double* val = nullptr) const {
    if (!w.sparse_ba) {
      y.noalias() += e.BA.leftCols(nu) * du;
      y.noalias() += e.BA.rightCols(nx) * dx;
      return;
    }
    const int* cp = w.ba_colptr.data();
    const int* ri = w.ba_row.data();
    auto columnAxpys = [&](auto value) {  // value(t): the t-th non-zero
      for (int j = 0; j < w.nv; ++j) {
        const double s = j < nu ? du[j] : dx[j - nu];
        for (int t = cp[j]; t < cp[j + 1]; ++t) y[ri[t]] += value(t) * s;
      }
    };
    withBaValues(w, e, val, columnAxpys);
  }

  // Evaluates all functions at v into e (with Jacobians and cost gradient if jac).
  bool evaluate(const std::vector<Vars>& vs, std::vector<Eval>& es, bool jac) {
    const auto t0 = Clock::now();
    std::atomic<bool> failed{false};  // the stages after a failure are skipped
    forEachStage([&](int k) {
      if (!failed.load(std::memory_order_relaxed) && !evaluateStage(vs, es, jac, k))
        failed.store(true, std::memory_order_relaxed);
    });
    st.model_time_s += seconds(t0, Clock::now());
    return !failed.load();
  }
  // Stage k of evaluate() (on the helper thread for the stages it claims).
  bool evaluateStage(const std::vector<Vars>& vs, std::vector<Eval>& es, bool jac, int k) {
    StageModel& model = prob.model();
    const Vars& v = vs[k];
    Work& w = wk[k];
    Eval& e = es[k];
    const VectorXd& u = v.u;
    if (k < N) {
      if (!model.dynamics(k, v.x, v.u, e.f, e.BA.rightCols(nx), e.BA.leftCols(nu), jac))
        return false;
      if (!e.f.allFinite()) return false;
    }
    if (w.nc > 0) {
      if (!model.equalities(k, v.x, u, e.c.head(w.nc), e.C.block(0, w.nu, w.nc, nx),
                            e.C.block(0, 0, w.nc, w.nu), jac))
        return false;
      if (!e.c.head(w.nc).allFinite()) return false;
    }
    if (w.ng > 0) {
      if (!model.inequalities(k, v.x, u, e.g.head(w.ng), e.G.block(0, w.nu, w.ng, nx),
                              e.G.block(0, 0, w.ng, w.nu), jac))
        return false;
      if (!e.g.head(w.ng).allFinite()) return false;
    }
    w.dwr.head(w.nu) = v.u - w.wref.head(w.nu);
    w.dwr.tail(nx) = v.x - w.wref.tail(nx);
    VectorXd& hd = jac ? e.gradf : w.ctmp;
    if (w.hcost_diagonal) {
      hd = w.hdiag.cwiseProduct(w.dwr);
    } else {
      const StageCost& c = prob.cost[k];
      hd.tail(nx).noalias() = c.Q * w.dwr.tail(nx);
      if (w.nu > 0) {
        hd.head(w.nu).noalias() = c.R * w.dwr.head(w.nu);
        hd.head(w.nu).noalias() += c.M.transpose() * w.dwr.tail(nx);
        hd.tail(nx).noalias() += c.M * w.dwr.head(w.nu);
      }
    }
    e.cost = 0.5 * w.dwr.dot(hd);
    if (jac) e.gradf += w.lin;
    e.cost += w.lin.head(w.nu).dot(v.u) + w.lin.tail(nx).dot(v.x);
    if (jac && !(allFiniteTopRows(e.BA, e.BA.rows()) && allFiniteTopRows(e.C, w.nc) &&
                 allFiniteTopRows(e.G, w.ng)))
      return false;
    return true;
  }

  double ineqValue(const Vars& v, const Eval& e, int k, int i) const {
    const Work& w = wk[k];
    if (i < w.ng) return e.g[i] - opt.bound_relax;
    const int j = i - w.ng;
    return w.bsgn[j] * (wval(v, k, w.bidx[j]) - w.bval[j]) -
           opt.bound_relax * std::max(1.0, std::abs(w.bval[j]));
  }

  // sum_i log s[i] with one log per eight slacks (the log of their product; eight logs when the
  // product leaves [1e-300, 1e300] or is NaN): the logs were most of a merit evaluation's cost
  static double sumLog(const double* s, int n) {
    double sum = 0.0;
    int i = 0;
    for (; i + 8 <= n; i += 8) {
      const double p = ((s[i] * s[i + 1]) * (s[i + 2] * s[i + 3])) *
                       ((s[i + 4] * s[i + 5]) * (s[i + 6] * s[i + 7]));
      sum += (p > 1e-300 && p < 1e300)
                 ? std::log(p)
                 : std::log(s[i]) + std::log(s[i + 1]) + std::log(s[i + 2]) + std::log(s[i + 3]) +
                       std::log(s[i + 4]) + std::log(s[i + 5]) + std::log(s[i + 6]) +
                       std::log(s[i + 7]);
    }
    for (; i < n; ++i) sum += std::log(s[i]);
    return sum;
  }

  // Constraint violation (l1) and barrier objective.
  void meritValues(const std::vector<Vars>& v, const std::vector<Eval>& es, double mu_,
                   double& theta, double& phi, double& cost) {
    forEachStage([&](int k) {
      StageMeasures& r = measures[k];
      const Work& w = wk[k];
      const Eval& e = es[k];
      const Vars& vk = v[k];
      r.cost = e.cost;
      r.theta = 0.0;
      if (k < N) r.theta += (e.f - v[k + 1].x).lpNorm<1>();
      if (w.nc > 0) r.theta += e.c.head(w.nc).lpNorm<1>();
      const int n = ni(k);
      for (int i = 0; i < n; ++i) r.theta += std::abs(ineqValue(vk, e, k, i) + vk.s[i]);
      r.log_s = sumLog(vk.s.data(), n);
    });
    theta = (v[0].x - prob.x0).lpNorm<1>();
    phi = 0.0;
    cost = 0.0;
    for (int k = 0; k <= N; ++k) {
      cost += measures[k].cost;
      theta += measures[k].theta;
      phi -= measures[k].log_s;
    }
    phi = cost + mu_ * phi;
  }

  // Stage k's share of residuals() / meritValues(); summed (in stage order) or maximised over
  // the stages afterwards, so that the helper can take half of the stages with the same result.
  struct StageMeasures {
    double primal = 0.0, viol = 0.0, dual = 0.0, compl0 = 0.0, complmu = 0.0;
    double sum_z = 0.0, sum_mult = 0.0;
    int n_z = 0, n_mult = 0;
    double theta = 0.0, log_s = 0.0, cost = 0.0;  // merit
  };
  std::vector<StageMeasures> measures;  // N+1 (constructor)

  // f(k) for every stage: on both threads when there is a helper (stage-local work only).
  template <class F>
  void forEachStage(F&& f) {
    if (helper) {
      helper->forEach(N + 1, f);
    } else {
      for (int k = 0; k <= N; ++k) f(k);
    }
  }

  // KKT residuals at the current iterate (needs ev with Jacobians); leaves each stage's
  // Lagrangian gradient in wk[k].dwr.
  void residuals(double mu_, double& primal, double& dual, double& compl0, double& complmu,
                 double& sd, double& sc, double& max_viol) {
    forEachStage([&](int k) { stageResiduals(k, mu_, measures[k]); });
    primal = (cur[0].x - prob.x0).lpNorm<Eigen::Infinity>();
    max_viol = primal;
    dual = 0.0;
    compl0 = 0.0;
    complmu = 0.0;
    double sum_mult = 0.0, sum_z = 0.0;
    int n_mult = 0, n_z = 0;
    for (int k = 0; k <= N; ++k) {
      const StageMeasures& r = measures[k];
      primal = std::max(primal, r.primal);
      max_viol = std::max(max_viol, r.viol);
      dual = std::max(dual, r.dual);
      compl0 = std::max(compl0, r.compl0);
      complmu = std::max(complmu, r.complmu);
      sum_z += r.sum_z;
      sum_mult += r.sum_mult;
      n_z += r.n_z;
      n_mult += r.n_mult;
    }
    const double smax = 100.0;
    sd = std::max(smax, (sum_mult + sum_z) / std::max(1, n_mult + n_z)) / smax;
    sc = std::max(smax, sum_z / std::max(1, n_z)) / smax;
  }
  void stageResiduals(int k, double mu_, StageMeasures& r) {
    r = StageMeasures{};
    Work& w = wk[k];
    const Eval& e = ev[k];
    const Vars& v = cur[k];
    if (k < N) {
      const double d = (e.f - cur[k + 1].x).lpNorm<Eigen::Infinity>();
      r.primal = std::max(r.primal, d);
      r.viol = std::max(r.viol, d);
    }
    if (w.nc > 0) {
      const double d = e.c.head(w.nc).lpNorm<Eigen::Infinity>();
      r.primal = std::max(r.primal, d);
      r.viol = std::max(r.viol, d);
    }
    // Lagrangian gradient in [u; x]
    w.dwr = e.gradf;
    if (k < N) addBAtransposeTimes(w, e, cur[k + 1].lam, w.dwr);
    w.dwr.tail(nx) -= v.lam;
    if (w.nc > 0) w.dwr.noalias() += e.C.topRows(w.nc).transpose() * v.mu.head(w.nc);
    if (w.ng > 0) w.dwr.noalias() += e.G.topRows(w.ng).transpose() * v.z.head(w.ng);
    for (int j = 0; j < w.nb; ++j) w.dwr[w.bidx[j]] += w.bsgn[j] * v.z[w.ng + j];
    if (k == 0) {
      // lam_0, the multiplier of x_0 = x0, appears in no other equation: take the value that
      // makes the x_0-gradient vanish (the primal iterate and the other multipliers are
      // unchanged; the Newton step's lam_0 is only accurate to first order)
      cur[0].lam += w.dwr.tail(nx);
      w.dwr.tail(nx).setZero();
    }
    r.dual = w.dwr.lpNorm<Eigen::Infinity>();
    if (opt.print_level > 1 && r.dual > 0.0) {
      Eigen::Index im;
      w.dwr.cwiseAbs().maxCoeff(&im);
      std::printf("   dual max stage %d comp %d val %.3e\n", k, int(im), w.dwr[im]);
    }
    for (int i = 0; i < ni(k); ++i) {
      const double gi = ineqValue(v, e, k, i);
      r.primal = std::max(r.primal, std::abs(gi + v.s[i]));
      r.viol = std::max(r.viol, gi);
      r.compl0 = std::max(r.compl0, v.s[i] * v.z[i]);
      r.complmu = std::max(r.complmu, std::abs(v.s[i] * v.z[i] - mu_));
      r.sum_z += std::abs(v.z[i]);
      ++r.n_z;
    }
    r.sum_mult = v.lam.lpNorm<1>() + v.mu.head(w.nc).lpNorm<1>();
    r.n_mult = nx + w.nc;
  }

  // ---------------------------------------------------------------------------------------
  // Newton system: condensation of the inequalities into H, h.
  // Returns false when the model's constraint Hessian failed or is not finite.
  bool condense(double mu_, bool exact) {
    for (int k = 0; k <= N; ++k)
      if (!condenseStage(k, mu_, exact, st.hessian_time_s)) return false;
    return true;
  }
  // Stage k of condense(); the curvature's time is added to hess_s. Runs on the helper thread
  // (look-ahead of the recursion) when there is one.
  bool condenseStage(int k, double mu_, bool exact, double& hess_s) {
    StageModel& model = prob.model();
    exact = exact && model.hasConstraintHessian();
    Work& w = wk[k];
    const Eval& e = ev[k];
    const Vars& v = cur[k];
    if (w.hcost_diagonal) {
      w.H.setZero();
      w.H.diagonal() = w.hdiag;
    } else {
      const StageCost& c = prob.cost[k];
      w.H.topLeftCorner(w.nu, w.nu) = c.R;
      w.H.bottomRightCorner(nx, nx) = c.Q;
      w.H.bottomLeftCorner(nx, w.nu) = c.M;
      w.H.topRightCorner(w.nu, nx) = c.M.transpose();
    }
    if (exact) {
      // H is [u; x] ordered; the recursion reads its lower triangle only
      const int nv = w.nv;
      if (curv_reuse_active && k < N - 1 && w.curv_valid) {
        for (int j = 0; j < nv; ++j) {  // H += the shifted curvature (shiftCurvature())
          const double* src = &w.Hcurv(j, j);
          double* dst = &w.H(j, j);
          for (int i = 0; i < nv - j; ++i) dst[i] += src[i];
        }
        // reused once: only an evaluated curvature is shifted on (else it would age a stage
        // per solve whenever a warm solve ends after this one factorisation)
        w.curv_valid = false;
      } else {
        const auto th = Clock::now();
        curvature_evaluations.fetch_add(1, std::memory_order_relaxed);
        w.curv_valid = false;
        const bool ok =
            model.constraintHessian(k, v.x, v.u, k < N ? cur[k + 1].lam : empty_u, v.mu.head(w.nc),
                                    v.z.head(w.ng), w.H.bottomRightCorner(nx, nx),
                                    w.H.bottomLeftCorner(nx, w.nu), w.H.topLeftCorner(w.nu, w.nu));
        hess_s += seconds(th, Clock::now());
        if (!ok) return false;
        if (!std::isfinite(w.H.sum())) return false;  // (Eigen's allFinite() is a scalar loop)
        // the curvature alone (H less the cost Hessian), kept for the next warm solve's first
        // step; stages with a diagonal cost Hessian only (the NMPC's; with a general one the
        // next step evaluates the curvature)
        if (w.hcost_diagonal && opt.reuse_shifted_curvature) {
          for (int j = 0; j < nv; ++j) std::copy_n(&w.H(j, j), nv - j, &w.Hcurv(j, j));
          w.Hcurv.diagonal() -= w.hdiag;
          w.curv_valid = true;
        }
      }
    } else {
      w.curv_valid = false;
    }
    w.h = e.gradf;
    const int n = ni(k);
    for (int i = 0; i < n; ++i) {
      const double si = v.s[i];
      w.sfact[i] = si;
      w.sig[i] = v.z[i] / si;
      w.rg[i] = ineqValue(v, e, k, i) + si;
      w.coef[i] = mu_ / si + w.sig[i] * w.rg[i];
    }
    // H += G' Sigma G (lower triangle; the recursion reads only that) over the non-zeros of
    // each row: constraint rows touch a few variables (friction faces ~12 of 42), so this is
    // ~10x fewer multiply-adds than the dense rank update.
    // The rows' non-zeros are kept (growptr, gcol, gval) for the other products with G of this
    // factorisation (h here, the chord right-hand side; read from the rows of the column-major
    // G, each costs a strided pass), and in column order (gcr, gcc, gcv) for the slack step.
    int nnz = 0;
    for (int i = 0; i < w.ng; ++i) {
      w.growptr[i] = nnz;
      int* nzi = w.gcol.data() + nnz;
      double* gv = w.gval.data() + nnz;
      int n = 0;
      for (int j = 0; j < w.nv; ++j) {
        const double g = e.G(i, j);
        if (g != 0.0) nzi[n] = j, gv[n++] = g;
      }
      nnz += n;
      const double sg = w.sig[i], ci = w.coef[i];
      for (int a = 0; a < n; ++a) {
        const double ga = sg * gv[a];
        double* hcol = &w.H(0, nzi[a]);
        for (int b = a; b < n; ++b) hcol[nzi[b]] += ga * gv[b];
        w.h[nzi[a]] += ci * gv[a];
      }
    }
    w.growptr[w.ng] = nnz;
    // column order by a counting sort of the row lists
    int* start = w.gcstart.data();
    std::fill_n(start, w.nv + 1, 0);
    for (int t = 0; t < nnz; ++t) ++start[w.gcol[t] + 1];
    for (int j = 0; j < w.nv; ++j) start[j + 1] += start[j];
    for (int i = 0; i < w.ng; ++i)
      for (int t = w.growptr[i]; t < w.growptr[i + 1]; ++t) {
        const int q = start[w.gcol[t]]++;
        w.gcr[q] = i, w.gcc[q] = w.gcol[t], w.gcv[q] = w.gval[t];
      }
    for (int j = 0; j < w.nb; ++j) {
      const int idx = w.bidx[j];
      w.H(idx, idx) += w.sig[w.ng + j];
      w.h[idx] += w.bsgn[j] * w.coef[w.ng + j];
    }
    if (k < N) {
      w.b = e.f - cur[k + 1].x;
      if (w.sparse_ba) {
        const double* ba = e.BA.data();
        const int* lin = w.ba_lin.data();
        double* val = w.ba_val.data();
        const int nnz = static_cast<int>(w.ba_val.size());
        for (int t = 0; t < nnz; ++t) val[t] = ba[lin[t]];
      }
    }
    // the elimination, assuming stage k+1 propagates no rows (the recursion checks): here it
    // runs ahead of the recursion on the helper, when the helper has time for it
    w.elim_done = k < N && elim_in_condensation;
    if (w.elim_done) eliminate(k, 0);
    return true;
  }

  // Stage k's constraint rows E = [C c; Gp_{k+1} BA, Gp_{k+1} b + gp_{k+1}] (m_next = the
  // rows stage k+1 propagates): Gaussian elimination with full pivoting on the u columns (rank
  // rho, permutation perm / pidx, row operations L), the echelon form of the state-only rest
  // (Gp_k, gp_k), and W' = -(U11^-1 [U12 Ex1 e1])' by back substitution. Needs nothing of the
  // recursion but stage k+1's propagated rows, so without them it runs in the condensation.
  void eliminate(int k, int m_next) {
    Work& w = wk[k];
    const Eval& e = ev[k];
    const int nv = w.nv;
    w.m_next = m_next;
    w.m = w.nc + m_next;
    const int m = w.m;
    if (w.nc > 0) {
      w.E.topLeftCorner(w.nc, nv) = e.C.topRows(w.nc);
      w.E.col(nv).head(w.nc) = e.c.head(w.nc);
    }
    if (m_next > 0) {
      const Work& wn = wk[k + 1];
      w.E.block(w.nc, 0, m_next, nv).noalias() = wn.Gp.topRows(m_next) * e.BA;
      w.E.col(nv).segment(w.nc, m_next) = wn.gp.head(m_next);
      w.E.col(nv).segment(w.nc, m_next).noalias() += wn.Gp.topRows(m_next) * w.b;
    }
    for (int i = 0; i < nu; ++i) w.perm[i] = i;
    w.rho = 0;
    if (m > 0) {
      w.L.topLeftCorner(m, m).setIdentity();
      // phase 1: full pivoting on the u block
      double scale = w.E.topLeftCorner(m, nu).lpNorm<Eigen::Infinity>();
      const double tol = opt.pivot_tol * std::max(1.0, scale);
      int t = 0;
      for (; t < std::min(m, nu); ++t) {
        int ip = t, jp = t;
        double best_abs = 0.0;
        for (int j = t; j < nu; ++j)
          for (int i = t; i < m; ++i)
            if (std::abs(w.E(i, j)) > best_abs) best_abs = std::abs(w.E(i, j)), ip = i, jp = j;
        if (best_abs <= tol) break;
        if (ip != t) {
          w.E.row(t).swap(w.E.row(ip));
          w.L.row(t).head(m).swap(w.L.row(ip).head(m));
        }
        if (jp != t) {
          w.E.col(t).head(m).swap(w.E.col(jp).head(m));
          std::swap(w.perm[t], w.perm[jp]);
        }
        const double piv = w.E(t, t);
        for (int i = t + 1; i < m; ++i) {
          const double f = w.E(i, t) / piv;
          if (f == 0.0) continue;
          w.E.row(i).segment(t, nv + 1 - t) -= f * w.E.row(t).segment(t, nv + 1 - t);
          w.L.row(i).head(m) -= f * w.L.row(t).head(m);
          w.E(i, t) = 0.0;
        }
      }
      w.rho = t;
      if (m > w.rho) w.E.block(w.rho, 0, m - w.rho, nu).setZero();
      // phase 2: echelon form of the state-only rows
      w.mk = echelonX(w, w.rho, nu, w.inconsistency);
      w.Gp.topRows(w.mk) = w.E.block(w.rho, nu, w.mk, nx);
      w.gp.head(w.mk) = w.E.col(nv).segment(w.rho, w.mk);
    } else {
      w.mk = 0;
      w.inconsistency = 0.0;
    }
    const int na = nv + 1;
    const int rho = w.rho, n2 = na - rho;
    int* pidx = w.pidx.data();
    for (int i = 0; i < na; ++i) pidx[i] = i < nu ? w.perm[i] : i;
    double* ca = w.mcoef.data();
    const double** pa = w.mptr.data();
    for (int t = rho - 1; t >= 0; --t) {
      double* wt = &w.Wt(0, t);
      for (int i = 0; i < n2; ++i) wt[i] = -w.E(t, rho + i);
      for (int r = t + 1; r < rho; ++r) ca[r - t - 1] = -w.E(t, r), pa[r - t - 1] = &w.Wt(0, r);
      multiAxpy(n2, rho - t - 1, ca, pa, wt);
      const double inv = 1.0 / w.E(t, t);
      for (int i = 0; i < n2; ++i) wt[i] *= inv;
    }
  }

  // Row echelon reduction of rows [r0, m) of E on the x columns [c0, c0+nx); returns the rank
  // and records the residual of the rows that became zero.
  int echelonX(Work& w, int r0, int c0, double& incons) {
    const int m = w.m;
    int r = r0;
    double scale = 0.0;
    for (int i = r0; i < m; ++i)
      for (int j = c0; j < c0 + nx; ++j) scale = std::max(scale, std::abs(w.E(i, j)));
    const double tol = opt.pivot_tol * std::max(1.0, scale);
    const int ncol = w.nv + 1;
    for (int j = c0; j < c0 + nx && r < m; ++j) {
      int ip = r;
      double best_abs = std::abs(w.E(r, j));
      for (int i = r + 1; i < m; ++i)
        if (std::abs(w.E(i, j)) > best_abs) best_abs = std::abs(w.E(i, j)), ip = i;
      if (best_abs <= tol) continue;
      if (ip != r) {
        w.E.row(r).head(ncol).swap(w.E.row(ip).head(ncol));
        w.L.row(r).head(m).swap(w.L.row(ip).head(m));
      }
      const double piv = w.E(r, j);
      for (int i = r + 1; i < m; ++i) {
        const double f = w.E(i, j) / piv;
        if (f == 0.0) continue;
        w.E.row(i).segment(j, ncol - j) -= f * w.E.row(r).segment(j, ncol - j);
        w.L.row(i).head(m) -= f * w.L.row(r).head(m);
        w.E(i, j) = 0.0;
      }
      ++r;
    }
    incons = 0.0;
    for (int i = r; i < m; ++i) incons = std::max(incons, std::abs(w.E(i, w.nv)));
    return r - r0;
  }

  // Backward generalized Riccati recursion with regularisation delta on the Hessian.
  // During a look-ahead (la.active) stage k first waits for its condensed system.
  bool backward(double delta) {
    LookAheadTimes unused;
    return backward(delta, unused);
  }
  bool backward(double delta, LookAheadTimes& times) {
    // terminal stage
    if (la.active && !stageCondensed(N, times)) return false;
    {
      Work& w = wk[N];
      w.P = w.H.selfadjointView<Eigen::Lower>();
      w.P.diagonal().array() += delta;
      w.p = w.h;
      w.m = w.nc;
      w.rho = 0;
      if (w.m > 0) {
        w.E.topLeftCorner(w.m, nx) = ev[N].C.topRows(w.nc);
        w.E.col(nx).head(w.m) = ev[N].c.head(w.nc);
        w.L.topLeftCorner(w.m, w.m).setIdentity();
        w.mk = echelonX(w, 0, 0, w.inconsistency);
        w.Gp.topRows(w.mk) = w.E.block(0, 0, w.mk, nx);
        w.gp.head(w.mk) = w.E.col(nx).head(w.mk);
      } else {
        w.mk = 0;
        w.inconsistency = 0.0;
      }
    }
    for (int k = N - 1; k >= 0; --k) {
      if (la.active && !stageCondensed(k, times)) return false;
      Work& w = wk[k];
      const Work& wn = wk[k + 1];
      const Eval& e = ev[k];
      const int nv = w.nv;
      // Ha = [H + BA' P BA, h + BA'(P b + p); ., 0]
      // (lower triangles only; P = L L' makes BA' P BA a symmetric rank-nx update)
      auto Hbar = rs.Ha.topLeftCorner(nv, nv);
      w.hg = w.h;
      if (w.sparse_ba) {
        // BA' P BA and BA'(P b + p) over the structural non-zeros of BA (contiguous axpys);
        // the first pass of each column reads H (P BA: nothing) instead of a separate copy
        const int* cp = w.ba_colptr.data();
        const double* val = w.ba_val.data();
        for (int j = 0; j < nv; ++j)
          multiAxpyFrom(nx, cp[j + 1] - cp[j], val + cp[j], w.ba_p.data() + cp[j], nullptr,
                        &rs.PBA(0, j));
        transposeInto(nx, nv, rs.PBA.data(), static_cast<int>(rs.PBA.outerStride()), rs.PBAt.data(),
                      static_cast<int>(rs.PBAt.outerStride()));
        for (int j = 0; j < nv; ++j) {
          multiAxpyFrom(nv - j, cp[j + 1] - cp[j], val + cp[j], w.ba_pt.data() + cp[j], &w.H(j, j),
                        &rs.Ha(j, j));
          rs.Ha(j, j) += delta;
        }
        costToGoGradient(k, w.b, w.tx);
        addBAtransposeTimes(w, e, w.tx, w.hg, val);
      } else {
        // column copies of the lower triangle (Eigen's triangular assignment goes entry by entry)
        for (int j = 0; j < nv; ++j) {
          std::copy_n(&w.H(j, j), nv - j, &rs.Ha(j, j));
          rs.Ha(j, j) += delta;
        }
        w.hg.noalias() += e.BA.transpose() * wn.p;
        bool chol = false;
        if (kCholeskyProduct) {
          rs.Lp = wn.P;
          Eigen::Ref<MatrixXd> Lr(rs.Lp);
          Eigen::LLT<Eigen::Ref<MatrixXd>> lltp(Lr);
          chol = lltp.info() == Eigen::Success;
        }
        if (chol) {
          rs.PBA.noalias() = rs.Lp.triangularView<Eigen::Lower>().transpose() * e.BA;
          Hbar.selfadjointView<Eigen::Lower>().rankUpdate(rs.PBA.transpose());
          w.tx.noalias() = rs.Lp.triangularView<Eigen::Lower>().transpose() * w.b;
          w.hg.noalias() += rs.PBA.transpose() * w.tx;
        } else {  // plain products (AVX builds, or P only semidefinite)
          rs.PBA.noalias() = wn.P * e.BA;
          Hbar.noalias() += e.BA.transpose() * rs.PBA;
          w.tx.noalias() = wn.P * w.b;
          w.hg.noalias() += e.BA.transpose() * w.tx;
        }
      }
      rs.Ha.row(nv).head(nv) = w.hg.transpose();
      rs.Ha(nv, nv) = 0.0;
      // the constraint rows' elimination and W' (done in the condensation when stage k+1
      // propagates no rows, which is what it assumed)
      if (!(w.elim_done && wn.mk == 0)) eliminate(k, wn.mk);
      // Reduction onto [u2; x; 1] in the permuted order (pidx): with u1 = W [u2; x; 1],
      // Hr = Hp22 + Z'W + W'Z, Z = Hp12 + 1/2 Hp11 W (lower triangles only). The inner
      // dimensions here are rho and nz (a few rows), where column axpys beat Eigen's packed
      // GEMM kernels by a wide margin.
      const int na = nv + 1;
      const int rho = w.rho, n2 = na - rho, nz = nu - rho;
      const int* pidx = w.pidx.data();
      auto ha = [&](int i, int j) { return i >= j ? rs.Ha(i, j) : rs.Ha(j, i); };
      auto Hr = rs.Hr.topLeftCorner(n2, n2);
      // gather the lower triangle of Hp22; the x and 1 rows/columns are not permuted (with
      // rho > 0 the update Z'W + W'Z below reads those columns from Ha itself)
      for (int j = 0; j < n2; ++j) {
        const int pj = pidx[rho + j];
        if (rho + j >= nu) {
          if (rho == 0) Hr.col(j).tail(n2 - j) = rs.Ha.col(pj).tail(n2 - j);
        } else {
          // u2 rows permuted, the x and 1 rows (below the diagonal of column pj) are not
          for (int i = j; i < nz; ++i) Hr(i, j) = ha(pidx[rho + i], pj);
          Hr.col(j).tail(na - nu) = rs.Ha.col(pj).tail(na - nu);
        }
      }
      if (rho > 0) {
        // Hp1t = (rows [0, rho) of Hp)'
        for (int t = 0; t < rho; ++t) {
          for (int i = 0; i < nu; ++i) w.Hp1t(i, t) = ha(pidx[i], pidx[t]);
          w.Hp1t.col(t).tail(na - nu) = rs.Ha.col(pidx[t]).tail(na - nu);
        }
        double* ca = w.mcoef.data();
        const double** pa = w.mptr.data();
        for (int t = 0; t < rho; ++t) {
          double* zt = &w.Zt(0, t);
          std::copy_n(&w.Hp1t(rho, t), n2, zt);
          for (int r = 0; r < rho; ++r) ca[r] = 0.5 * w.Hp1t(r, t), pa[r] = &w.Wt(0, r);
          multiAxpy(n2, rho, ca, pa, zt);
        }
        for (int t = 0; t < rho; ++t) pa[2 * t] = &w.Zt(0, t), pa[2 * t + 1] = &w.Wt(0, t);
        for (int j = 0; j < n2; ++j) {
          for (int t = 0; t < rho; ++t) ca[2 * t] = w.Wt(j, t), ca[2 * t + 1] = w.Zt(j, t);
          const double* src = j < nz ? &rs.Hr(j, j) : &rs.Ha(rho + j, rho + j);
          multiAxpyFrom(n2 - j, 2 * rho, ca, pa, src, &rs.Hr(j, j), j);
        }
      }
      // Riccati step on the free inputs u2: Ruu = L L', V' = Hr[u2 rows..]' L^-T,
      // P = Qxx - Vx' Vx, p = q - Vx' v1, K' = -V' L^-1
      MatrixXd& P = w.P;
      if (nz > 0) {
        Eigen::Ref<MatrixXd> Ruu = rs.Hr.topLeftCorner(nz, nz);
        Eigen::LLT<Eigen::Ref<MatrixXd>> llt(Ruu);
        if (llt.info() != Eigen::Success) return false;
        const auto Lr = rs.Hr.topLeftCorner(nz, nz);
        for (int j = 0; j < nz; ++j) std::copy_n(&Lr(j, j), nz - j, &w.Lr(j, j));  // chord steps
        // V' = rows [nz, n2) x columns [0, nz) of Hr ((nx+1) x nz), overwritten in place
        auto Vt = [&](int i, int t) -> double& { return rs.Hr(nz + i, t); };
        double* ca = w.mcoef.data();
        const double** pa = w.mptr.data();
        for (int t = 0; t < nz; ++t) {
          double* vt = &Vt(0, t);
          for (int r = 0; r < t; ++r) ca[r] = -Lr(t, r), pa[r] = &Vt(0, r);
          multiAxpy(nx + 1, t, ca, pa, vt);
          const double inv = 1.0 / Lr(t, t);
          for (int i = 0; i <= nx; ++i) vt[i] *= inv;
        }
        for (int t = 0; t < nz; ++t) pa[t] = &Vt(0, t);
        for (int j = 0; j < nx; ++j) {
          for (int t = 0; t < nz; ++t) ca[t] = -Vt(j, t);
          multiAxpyFrom(nx - j, nz, ca, pa, &rs.Hr(nz + j, nz + j), &P(j, j), j);
        }
        for (int i = 0; i < nx; ++i) w.p[i] = rs.Hr(nz + nx, nz + i);
        for (int t = 0; t < nz; ++t) ca[t] = -Vt(nx, t);
        multiAxpy(nx, nz, ca, pa, w.p.data());
        // Kt ((nx+1) x nz): u2 = Kt' [x; 1]
        for (int t = nz - 1; t >= 0; --t) {
          double* kt = &w.Kt(0, t);
          for (int i = 0; i <= nx; ++i) kt[i] = -Vt(i, t);
          for (int r = t + 1; r < nz; ++r) ca[r - t - 1] = -Lr(r, t), pa[r - t - 1] = &w.Kt(0, r);
          multiAxpy(nx + 1, nz - t - 1, ca, pa, kt);
          const double inv = 1.0 / Lr(t, t);
          for (int i = 0; i <= nx; ++i) kt[i] *= inv;
        }
      } else {
        for (int j = 0; j < nx; ++j) P.col(j).tail(nx - j) = rs.Hr.col(j).segment(j, nx - j);
        for (int i = 0; i < nx; ++i) w.p[i] = rs.Hr(nx, i);
      }
      copyLowerToUpper(nx, P.data(), static_cast<int>(P.outerStride()));
      // a NaN or Inf anywhere makes the sum non-finite (overflow only errs on the safe side)
      if (!std::isfinite(P.sum() + w.p.sum())) return false;
    }
    return true;
  }

  // ---------------------------------------------------------------------------------------
  // Chord (simplified Newton) step: the matrices of the last factorisation (Hessian, Jacobians,
  // Sigma, the elimination, P, K) with the residuals of the current iterate. Only the affine
  // parts of the recursion are recomputed: a few matrix-vector products per stage.

  // Stage k's right-hand side for a chord step at the current iterate: J_f d = -F with J_f the
  // KKT matrix of the factorisation point (its Jacobians are in `evf`, its Hessian and Sigma in
  // wk) and F the KKT residuals here (the dual residual dwr from residuals(), the defects, the
  // inequality values). In the recursion's new-multiplier form the condensed gradient is
  //   h = dwr + [0; lam_k] - BA_f' lam_{k+1} - C_f' mu + G_f' zc,  zc = z_new - z - sigma_f G_f dw
  //     = (mu - s z)/s_f + sigma_f (g + s)
  // (bounds alike), from z_f ds + s_f dz = mu - s z and ds = -(g + s) - G_f dw. At the
  // factorisation point this is condenseStage()'s h.
  void condenseRhs(int k, double mu_, const std::vector<Eval>& evf) {
    Work& w = wk[k];
    const Eval& e = ev[k];
    const Eval& ef = evf[k];
    const Vars& v = cur[k];
    w.h = w.dwr;
    w.h.tail(nx) += v.lam;
    if (k < N) {
      w.tx = -cur[k + 1].lam;
      addBAtransposeTimes(w, ef, w.tx, w.h, w.ba_val.data());
    }
    if (w.nc > 0) w.h.noalias() -= ef.C.topRows(w.nc).transpose() * v.mu.head(w.nc);
    const int n = ni(k);
    for (int i = 0; i < n; ++i) {
      w.rg[i] = ineqValue(v, e, k, i) + v.s[i];
      w.coef[i] = (mu_ - v.s[i] * v.z[i]) / w.sfact[i] + w.sig[i] * w.rg[i];
    }
    for (int i = 0; i < w.ng; ++i)
      for (int t = w.growptr[i]; t < w.growptr[i + 1]; ++t) w.h[w.gcol[t]] += w.gval[t] * w.coef[i];
    for (int j = 0; j < w.nb; ++j) w.h[w.bidx[j]] += w.bsgn[j] * w.coef[w.ng + j];
    if (k < N) w.b = e.f - cur[k + 1].x;
  }

  // The elimination's row operations L applied to stage k's new constraint residuals
  // [c; Gp_{k+1}' b + gp_{k+1}] (E's last column): the pivot rows' residuals, the propagated
  // state-only rows' gp and the inconsistency of the rows that vanished.
  void chordElimination(int k) {
    Work& w = wk[k];
    const int m = w.m;
    const int nv = w.nv;  // E's affine column (nx at k = N)
    if (m == 0) {
      w.inconsistency = 0.0;
      return;
    }
    auto e0 = w.etat.head(m);
    e0.head(w.nc) = ev[k].c.head(w.nc);
    if (k < N && w.m_next > 0) {
      const Work& wn = wk[k + 1];
      e0.segment(w.nc, w.m_next) = wn.gp.head(w.m_next);
      e0.segment(w.nc, w.m_next).noalias() += wn.Gp.topRows(w.m_next) * w.b;
    }
    w.eta.head(m).noalias() = w.L.topLeftCorner(m, m) * e0;
    for (int i = 0; i < m; ++i) w.E(i, nv) = w.eta[i];
    w.gp.head(w.mk) = w.eta.segment(w.rho, w.mk);
    w.inconsistency = 0.0;
    for (int i = w.rho + w.mk; i < m; ++i)
      w.inconsistency = std::max(w.inconsistency, std::abs(w.eta[i]));
  }

  // The backward recursion's affine parts for the current right-hand sides (condenseRhs):
  // hg, E's residual column, the affine rows of W', Hp1t, Z' and Hr, then k and p. The same
  // formulas as backward() restricted to the last row / column of the augmented matrices.
  void chordBackward(const std::vector<Eval>& evf) {
    {
      Work& w = wk[N];
      w.p = w.h;
      chordElimination(N);
    }
    for (int k = N - 1; k >= 0; --k) {
      Work& w = wk[k];
      const int nv = w.nv, na = nv + 1, rho = w.rho, n2 = na - rho, nz = nu - rho, a = n2 - 1;
      w.hg = w.h;
      costToGoGradient(k, w.b, w.tx);
      addBAtransposeTimes(w, evf[k], w.tx, w.hg, w.ba_val.data());
      chordElimination(k);
      const int* pidx = w.pidx.data();
      for (int t = rho - 1; t >= 0; --t) {
        double acc = -w.E(t, nv);
        for (int r = t + 1; r < rho; ++r) acc -= w.E(t, r) * w.Wt(a, r);
        w.Wt(a, t) = acc / w.E(t, t);
      }
      for (int t = 0; t < rho; ++t) w.Hp1t(nv, t) = w.hg[pidx[t]];
      for (int t = 0; t < rho; ++t) {
        double acc = w.Hp1t(nv, t);
        for (int r = 0; r < rho; ++r) acc += 0.5 * w.Hp1t(r, t) * w.Wt(a, r);
        w.Zt(a, t) = acc;
      }
      double* hr = rs.hr.data();
      for (int j = 0; j < a; ++j) {
        double acc = w.hg[pidx[rho + j]];
        for (int t = 0; t < rho; ++t) acc += w.Zt(a, t) * w.Wt(j, t) + w.Wt(a, t) * w.Zt(j, t);
        hr[j] = acc;
      }
      // k = -Ruu^-1 r_u (Kt's affine row), p = q + K' r_u
      double* v1 = rs.v1.data();
      for (int t = 0; t < nz; ++t) {
        double acc = hr[t];
        for (int r = 0; r < t; ++r) acc -= w.Lr(t, r) * v1[r];
        v1[t] = acc / w.Lr(t, t);
      }
      for (int t = nz - 1; t >= 0; --t) {
        double acc = -v1[t];
        for (int r = t + 1; r < nz; ++r) acc -= w.Lr(r, t) * w.Kt(nx, r);
        w.Kt(nx, t) = acc / w.Lr(t, t);
      }
      w.p = Eigen::Map<const VectorXd>(hr + nz, nx);
      if (nz > 0) w.p.noalias() += w.Kt.topLeftCorner(nx, nz) * rs.hr.head(nz);
    }
  }

  // Newton system at the current iterate (condensation, curvature, backward recursion), timed.
  // With a helper thread, the helper condenses stages N, N-1, ... while this thread runs the
  // recursion right behind it (the recursion at stage k needs only stage k's condensed system);
  // a stage the helper has not claimed yet when the recursion reaches it is condensed here.
  // With `evaluate_stages` (RTI with a helper), each stage is also evaluated there first
  // (prepareStage), so the model evaluations run beside the recursion as well.
  bool newtonSystem(double mu_, bool exact, bool evaluate_stages = false) {
    const auto t0 = Clock::now();
    elim_in_condensation = !(exact && prob.model().hasConstraintHessian()) || curv_reuse_active;
    const double hess0 = st.hessian_time_s;
    bool ok;
    if (helper) {
      for (int k = 0; k <= N; ++k) ready[k].store(0, std::memory_order_relaxed);
      la.failed.store(false, std::memory_order_relaxed);
      la.mu = mu_;
      la.exact = exact;
      la.evaluate = evaluate_stages;
      LookAheadTimes times[2];  // on this thread / on the helper
      auto item = [&](int i) { condenseClaimed(N - i, times[currentStageWorker() == 0 ? 0 : 1]); };
      helper->begin(N + 1, item);  // item i = stage N - i
      la.active = true;
      ok = backward(0.0, times[0]);
      la.active = false;
      helper->finish();
      ok = ok || (!la.failed.load() && factoriseRegularised());
      // the curvature (and model) ran beside the recursion: its time is reported, not subtracted
      st.hessian_time_s += times[0].hess_s + times[1].hess_s;
      st.model_time_s += times[0].model_s + times[1].model_s;
      st.newton_time_s += seconds(t0, Clock::now());
    } else {
      ok = condense(mu_, exact) && factorise();
      st.newton_time_s += seconds(t0, Clock::now()) - (st.hessian_time_s - hess0);
    }
    return ok;
  }
  // Look-ahead condensation: condense stage k (claimed by this thread) and publish its flag.
  void condenseClaimed(int k, LookAheadTimes& times) {
    bool okk = !la.failed.load(std::memory_order_relaxed);
    if (okk && la.evaluate) {
      const auto tm = Clock::now();
      okk = prepareStage(k);
      times.model_s += seconds(tm, Clock::now());
    }
    okk = okk && condenseStage(k, la.mu, la.exact, times.hess_s);
    if (!okk) la.failed.store(true, std::memory_order_relaxed);
    ready[k].store(okk ? 1 : 2, std::memory_order_release);
  }
  // The recursion's wait for stage k's condensed system: condenses it here when the helper has
  // not claimed it yet. False when a condensation failed.
  bool stageCondensed(int k, LookAheadTimes& times) {
    if (helper->claimIf(N - k)) {
      condenseClaimed(k, times);
      helper->complete();
    }
    return awaitFlag(ready[k]) == 1;
  }

  // tau_apply > 0 (the real-time iteration): the slack steps are also applied, kept positive by
  // the fraction tau_apply, as each stage's is computed.
  void newtonStep(const Eigen::Ref<const VectorXd>& dx0, double tau_apply = 0.0) {
    const auto t0 = Clock::now();
    forward(dx0, chord_step ? evt : ev, tau_apply);
    st.newton_time_s += seconds(t0, Clock::now());
  }
  // Right-hand sides and affine recursion of a chord step at the current iterate; the last
  // factorisation's evaluation is in evt (solve() swaps ev and evt when it accepts a step).
  void chordSystem(double mu_) {
    const auto t0 = Clock::now();
    for (int k = 0; k <= N; ++k) condenseRhs(k, mu_, evt);
    chordBackward(evt);
    st.newton_time_s += seconds(t0, Clock::now());
  }

  // Backward pass with Ipopt-style inertia correction (increasing delta_w).
  bool factorise() { return backward(0.0) || factoriseRegularised(); }
  // Inertia correction after backward(0) failed.
  bool factoriseRegularised() {
    double delta = delta_w_last == 0.0 ? 1e-4 : std::max(1e-20, delta_w_last / 3.0);
    for (int it = 0; it < 40; ++it) {
      ++nreg;
      if (backward(delta)) {
        delta_w_last = delta;
        return true;
      }
      delta *= delta_w_last == 0.0 ? 100.0 : 8.0;
      if (delta > 1e40) break;
    }
    return false;
  }

  // Forward pass: primal step and new multipliers, given dx0, with the Jacobians of `em` (the
  // factorisation's).
  void forward(const Eigen::Ref<const VectorXd>& dx0) { forward(dx0, ev); }
  void forward(const Eigen::Ref<const VectorXd>& dx0, const std::vector<Eval>& em,
               double tau_apply = 0.0) {
    // With a helper, the slack steps follow the recursion on the helper, stage by stage: their
    // data (G's non-zeros, Sigma, the residuals) come from the condensation, which the helper
    // ran for most stages, so this thread neither waits for them nor pulls them across.
    // The dynamics multiplier lam_k (from the cost-to-go at dx_k) goes with them: the recursion
    // below does not read it, and P_k dx_k is the largest product of a forward stage.
    auto slacks = [this, tau_apply](int k) {
      dynamicsMultiplier(k);
      slackStep(k);
      if (tau_apply > 0.0) applySlackStep(k, tau_apply);
    };
    auto follow = [this, &slacks](int k) {
      awaitFlag(stepped[k]);
      slacks(k);
    };
    if (helper) {
      for (int k = 0; k <= N; ++k) stepped[k].store(0, std::memory_order_relaxed);
      helper->begin(N + 1, follow);
    }
    auto stageStepped = [this, &slacks](int k) {
      if (helper)
        stepped[k].store(1, std::memory_order_release);
      else
        slacks(k);
    };
    wk[0].dx = dx0;
    wk[0].nuv.head(wk[0].mk).setZero();
    for (int k = 0; k < N; ++k) {
      Work& w = wk[k];
      Work& wn = wk[k + 1];
      const int rho = w.rho, nz = nu - rho, nv = w.nv;
      // up = [u1; u2; x; 1] in permuted order
      auto u2 = w.up.segment(rho, nz);
      if (nz > 0) {
        u2.noalias() = w.Kt.topLeftCorner(nx, nz).transpose() * w.dx;
        u2 += w.Kt.row(nx).head(nz).transpose();
      }
      w.up.segment(nu, nx) = w.dx;
      w.up[nv] = 1.0;
      if (rho > 0)
        w.up.head(rho).noalias() =
            w.Wt.topLeftCorner(nv + 1 - rho, rho).transpose() * w.up.tail(nv + 1 - rho);
      for (int i = 0; i < nu; ++i) w.du[w.perm[i]] = w.up[i];
      // multipliers of the stage's constraint rows
      const int m = w.m;
      if (m > 0) {
        w.etat.head(m).setZero();
        if (rho > 0) {
          w.gv.head(rho).noalias() = w.Hp1t.leftCols(rho).transpose() * w.up;
          auto e1 = w.etat.head(rho);
          e1 = -w.gv.head(rho);
          w.E.topLeftCorner(rho, rho).transpose().triangularView<Eigen::Lower>().solveInPlace(e1);
        }
        if (w.mk > 0) w.etat.segment(rho, w.mk) = w.nuv.head(w.mk);
        w.eta.head(m).noalias() = w.L.topLeftCorner(m, m).transpose() * w.etat.head(m);
        w.muN.head(w.nc) = w.eta.head(w.nc);
        wn.nuv.head(w.m_next) = w.eta.segment(w.nc, w.m_next);
      } else {
        wn.nuv.head(w.m_next).setZero();
      }
      stageStepped(k);
      // state propagation
      wn.dx = w.b;
      addBATimes(w, em[k], w.du, w.dx, wn.dx, w.ba_val.data());
    }
    {
      Work& w = wk[N];
      if (w.m > 0) {
        w.etat.head(w.m).setZero();
        w.etat.head(w.mk) = w.nuv.head(w.mk);
        w.eta.head(w.m).noalias() = w.L.topLeftCorner(w.m, w.m).transpose() * w.etat.head(w.m);
        w.muN.head(w.nc) = w.eta.head(w.nc);
      }
    }
    stageStepped(N);
    if (helper) helper->finish();
  }

  // lam_k = P_k dx_k + p_k + Gp_k' nu_k, once the forward pass knows dx_k and nu_k (at stage 0
  // nu_0 is zero: x_0 is fixed).
  void dynamicsMultiplier(int k) {
    Work& w = wk[k];
    if (k == 0) {
      w.lamN = w.p;
      w.lamN.noalias() += w.P * w.dx;
      return;
    }
    costToGoGradient(k - 1, w.dx, w.lamN);
    if (w.mk > 0) w.lamN.noalias() += w.Gp.topRows(w.mk).transpose() * w.nuv.head(w.mk);
  }

  // Stage k's slack and inequality-multiplier steps from its du, dx (the forward pass calls it
  // as soon as they are known).
  void slackStep(int k) {
    Work& w = wk[k];
    const Vars& v = cur[k];
    const int n = ni(k);
    w.dw.head(w.nu) = w.du;
    w.dw.segment(w.nu, nx) = w.dx;
    // ds = -G dw - rg over G's non-zeros at the factorisation
    const double* dw = w.dw.data();
    double* ds = w.ds.data();
    const double* rg = w.rg.data();
    for (int i = 0; i < w.ng; ++i) ds[i] = -rg[i];
    const int nnz = w.growptr[w.ng];
    for (int t = 0; t < nnz; ++t) ds[w.gcr[t]] -= w.gcv[t] * dw[w.gcc[t]];
    for (int j = 0; j < w.nb; ++j) ds[w.ng + j] = -w.bsgn[j] * dw[w.bidx[j]] - rg[w.ng + j];
    // (two branch-free loops, which vectorise: the divisions set their cost)
    const double *s = v.s.data(), *z = v.z.data(), *sig = w.sig.data();
    double* dz = w.dz.data();
    if (chord_step) {
      // the complementarity row linearised at the factorisation point (s_f, z_f):
      // z_f ds + s_f dz = mu - s z
      const double* sf = w.sfact.data();
      for (int i = 0; i < n; ++i) dz[i] = (mu - s[i] * z[i]) / sf[i] - sig[i] * ds[i];
    } else {
      for (int i = 0; i < n; ++i) dz[i] = mu / s[i] - z[i] - sig[i] * ds[i];
    }
  }

  // The real-time iteration's update of stage k's slacks and inequality multipliers: the full
  // step, kept positive by the fraction tau.
  void applySlackStep(int k, double tau) {
    const Work& w = wk[k];
    Vars& v = cur[k];
    for (int i = 0; i < ni(k); ++i) {
      v.s[i] = std::max(v.s[i] + w.ds[i], (1.0 - tau) * v.s[i]);
      v.z[i] = std::max(v.z[i] + w.dz[i], (1.0 - tau) * v.z[i]);
    }
  }

  // Linear inconsistency of the step (constraint rows the recursion could not satisfy).
  double inconsistency() const {
    double r = 0.0;
    for (int k = 0; k <= N; ++k) r = std::max(r, wk[k].inconsistency);
    const Work& w = wk[0];
    for (int i = 0; i < w.mk; ++i) r = std::max(r, std::abs(w.Gp.row(i).dot(w.dx) + w.gp[i]));
    return r;
  }

  // Mean and smallest s_i z_i over all inequality rows of the current iterate; false if none.
  bool complementarity(double& avg, double& mn) const {
    double sum = 0.0;
    int n = 0;
    mn = kInf;
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < ni(k); ++i) {
        const double c = cur[k].s[i] * cur[k].z[i];
        sum += c;
        mn = std::min(mn, c);
        ++n;
      }
    avg = n > 0 ? sum / n : 0.0;
    return n > 0;
  }

  void fractionToBoundary(double tau, double& ap, double& ad) const {
    ap = 1.0;
    ad = 1.0;
    for (int k = 0; k <= N; ++k) {
      const Work& w = wk[k];
      const Vars& v = cur[k];
      for (int i = 0; i < ni(k); ++i) {
        if (w.ds[i] < 0.0) ap = std::min(ap, -tau * v.s[i] / w.ds[i]);
        if (w.dz[i] < 0.0) ad = std::min(ad, -tau * v.z[i] / w.dz[i]);
      }
    }
  }

  void makeTrial(double a) {
    for (int k = 0; k <= N; ++k) {
      const Work& w = wk[k];
      trial[k].x = cur[k].x + a * w.dx;
      if (w.nu > 0) trial[k].u = cur[k].u + a * w.du;
      const int n = ni(k);
      trial[k].s.head(n) = cur[k].s.head(n) + a * w.ds.head(n);
    }
  }

  void acceptTrial(double a, double ad, double mu_) {
    for (int k = 0; k <= N; ++k) {
      Work& w = wk[k];
      Vars& v = cur[k];
      v.x.swap(trial[k].x);
      v.u.swap(trial[k].u);
      v.s.swap(trial[k].s);
      v.lam += a * (w.lamN - v.lam);
      if (w.nc > 0) v.mu.head(w.nc) += a * (w.muN.head(w.nc) - v.mu.head(w.nc));
      const int n = ni(k);
      for (int i = 0; i < n; ++i) {
        double zi = v.z[i] + ad * w.dz[i];
        const double kap = 1e10;
        zi = std::min(std::max(zi, mu_ / (kap * v.s[i])), kap * mu_ / v.s[i]);
        v.z[i] = zi;
      }
    }
  }

  double gradPhiDir(double mu_) const {
    double d = 0.0;
    for (int k = 0; k <= N; ++k) {
      const Work& w = wk[k];
      const Eval& e = ev[k];
      if (w.nu > 0) d += e.gradf.head(w.nu).dot(w.du);
      d += e.gradf.tail(nx).dot(w.dx);
      for (int i = 0; i < ni(k); ++i) d -= mu_ * w.ds[i] / cur[k].s[i];
    }
    return d;
  }

  void copyVars(std::vector<Vars>& dst, const std::vector<Vars>& src) {
    for (int k = 0; k <= N; ++k) {
      dst[k].x = src[k].x;
      dst[k].u = src[k].u;
      dst[k].lam = src[k].lam;
      dst[k].mu = src[k].mu;
      dst[k].s = src[k].s;
      dst[k].z = src[k].z;
    }
  }

  void coldStart() {
    curv_shifted = false;  // the stored curvature belongs to another point
    for (int k = 0; k <= N; ++k) {
      cur[k].x = prob.x0;
      if (k < N) cur[k].u = prob.cost[k].u_ref;
      cur[k].lam.setZero();
      cur[k].mu.setZero();
    }
    // keep inputs inside their bounds
    for (int k = 0; k < N; ++k) cur[k].u = cur[k].u.cwiseMax(prob.u_lb[k]).cwiseMin(prob.u_ub[k]);
  }

  // Slack of inequality row i of stage k from its value; z from mu/s (cold, or a row shift()
  // marked cold) or kept (warm).
  void initSlack(int k, int i, bool warm, double mu_) {
    Work& w = wk[k];
    Vars& v = cur[k];
    warm = warm && !w.cold[i];
    w.cold[i] = 0;
    const double push = warm ? opt.slack_push_warm : opt.slack_push;
    const double gi = ineqValue(v, ev[k], k, i);
    v.s[i] = std::max(-gi, push * std::max(1.0, std::abs(gi)));
    if (!warm || !have_duals || !(v.z[i] > 0.0))
      v.z[i] = std::min(1e3, mu_ / v.s[i]);
    else
      v.z[i] = std::max(v.z[i], 1e-2 * mu_ / v.s[i]);
  }
  void initSlacks(bool warm, double mu_) {
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < ni(k); ++i) initSlack(k, i, warm, mu_);
  }

  void writeSolution() {
    for (int k = 0; k <= N; ++k) {
      const Work& w = wk[k];
      const Vars& v = cur[k];
      sol.x[k] = v.x;
      sol.lam[k] = v.lam;
      sol.mu[k].setZero();
      sol.mu[k].head(w.nc) = v.mu.head(w.nc);
      sol.z[k].setZero();
      sol.z[k].head(w.ng) = v.z.head(w.ng);
      sol.z_x_lb[k].setZero();
      sol.z_x_ub[k].setZero();
      if (k < N) {
        sol.u[k] = v.u;
        sol.z_u_lb[k].setZero();
        sol.z_u_ub[k].setZero();
      }
      for (int j = 0; j < w.nb; ++j) {
        const int idx = w.bidx[j];
        const double zj = v.z[w.ng + j];
        if (idx < w.nu)
          (w.bsgn[j] > 0 ? sol.z_u_ub[k] : sol.z_u_lb[k])[idx] = zj;
        else
          (w.bsgn[j] > 0 ? sol.z_x_ub[k] : sol.z_x_lb[k])[idx - w.nu] = zj;
      }
    }
  }

  bool filterAcceptable(double theta, double phi) const {
    for (int i = 0; i < nfilter; ++i)
      if (theta >= filter[i].first && phi >= filter[i].second) return false;
    return true;
  }
  void filterAdd(double theta, double phi) {
    if (nfilter < static_cast<int>(filter.size())) {
      filter[nfilter++] = {theta, phi};
    } else {
      // overwrite the entry with the largest theta (least useful)
      int j = 0;
      for (int i = 1; i < nfilter; ++i)
        if (filter[i].first > filter[j].first) j = i;
      filter[j] = {theta, phi};
    }
  }

  SolverStatus invalid() {
    status = SolverStatus::InvalidInput;
    st = SolverStats{};
    return status;
  }

  SolverStatus finish(SolverStatus s, Clock::time_point t0, double best_err, double err) {
    chord_step = false;
    if (s != SolverStatus::Solved && best_err < err) {
      copyVars(cur, best);
    }
    writeSolution();
    have_guess = true;
    have_duals = true;
    status = s;
    st.solve_time_s = seconds(t0, Clock::now());
    st.barrier = mu;
    st.regularisations = nreg;
    st.curvature_evaluations = curvature_evaluations.load(std::memory_order_relaxed);
    return s;
  }

  // The Newton system of the last recursion and its step (debug hooks; allocates): the
  // Jacobians from `ej` (the factorisation's), the residuals from ev.
  void dump(const VectorXd& dx0, const std::vector<Eval>& ej, NewtonSystemDump& out) const {
    out = NewtonSystemDump{};
    out.dx0 = dx0;
    for (int k = 0; k <= N; ++k) {
      const auto& w = wk[k];
      const auto& e = ej[k];
      out.H.push_back(Eigen::MatrixXd(w.H.selfadjointView<Eigen::Lower>()));
      out.h.push_back(w.h);
      if (k < N) {
        out.A.push_back(e.BA.rightCols(nx));
        out.B.push_back(e.BA.leftCols(w.nu));
        out.b.push_back(w.b);
      }
      out.Cx.push_back(e.C.topRows(w.nc).rightCols(nx));
      out.Cu.push_back(e.C.topRows(w.nc).leftCols(w.nu));
      out.c.push_back(ev[k].c.head(w.nc));
      out.dx.push_back(w.dx);
      out.du.push_back(w.du);
      out.lam.push_back(w.lamN);
      out.mu.push_back(w.muN.head(w.nc));
    }
  }

  // -------------------------------------------------------------------------------------
  SolverStatus solve() {
    const auto t0 = Clock::now();
    if (helper) helper->wake();  // waking takes tens of microseconds: start it now
    st = SolverStats{};
    nreg = 0;
    curvature_evaluations.store(0, std::memory_order_relaxed);
    prepared = false;
    if (!checkAndSetup()) return invalid();
    const bool warm = have_guess;
    for (int k = 0; k <= N; ++k)
      if (!cur[k].x.allFinite() || !cur[k].u.allFinite()) {
        coldStart();
        break;
      }
    if (!warm) coldStart();
    mu = warm ? opt.mu_init_warm : opt.mu_init;
    if (!evaluate(cur, ev, true)) {
      // a warm start may have left the model's domain: retry cold
      coldStart();
      if (!evaluate(cur, ev, true)) {
        status = SolverStatus::NumericalFailure;
        writeSolution();
        st.solve_time_s = seconds(t0, Clock::now());
        return status;
      }
    }
    initSlacks(warm, mu);
    // the first Newton step of a shifted warm start reuses the last solve's curvature (a cold
    // start, here or on the way, has cleared curv_shifted)
    bool reuse_curv = warm && curv_shifted && opt.reuse_shifted_curvature && opt.exact_hessian;
    curv_shifted = false;
    double avg_compl, min_compl;
    if (warm && have_duals && opt.warm_barrier_from_complementarity &&
        complementarity(avg_compl, min_compl)) {
      // a warm start near a solution has s z ~ the last barrier: start there, not at
      // mu_init_warm, or the first iterations only re-centre and come back
      mu = std::min(mu, std::max({opt.mu_min, opt.tol / 10.0, avg_compl}));
    }
    nfilter = 0;
    double theta, phi, cost;
    meritValues(cur, ev, mu, theta, phi, cost);
    const double theta_max = 1e4 * std::max(1.0, theta);
    const double theta_min = 1e-4 * std::max(1.0, theta);
    double best_err = kInf, err = kInf;
    int ls_fail = 0, incons_count = 0;
    bool adaptive = opt.barrier == RiccatiIpmOptions::Barrier::Adaptive;
    bool factor_fresh = false;  // the last step was a full Newton step (a chord step may follow)
    chord_step = false;
    for (int iter = 0;; ++iter) {
      double primal, dual, c0, cmu, sd, sc, viol;
      residuals(mu, primal, dual, c0, cmu, sd, sc, viol);
      st.iterations = iter;
      st.primal_residual = std::max(primal, 0.0);
      st.dual_residual = dual;
      st.complementarity = c0;
      st.objective = cost;
      err = std::max({primal, dual / sd, c0 / sc});
      if (!std::isfinite(err)) return finish(SolverStatus::NumericalFailure, t0, best_err, kInf);
      if (err < best_err) {
        best_err = err;
        copyVars(best, cur);
      }
      if (err <= opt.tol) return finish(SolverStatus::Solved, t0, best_err, err);
      // barrier update: adaptive (LOQO centrality rule) until a line search fails, then monotone
      if (adaptive) {
        double avg, mn;
        if (complementarity(avg, mn)) {
          const double xi = std::max(mn / avg, 1e-12);
          const double sigma = 0.1 * std::pow(std::min(0.05 * (1.0 - xi) / xi, 2.0), 3);
          // safeguard: keep the barrier above a fraction of the infeasibility
          const double floor_mu = std::max({opt.mu_min, opt.tol / 10.0, 1e-2 * primal});
          const double mu_new = std::min(std::max(sigma * avg, floor_mu), 1e5);
          if (mu_new != mu) nfilter = 0;
          mu = mu_new;
        }
      }
      while (!adaptive && mu > opt.mu_min &&
             std::max({primal, dual / sd, cmu / sc}) <= opt.kappa_eps * mu) {
        const double mu_new = std::max(std::max(opt.mu_min, opt.tol / 10.0),
                                       std::min(opt.kappa_mu * mu, std::pow(mu, opt.theta_mu)));
        if (mu_new >= mu) break;
        mu = mu_new;
        nfilter = 0;
        cmu = 0.0;
        for (int k = 0; k <= N; ++k)
          for (int i = 0; i < ni(k); ++i)
            cmu = std::max(cmu, std::abs(cur[k].s[i] * cur[k].z[i] - mu));
      }
      if (iter >= opt.max_iterations) return finish(SolverStatus::MaxIterations, t0, best_err, err);
      if (seconds(t0, Clock::now()) > opt.time_limit_s)
        return finish(SolverStatus::TimeLimit, t0, best_err, err);
      // Newton step, or a chord step on the last factorisation
      chord_step = factor_fresh && err <= opt.chord_tol_factor * opt.tol;
      if (chord_step) {
        chordSystem(mu);
        ++st.chord_steps;
      } else {
        curv_reuse_active = reuse_curv;
        reuse_curv = false;
        const bool ok = newtonSystem(mu, opt.exact_hessian);
        curv_reuse_active = false;
        if (!ok) return finish(SolverStatus::NumericalFailure, t0, best_err, err);
      }
      factor_fresh = !chord_step;
      wk[0].tx = prob.x0 - cur[0].x;
      newtonStep(wk[0].tx);
      const double inc = inconsistency();
      incons_count = inc > std::max(1e-6, 10 * opt.tol) ? incons_count + 1 : 0;
      if (incons_count >= 8) return finish(SolverStatus::LocalInfeasibility, t0, best_err, err);
      const double tau = std::max(opt.tau_min, 1.0 - mu);
      double amax, az;
      fractionToBoundary(tau, amax, az);
      meritValues(cur, ev, mu, theta, phi, cost);
      const double dphi = gradPhiDir(mu);
      // filter line search
      bool accepted = false;
      double a = amax;
      const double gamma_theta = 1e-5, gamma_phi = 1e-8, eta_phi = 1e-8, s_theta = 1.1, s_phi = 2.3,
                   delta_sw = 1.0;
      double a_min = 1e-10;
      if (dphi < 0.0)
        a_min = std::max(
            1e-12, 0.05 * std::min({gamma_theta, gamma_phi * theta / (-dphi),
                                    delta_sw * std::pow(theta, s_theta) / std::pow(-dphi, s_phi)}));
      else
        a_min = std::max(1e-12, 0.05 * gamma_theta);
      bool first = true, trial_has_jac = false, last_finite = false;
      double th_t = 0, ph_t = 0, c_t = 0;
      for (int ls = 0; ls < 60; ++ls) {
        makeTrial(a);
        trial_has_jac = first;
        const bool ok = evaluate(trial, evt, first);
        first = false;
        if (ok) {
          meritValues(trial, evt, mu, th_t, ph_t, c_t);
          last_finite = std::isfinite(th_t) && std::isfinite(ph_t);
        } else {
          last_finite = false;
        }
        if (last_finite && th_t <= theta_max) {
          if (filterAcceptable(th_t, ph_t)) {
            const bool switching =
                dphi < 0.0 && a * std::pow(-dphi, s_phi) > delta_sw * std::pow(theta, s_theta);
            if (switching && theta <= theta_min) {
              if (ph_t <= phi + eta_phi * a * dphi) {
                accepted = true;
                break;
              }
            } else if (th_t <= (1.0 - gamma_theta) * theta || ph_t <= phi - gamma_phi * theta) {
              filterAdd((1.0 - gamma_theta) * theta, phi - gamma_phi * theta);
              accepted = true;
              break;
            }
          }
        }
        if (chord_step) break;  // a chord step is taken whole or not at all
        a *= 0.5;
        if (a < a_min) break;
      }
      if (!accepted && chord_step) {
        --st.chord_steps;
        chord_step = false;
        continue;  // a full Newton step from the same iterate
      }
      if (!accepted && adaptive) {
        // fall back to the monotone strategy (Ipopt does the same) and retry from here
        adaptive = false;
        mu = std::max(mu, 0.1 * std::max(primal, c0));
        nfilter = 0;
        factor_fresh = false;  // evt holds line-search trials, not the factorisation's point
        continue;
      }
      if (!accepted) {
        ++ls_fail;
        if (ls_fail >= opt.max_line_search_failures)
          return finish(theta > std::sqrt(opt.tol) ? SolverStatus::LocalInfeasibility
                                                   : SolverStatus::NumericalFailure,
                        t0, best_err, err);
        // recovery: take the full fraction-to-boundary step and forget the filter
        nfilter = 0;
        a = amax;
        makeTrial(a);
        trial_has_jac = true;
        if (!evaluate(trial, evt, true))
          return finish(SolverStatus::NumericalFailure, t0, best_err, err);
        meritValues(trial, evt, mu, th_t, ph_t, c_t);
      } else {
        ls_fail = 0;
      }
      if (!trial_has_jac) {
        if (!evaluate(trial, evt, true))
          return finish(SolverStatus::NumericalFailure, t0, best_err, err);
      }
      if (opt.print_level > 0)
        std::printf(
            "%3d mu %.1e th %.3e phi %.6e pr %.2e du %.2e co %.2e a %.2e az %.2e amax %.2e acc %d "
            "dphi %.2e reg %d chord %d\n",
            iter, mu, theta, phi, primal, dual, c0, a, az, amax, accepted ? 1 : 0, dphi, nreg,
            chord_step ? 1 : 0);
      acceptTrial(a, az, mu);
      std::swap(ev, evt);
      cost = c_t;
      theta = th_t;
    }
  }

  // -------------------------------------------------------------------------------------
  SolverStatus prepare() {
    const auto t0 = Clock::now();
    chord_step = false;
    if (helper) helper->wake();
    prepared = false;
    st = SolverStats{};
    curv_shifted = false;  // the real-time iteration evaluates its own curvature (if any)
    curvature_evaluations.store(0, std::memory_order_relaxed);
    if (!checkAndSetup()) return invalid();
    if (!have_guess) {
      coldStart();
    }
    mu = opt.mu_rti;
    rti_cold = !have_guess;
    have_guess = true;
    bool ok;
    if (helper) {
      // the helper evaluates and condenses stages N, N-1, ... right ahead of the recursion
      ok = newtonSystem(mu, opt.rti_exact_hessian, true);
    } else {
      const auto tm = Clock::now();
      ok = true;
      for (int k = 0; k <= N && ok; ++k) ok = prepareStage(k);
      st.model_time_s += seconds(tm, Clock::now());
      ok = ok && newtonSystem(mu, opt.rti_exact_hessian);
    }
    if (!ok) {
      if (rti_cold) have_guess = false;
      status = SolverStatus::NumericalFailure;
      return status;
    }
    prepared = true;
    status = SolverStatus::Solved;
    st.curvature_evaluations = curvature_evaluations.load(std::memory_order_relaxed);
    st.solve_time_s = seconds(t0, Clock::now());
    return status;
  }

  // RTI, stage k of prepare(): evaluation with Jacobians at the guess and slacks made valid
  // (initialised from the constraint values after a cold start or for new rows, kept positive
  // otherwise). Stage-local, so it can run on the helper.
  bool prepareStage(int k) {
    if (!evaluateStage(cur, ev, true, k)) return false;
    Vars& v = cur[k];
    for (int i = 0; i < ni(k); ++i) {
      if (rti_cold || wk[k].cold[i]) {
        initSlack(k, i, false, mu);
        continue;
      }
      if (!(v.s[i] > 0.0)) v.s[i] = opt.slack_push_warm;
      if (!(v.z[i] > 0.0)) v.z[i] = mu / v.s[i];
    }
    return true;
  }

  SolverStatus feedback(const Eigen::Ref<const VectorXd>& x0) {
    const auto t0 = Clock::now();
    if (x0.size() != nx || !x0.allFinite()) return invalid();
    if (!prepared) {
      status = SolverStatus::NumericalFailure;
      return status;
    }
    prob.x0 = x0;
    wk[0].tx = x0 - cur[0].x;
    st.model_time_s = st.hessian_time_s = st.newton_time_s = 0.0;  // this call's only
    // Full Newton step on x, u and the equality multipliers (so that u_0 is the step's
    // feedback law at x0); slacks and inequality multipliers are kept positive componentwise,
    // by the forward pass.
    newtonStep(wk[0].tx, std::max(opt.tau_min, 1.0 - mu));
    for (int k = 0; k <= N; ++k) {
      Work& w = wk[k];
      Vars& v = cur[k];
      v.x += w.dx;
      if (w.nu > 0) v.u += w.du;
      v.lam = w.lamN;
      if (w.nc > 0) v.mu.head(w.nc) = w.muN.head(w.nc);
    }
    prepared = false;
    writeSolution();
    st.iterations = 1;
    st.barrier = mu;
    st.solve_time_s = seconds(t0, Clock::now());
    status = SolverStatus::Solved;
    return status;
  }

  // x_k <- x_{k+1}, u_k <- u_{k+1}, lam_k <- lam_{k+1} (the last stage's repeated). Equality
  // multipliers, slacks and inequality multipliers move from k+1 to k only where stage k+1 has
  // the same row (same equality / general inequality count; the same bound), using the sizes of
  // the last solve; the other rows, and all of stage N-1 (the terminal stage's constraints are
  // unrelated), are re-initialised as in a cold start by the next solve()/prepare().
  // Stage k + 1's curvature becomes stage k's (k < N - 1), as shift() moves the iterate.
  void shiftCurvature() {
    for (int k = 0; k + 1 < N; ++k) {
      std::swap(wk[k].Hcurv, wk[k + 1].Hcurv);
      std::swap(wk[k].curv_valid, wk[k + 1].curv_valid);
    }
    wk[N - 1].curv_valid = false;
    curv_shifted = true;
  }
  void shift() {
    shiftCurvature();
    for (int k = 0; k < N; ++k) {
      Vars& a = cur[k];
      const Vars& b = cur[k + 1];
      Work& wa = wk[k];
      const Work& wb = wk[k + 1];
      a.x = b.x;
      a.lam = b.lam;
      a.mu.setZero();  // as coldStart()
      std::fill(wa.cold.begin(), wa.cold.end(), 1);
      if (k + 1 == N) continue;
      a.u = b.u;
      if (wa.nc == wb.nc) a.mu.head(wa.nc) = b.mu.head(wb.nc);
      if (wa.ng == wb.ng) {
        a.s.head(wa.ng) = b.s.head(wb.ng);
        a.z.head(wa.ng) = b.z.head(wb.ng);
        std::copy(wb.cold.begin(), wb.cold.begin() + wb.ng, wa.cold.begin());
      }
      // bound rows are sorted by (index, lower before upper) at every stage: merge
      auto key = [](const Work& w, int j) { return 2 * w.bidx[j] + (w.bsgn[j] > 0 ? 1 : 0); };
      for (int ja = 0, jb = 0; ja < wa.nb; ++ja) {
        while (jb < wb.nb && key(wb, jb) < key(wa, ja)) ++jb;
        if (jb == wb.nb) break;
        if (key(wb, jb) != key(wa, ja)) continue;
        a.s[wa.ng + ja] = b.s[wb.ng + jb];
        a.z[wa.ng + ja] = b.z[wb.ng + jb];
        wa.cold[wa.ng + ja] = wb.cold[wb.ng + jb];
      }
    }
    prepared = false;
  }

  void setInitialGuess(const OcpSolution& g) {
    curv_shifted = false;  // unless shiftCurvature() follows
    if (static_cast<int>(g.x.size()) != N + 1 || static_cast<int>(g.u.size()) != N) return;
    for (int k = 0; k <= N; ++k)
      if (g.x[k].size() != nx || !g.x[k].allFinite()) return;
    for (int k = 0; k < N; ++k)
      if (g.u[k].size() != nu || !g.u[k].allFinite()) return;
    for (int k = 0; k <= N; ++k) {
      cur[k].x = g.x[k];
      if (k < N) cur[k].u = g.u[k];
    }
    have_guess = true;
    have_duals = false;
    bool duals = static_cast<int>(g.lam.size()) == N + 1 &&
                 static_cast<int>(g.mu.size()) == N + 1 && static_cast<int>(g.z.size()) == N + 1;
    if (duals) {
      setup(false);
      for (int k = 0; k <= N && duals; ++k)
        duals = g.lam[k].size() == nx && g.mu[k].size() == cur[k].mu.size() &&
                g.z[k].size() == wk[k].ng_max;
      if (duals) {
        for (int k = 0; k <= N; ++k) {
          Work& w = wk[k];
          cur[k].lam = g.lam[k];
          cur[k].mu = g.mu[k];
          cur[k].z.head(w.ng) = g.z[k].head(w.ng);
          for (int j = 0; j < w.nb; ++j) {
            const int idx = w.bidx[j];
            const bool up = w.bsgn[j] > 0;
            double zj = 0.0;
            if (idx < w.nu && static_cast<int>(g.z_u_lb.size()) == N)
              zj = (up ? g.z_u_ub[k] : g.z_u_lb[k])[idx];
            else if (idx >= w.nu && static_cast<int>(g.z_x_lb.size()) == N + 1)
              zj = (up ? g.z_x_ub[k] : g.z_x_lb[k])[idx - w.nu];
            cur[k].z[w.ng + j] = zj;
          }
        }
        for (int k = 0; k <= N; ++k) std::fill(wk[k].cold.begin(), wk[k].cold.end(), 0);
        have_duals = true;
      }
    }
  }
};

// -----------------------------------------------------------------------------------------
RiccatiIpmSolver::RiccatiIpmSolver(OcpProblem& problem, const Options& options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
RiccatiIpmSolver::~RiccatiIpmSolver() = default;

SolverStatus RiccatiIpmSolver::solve() { return impl_->solve(); }
void RiccatiIpmSolver::reset() {
  impl_->have_guess = false;
  impl_->have_duals = false;
  impl_->prepared = false;
}
void RiccatiIpmSolver::setInitialGuess(const OcpSolution& guess) { impl_->setInitialGuess(guess); }
void RiccatiIpmSolver::shift() { impl_->shift(); }
void RiccatiIpmSolver::shiftCurvature() { impl_->shiftCurvature(); }
const OcpSolution& RiccatiIpmSolver::solution() const { return impl_->sol; }
const SolverStats& RiccatiIpmSolver::stats() const { return impl_->st; }
SolverStatus RiccatiIpmSolver::status() const { return impl_->status; }
OcpProblem& RiccatiIpmSolver::problem() { return impl_->prob; }
RiccatiIpmSolver::Options& RiccatiIpmSolver::options() { return impl_->opt; }
SolverStatus RiccatiIpmSolver::prepare() { return impl_->prepare(); }
SolverStatus RiccatiIpmSolver::feedback(const Eigen::Ref<const Eigen::VectorXd>& x0) {
  return impl_->feedback(x0);
}

bool RiccatiIpmSolver::debugNewtonStep(double mu, NewtonSystemDump& out,
                                       bool eliminate_in_condensation) {
  Impl& I = *impl_;
  if (!I.checkAndSetup()) return false;
  if (!I.have_guess) I.coldStart();
  if (!I.evaluate(I.cur, I.ev, true)) return false;
  if (!I.have_guess) {
    I.initSlacks(false, mu);
    I.have_guess = true;
  }
  I.mu = mu;
  I.elim_in_condensation = eliminate_in_condensation;
  const bool ok = I.condense(mu, I.opt.exact_hessian) && I.backward(0.0);
  I.elim_in_condensation = false;
  if (!ok) return false;
  const Eigen::VectorXd dx0 = I.prob.x0 - I.cur[0].x;
  I.forward(dx0);
  I.dump(dx0, I.ev, out);
  return true;
}

bool RiccatiIpmSolver::debugChordStep(double mu, NewtonSystemDump& out) {
  Impl& I = *impl_;
  if (!I.have_guess || !I.checkAndSetup()) return false;
  I.evt = I.ev;  // the factorisation's evaluation
  if (!I.evaluate(I.cur, I.ev, true)) return false;
  I.mu = mu;
  double primal, dual, c0, cmu, sd, sc, viol;
  I.residuals(mu, primal, dual, c0, cmu, sd, sc, viol);
  I.chordSystem(mu);
  const Eigen::VectorXd dx0 = I.prob.x0 - I.cur[0].x;
  I.chord_step = true;
  I.forward(dx0, I.evt);
  I.chord_step = false;
  I.dump(dx0, I.evt, out);
  return true;
}

// -----------------------------------------------------------------------------------------
const char* toString(SolverStatus s) {
  switch (s) {
    case SolverStatus::Solved:
      return "solved";
    case SolverStatus::MaxIterations:
      return "max iterations";
    case SolverStatus::TimeLimit:
      return "time limit";
    case SolverStatus::LocalInfeasibility:
      return "local infeasibility";
    case SolverStatus::NumericalFailure:
      return "numerical failure";
    case SolverStatus::InvalidInput:
      return "invalid input";
  }
  return "?";
}

}  // namespace pedi::ocp
