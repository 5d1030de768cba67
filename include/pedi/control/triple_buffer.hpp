#pragma once
// Lock-free single-producer / single-consumer hand-over of the latest value (the MPC-to-WBC
// plan, the state to the planner thread). The producer fills back(), then publish(); the
// consumer calls fetch() and reads front(). Neither side ever waits for the other, and a value
// the consumer reads is never written at the same time. Slots are allocated once, by the
// constructor; T's copy assignment between equal-sized values must not allocate for the
// hand-over to be allocation-free.
#include <array>
#include <atomic>
#include <cstdint>

namespace pedi {

template <class T>
class TripleBuffer {
 public:
  explicit TripleBuffer(const T& init = T{}) : slots_{init, init, init} {}

  /// Producer side: the slot to write.
  T& back() { return slots_[back_]; }
  /// Producer side: makes back() the latest value.
  void publish() {
    const std::uint8_t prev =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = prev & kIndex;
  }
  /// Consumer side: true (and front() updated) when a value was published since the last fetch.
  bool fetch() {
    if (!(middle_.load(std::memory_order_relaxed) & kFresh)) return false;
    const std::uint8_t prev = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = prev & kIndex;
    return true;
  }
  /// Consumer side: the latest fetched value.
  const T& front() const { return slots_[front_]; }
  T& front() { return slots_[front_]; }

 private:
  static constexpr std::uint8_t kFresh = 0x4, kIndex = 0x3;
  std::array<T, 3> slots_;
  std::uint8_t front_ = 0, back_ = 1;
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace pedi
