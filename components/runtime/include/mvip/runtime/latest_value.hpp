// Wait-free hand-over of the newest value of something from one thread to
// one other: a triple buffer. The producer copies a value into its own slot
// and swaps that slot with the shared middle one; the consumer swaps the
// middle slot with its own when a fresher value is there. Neither waits for
// the other, and neither ever reads a slot the other is writing, so unlike a
// seqlock it is free of data races for any copyable T (Eigen members
// included). Values in between are overwritten: only the newest counts.
//
// The loop thread uses it in both directions: inputs that change rarely
// (mode, calibration, coil currents for telemetry) come in through it, and
// a copy of the loop's state goes out through it to the housekeeping thread.
// publish() copies into an existing slot, so a T whose copy does not
// allocate (no growing string or vector) costs no allocation either.
#pragma once

#include <array>
#include <atomic>

namespace mvip::runtime {

template <class T>
class LatestValue {
 public:
  explicit LatestValue(const T& initial = T{}) : slots_{initial, initial, initial} {}
  LatestValue(const LatestValue&) = delete;
  LatestValue& operator=(const LatestValue&) = delete;

  // Producer thread only: `value` becomes the newest.
  void publish(const T& value) {
    slots_[back_] = value;
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }

  // Consumer thread only: the value published since the last take(), or
  // nullptr. The pointer stays valid until the consumer's next call.
  const T* take() {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return nullptr;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    return &slots_[front_];
  }

  // Consumer thread only: the newest value there is (the initial one before
  // any publish()).
  const T& latest() {
    take();
    return slots_[front_];
  }

 private:
  static constexpr unsigned kIndex = 3;
  static constexpr unsigned kFresh = 4;
  std::array<T, 3> slots_;
  unsigned back_ = 0;                      // producer's slot
  alignas(64) std::atomic<unsigned> middle_{1};
  alignas(64) unsigned front_ = 2;         // consumer's slot
};

}  // namespace mvip::runtime
