// The user's on_data_available callback as both backends hold it: guarded by
// a mutex so that clear() (from a reader's destructor) waits for a callback
// already running and no callback starts after it, and never letting an
// exception escape onto a middleware thread, where it would terminate the
// process (seen: a take() during teardown failing inside Cyclone's listener).
// Every exception caught is counted for the process and logged rate-limited
// (fault_counters.hpp): HealthStatus.callback_exceptions reports it.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>

#include "mvip/bus/fault_counters.hpp"

namespace mvip::bus::detail {

class ListenerCallback {
 public:
  // `subject`: what the log names when the callback throws (the reader's topic).
  explicit ListenerCallback(std::string subject = {}) : subject_(std::move(subject)) {}

  void set(std::function<void()> callback) {
    std::lock_guard lock(mutex_);
    callback_ = std::move(callback);
  }

  // Called by the middleware's listener.
  void invoke() noexcept {
    std::lock_guard lock(mutex_);
    if (!callback_) return;
    try {
      callback_();
    } catch (const std::exception& e) {
      ++failures_;
      note_callback_exception(subject_, e.what());
    } catch (...) {
      ++failures_;
      note_callback_exception(subject_, "an exception not derived from std::exception");
    }
  }

  // Before the reader goes: returns once no callback runs, and none will.
  void clear() {
    std::lock_guard lock(mutex_);
    callback_ = nullptr;
  }

  std::uint64_t failures() const { return failures_.load(); }

 private:
  std::string subject_;
  std::mutex mutex_;
  std::function<void()> callback_;
  std::atomic<std::uint64_t> failures_{0};
};

}  // namespace mvip::bus::detail
