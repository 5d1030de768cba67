// The recursion's small dense kernels (see kernels.hpp).
#include "solvers/riccati/kernels.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "common/target_clones.hpp"

namespace pedi::ocp::riccati {

namespace {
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
}  // namespace

// The first pass reads y0 instead of y, which saves a separate copy or fill of y (nullptr: a
// block of zeros). The x86-64-v3 clone gave -15 % backward-recursion cycles on an AVX-512 Xeon
// in a default build.
constexpr int kZerosLength = 128;
alignas(64) constexpr double kZeros[kZerosLength] = {};
PEDI_HOT_CLONES void multiAxpyFrom(int n, int m, const double* a, const double* const* x,
                                   const double* y0, double* y, int off) {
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
#undef PEDI_SHUFFLE4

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

}  // namespace pedi::ocp::riccati
