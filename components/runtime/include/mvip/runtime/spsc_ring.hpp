// A bounded queue from one producer thread to one consumer thread, lock-free
// and allocation-free after construction: the loop thread hands the samples
// that slow consumers need (monitor decimations, telemetry, events) to the
// housekeeping thread through it. When the consumer falls behind, push()
// refuses the sample and counts it instead of waiting (the loop never waits
// for housekeeping).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace mvip::runtime {

template <class T, std::size_t N>
class SpscRing {
  static_assert(N > 0 && (N & (N - 1)) == 0, "capacity must be a power of two");

 public:
  SpscRing() = default;
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer only. Moving in a T that owns memory steals it (no allocation).
  bool push(T value) {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == N) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[head % N] = std::move(value);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer only.
  bool pop(T& out) {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = std::move(slots_[tail % N]);
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  bool empty() const { return tail_.load(std::memory_order_acquire) == head_.load(std::memory_order_acquire); }
  // Samples refused because the ring was full (any thread).
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::array<T, N> slots_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace mvip::runtime
