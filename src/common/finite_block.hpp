#pragma once
// Finiteness of a block of a column-major matrix in one branch-free pass. Internal to the
// library.
#include <Eigen/Core>

namespace pedi {

/// True when every entry of the rows x cols block at `a` (column stride ld >= rows) is finite.
/// The exponent bits are compared as integers, which the x86-64-v3 clone vectorises: Eigen's
/// allFinite() is a scalar loop, and its sum() of a block with an outer stride is too.
bool allFiniteBlock(const double* a, Eigen::Index rows, Eigen::Index cols, Eigen::Index ld);

/// The same for the top `rows` rows of an Eigen matrix.
template <class M>
bool allFiniteTopRows(const M& m, Eigen::Index rows) {
  return allFiniteBlock(m.data(), rows, m.cols(), m.outerStride());
}
/// Every entry of a matrix or vector (contiguous storage).
template <class M>
bool allFiniteEntries(const M& m) {
  return allFiniteBlock(m.data(), m.size(), 1, m.size());
}

}  // namespace pedi
