#include "pedi/transport/freshness.hpp"

#include <cmath>
#include <stdexcept>

namespace pedi::transport {

const char* toString(ReceiveStatus status) {
  switch (status) {
    case ReceiveStatus::New:
      return "new";
    case ReceiveStatus::Unchanged:
      return "unchanged";
    case ReceiveStatus::Stale:
      return "stale";
    case ReceiveStatus::NothingYet:
      return "nothing yet";
  }
  return "?";
}

Freshness::Freshness(double stale_after_s) {
  if (!(stale_after_s > 0.0) || !std::isfinite(stale_after_s))
    throw std::invalid_argument("Freshness: stale_after_s must be positive and finite");
  stale_after_ns_ = static_cast<std::int64_t>(std::llround(stale_after_s * 1e9));
}

ReceiveStatus Freshness::update(bool arrived, std::int64_t now_ns) noexcept {
  if (arrived) {
    any_ = true;
    last_ns_ = now_ns;
    return ReceiveStatus::New;
  }
  if (!any_) return ReceiveStatus::NothingYet;
  return now_ns - last_ns_ > stale_after_ns_ ? ReceiveStatus::Stale : ReceiveStatus::Unchanged;
}

}  // namespace pedi::transport
