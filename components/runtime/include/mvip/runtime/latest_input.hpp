// A rarely-changing input of the loop thread (ModeState, CalibrationResult,
// control's CoilCurrents for telemetry): the reader's on_data_available
// callback (a middleware thread) takes what arrived and publishes the newest
// into a LatestValue; the loop thread picks it up wait-free before each
// cycle. The callback side serialises its producers with a mutex the loop
// thread never takes (the constructor's first look and a middleware thread
// may otherwise both publish). Every sample passes the type's InputFilter
// first: ModeState is applied only in sequence from the mode manager the
// component follows.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/log_budget.hpp"
#include "mvip/runtime/mode_state_sequence.hpp"

namespace mvip::runtime {

// What a LatestInput lets through of what arrives: everything by default.
template <class T>
struct InputFilter {
  bool admit(const T&) { return true; }
};

// ModeState: ModeStateSequence's rules. A manager change is logged always,
// refusals at most once a second (a stray writer could send them at any rate).
template <>
struct InputFilter<msg::ModeState> {
  bool admit(const msg::ModeState& state);
  ModeStateSequence sequence;
  LogBudget refusal_log{1};
};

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
    const T* newest = nullptr;
    for (const auto& s : scratch_) {
      if (filter_.admit(s)) newest = &s;
    }
    if (newest != nullptr) cell_.publish(*newest);
  }

  std::mutex producer_;  // middleware threads only
  std::vector<T> scratch_;
  InputFilter<T> filter_;  // under producer_
  LatestValue<T> cell_;
  std::unique_ptr<bus::Reader<T>> reader_;  // last: its callback uses the members above
};

}  // namespace mvip::runtime
