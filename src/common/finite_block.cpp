#include "common/finite_block.hpp"

#include <cstdint>
#include <cstring>

#include "common/target_clones.hpp"

namespace pedi {

PEDI_HOT_CLONES bool allFiniteBlock(const double* a, Eigen::Index rows, Eigen::Index cols,
                                    Eigen::Index ld) {
  if (ld == rows) rows *= cols, cols = 1;                          // contiguous: one long loop
  constexpr std::uint64_t kExponent = std::uint64_t{0x7ff} << 52;  // all ones: inf or NaN
  std::uint64_t nonfinite = 0;
  for (Eigen::Index j = 0; j < cols; ++j) {
    const double* c = a + j * ld;
    for (Eigen::Index i = 0; i < rows; ++i) {
      std::uint64_t b;
      std::memcpy(&b, c + i, sizeof b);
      nonfinite += (b & kExponent) == kExponent;
    }
  }
  return nonfinite == 0;
}

}  // namespace pedi
