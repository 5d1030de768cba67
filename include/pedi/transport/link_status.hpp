#pragma once
// What a transport end reports for the latest message of a stream, and its counters.
#include <cstdint>

namespace pedi::transport {

enum class ReceiveStatus : std::uint8_t {
  New,        ///< a message arrived since the last call; the output holds it
  Unchanged,  ///< no new message, the last one is still recent; the output holds it
  Stale,      ///< no new message for longer than the end's stale_after_s; the output holds the last
  NothingYet,  ///< no valid message ever; the output is untouched
};
const char* toString(ReceiveStatus status);
/// New or Unchanged: the output is recent enough to act on.
constexpr bool isFresh(ReceiveStatus s) {
  return s == ReceiveStatus::New || s == ReceiveStatus::Unchanged;
}

struct LinkStats {
  long published = 0;
  long publish_failures = 0;
  long received = 0;  ///< valid messages taken
  long rejected = 0;  ///< short, malformed, wrong type or out-of-order messages dropped
};

}  // namespace pedi::transport
