#pragma once
// Latencies in fixed bins (allocated once), for percentiles on the control path without
// allocating. Values beyond the range fall in the last bin; the maximum is kept exactly.
#include <cstdint>
#include <vector>

namespace pedi::runtime {

class LatencyHistogram {
 public:
  /// Bins of bin_us up to max_us. Throws std::invalid_argument unless 0 < bin_us < max_us.
  explicit LatencyHistogram(double max_us = 20000.0, double bin_us = 1.0);
  void add(double us) noexcept;
  void clear() noexcept;

  long count() const { return count_; }
  double meanUs() const { return count_ ? sum_us_ / count_ : 0.0; }
  double maxUs() const { return max_us_seen_; }
  /// The upper edge of the bin holding the p-th percentile (p in [0, 100]): within one bin of
  /// the exact sample percentile; maxUs() for the samples beyond the range. 0 when empty.
  double percentileUs(double p) const;

 private:
  double bin_us_, max_us_;
  std::vector<std::int64_t> bins_;
  long count_ = 0;
  double sum_us_ = 0.0, max_us_seen_ = 0.0;
};

}  // namespace pedi::runtime
