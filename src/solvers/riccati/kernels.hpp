#pragma once
// The Riccati IPM's small dense kernels: multi-axpys and transposes at the recursion's sizes
// (5-45), the products with [B A] over its structural non-zeros, the slacks' log sum. Finite
// checks are in common/finite_block.hpp. Internal to the solver.
#include <Eigen/Core>
#include <cmath>

#include "solvers/riccati/workspace.hpp"

// internal to the library: no exported symbols, direct calls between its files
#pragma GCC visibility push(hidden)

namespace pedi::ocp::riccati {

/// y[0, n) = y0[0, n) + sum_{t < m} a[t] x[t][off, off + n). Raw loops on purpose: at these
/// lengths the per-expression overhead of an Eigen block operation costs more than the
/// arithmetic (and a packed GEMM with an inner dimension of 6-14 is worse still). Up to eight
/// terms per pass over y: y is loaded and stored once per pass, which keeps these short column
/// updates arithmetic-bound. y0 may be y (in place, multiAxpy()) or nullptr (y = the sum).
/// `off` walks down the columns x[t] without rebuilding the pointer list. Has an x86-64-v3
/// clone (common/target_clones.hpp).
void multiAxpyFrom(int n, int m, const double* a, const double* const* x, const double* y0,
                   double* y, int off = 0);
/// y[0, n) += sum_{t < m} a[t] x[t][off, off + n).
inline void multiAxpy(int n, int m, const double* a, const double* const* x, double* y,
                      int off = 0) {
  multiAxpyFrom(n, m, a, x, y, y, off);
}
/// dst(j, i) = src(i, j) for i < rows, j < cols (both column-major, leading dimensions lds,
/// ldd), in 4 x 4 blocks of register shuffles.
void transposeInto(int rows, int cols, const double* src, int lds, double* dst, int ldd);
/// The strictly upper triangle of the n x n column-major a from its lower triangle.
void copyLowerToUpper(int n, double* a, int lda);

/// sum_i log s[i] with one log per eight slacks (the log of their product; eight logs when the
/// product leaves [1e-300, 1e300] or is NaN): the logs were most of a merit evaluation's cost.
inline double sumLog(const double* s, int n) {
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

/// Calls f(value) with value(t) = the t-th structural non-zero of e's [B A]: read from `val`
/// (the non-zeros already gathered, as condenseStage() leaves them in w.ba_values for the
/// factorisation's e) or, without it, from e.dyn_jac.
template <class F>
void withBaValues(const StageWork& w, const StageEval& e, const double* val, F f) {
  if (val) {
    f([val](int t) { return val[t]; });
  } else {
    const int* lin = w.ba_offset.data();
    const double* ba = e.dyn_jac.data();
    f([lin, ba](int t) { return ba[lin[t]]; });
  }
}

/// y += [B A]' v (nv), over [B A]'s structural non-zeros when sparse (`val`: withBaValues()).
inline void addBAtransposeTimes(const StageWork& w, const StageEval& e, const VectorXd& v,
                                VectorXd& y, const double* val = nullptr) {
  if (!w.sparse_ba) {
    y.noalias() += e.dyn_jac.transpose() * v;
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

/// y += B du + A dx (nx), the same way (a stage k < N).
inline void addBATimes(const StageWork& w, const StageEval& e, const VectorXd& du,
                       const VectorXd& dx, VectorXd& y, const double* val = nullptr) {
  const int nu = w.nu, nx = w.nv - w.nu;
  if (!w.sparse_ba) {
    y.noalias() += e.dyn_jac.leftCols(nu) * du;
    y.noalias() += e.dyn_jac.rightCols(nx) * dx;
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

}  // namespace pedi::ocp::riccati

#pragma GCC visibility pop
