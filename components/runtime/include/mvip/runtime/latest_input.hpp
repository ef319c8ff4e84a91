// A rarely-changing input of the loop thread (ModeState, CalibrationResult,
// control's CoilCurrents for telemetry): the reader's on_data_available
// callback (a middleware thread) takes what arrived and publishes the newest
// into a LatestValue; the loop thread picks it up wait-free before each
// cycle. The callback side serialises its producers with a mutex the loop
// thread never takes (the constructor's first look and a middleware thread
// may otherwise both publish).
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/latest_value.hpp"

namespace mvip::runtime {

template <class T>
class LatestInput {
 public:
  LatestInput(bus::Participant& participant, const bus::Topic<T>& topic)
      : reader_(participant.create_reader(topic)) {
    reader_->on_data_available([this] { drain(); });
    drain();  // transient-local samples already there (ModeState) count before the first cycle
  }
  // The callback first, waiting for one that runs: it reads reader_, which
  // reset() nulls before the reader's destructor waits.
  ~LatestInput() {
    reader_->on_data_available({});
    reader_.reset();
  }
  LatestInput(const LatestInput&) = delete;
  LatestInput& operator=(const LatestInput&) = delete;

  // Loop thread: the newest sample since the last take(), or nullptr.
  const T* take() { return cell_.take(); }

 private:
  void drain() {
    std::lock_guard lock(producer_);
    scratch_.clear();
    reader_->take_data(scratch_);
    if (!scratch_.empty()) cell_.publish(scratch_.back());
  }

  std::mutex producer_;  // middleware threads only
  std::vector<T> scratch_;
  LatestValue<T> cell_;
  std::unique_ptr<bus::Reader<T>> reader_;  // last: its callback uses the members above
};

}  // namespace mvip::runtime
