#include "pedi/runtime/latency_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pedi::runtime {

LatencyHistogram::LatencyHistogram(double max_us, double bin_us)
    : bin_us_(bin_us), max_us_(max_us) {
  if (!(bin_us > 0.0) || !(max_us > bin_us) || !std::isfinite(max_us))
    throw std::invalid_argument("LatencyHistogram: need 0 < bin_us < max_us");
  bins_.assign(static_cast<std::size_t>(std::ceil(max_us / bin_us)) + 1, 0);
}

void LatencyHistogram::add(double us) noexcept {
  if (!std::isfinite(us)) us = max_us_;
  us = std::max(0.0, us);
  const auto last = static_cast<double>(bins_.size() - 1);
  ++bins_[static_cast<std::size_t>(std::min(last, std::floor(us / bin_us_)))];
  ++count_;
  sum_us_ += us;
  max_us_seen_ = std::max(max_us_seen_, us);
}

void LatencyHistogram::clear() noexcept {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_ = 0;
  sum_us_ = max_us_seen_ = 0.0;
}

double LatencyHistogram::percentileUs(double p) const {
  if (count_ == 0) return 0.0;
  // the smallest bin whose cumulative count reaches ceil(p/100 count) samples
  const auto rank =
      std::max<long>(1, static_cast<long>(std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * count_)));
  long seen = 0;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    seen += bins_[b];
    if (seen >= rank) {
      if (b + 1 == bins_.size()) return max_us_seen_;
      return std::min(max_us_seen_, (b + 1) * bin_us_);
    }
  }
  return max_us_seen_;
}

}  // namespace pedi::runtime
