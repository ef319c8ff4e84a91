// A slow output of the loop thread: the loop posts samples into a lock-free
// ring, the housekeeping thread writes them on the bus. Used for what slow
// consumers read (the 100 Hz monitor topics, control's PlatformTelemetry,
// the plant's events), so that no reliable write, and no write of a topic
// with slow readers, ever runs on the loop thread.
#pragma once

#include <memory>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/spsc_ring.hpp"

namespace mvip::runtime {

template <class T, std::size_t N = 16>
class HandOff {
 public:
  HandOff(bus::Participant& participant, const bus::Topic<T>& topic) : writer_(participant.create_writer(topic)) {}

  // Loop thread: false (and counted) when housekeeping has fallen N behind.
  bool post(T sample) { return ring_.push(std::move(sample)); }

  // Housekeeping thread: writes everything posted, each after `amend(sample)`.
  template <class Amend>
  std::size_t flush(Amend&& amend) {
    std::size_t n = 0;
    while (ring_.pop(scratch_)) {
      amend(scratch_);
      writer_->write(scratch_);
      ++n;
    }
    return n;
  }
  std::size_t flush() {
    return flush([](T&) {});
  }
  std::uint64_t dropped() const { return ring_.dropped(); }

 private:
  SpscRing<T, N> ring_;
  T scratch_{};
  std::unique_ptr<bus::Writer<T>> writer_;
};

}  // namespace mvip::runtime
