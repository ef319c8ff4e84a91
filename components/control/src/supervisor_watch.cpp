#include "mvip/control/supervisor_watch.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mvip::control {

SupervisorWatch::SupervisorWatch(const SupervisorWatchConfig& config) {
  if (!std::isfinite(config.silence_ms) || config.silence_ms < 1.0) {
    throw std::invalid_argument("SupervisorWatchConfig.silence_ms must be finite and >= 1 ms (got " +
                                std::to_string(config.silence_ms) + ")");
  }
  silence_ns_ = static_cast<std::uint64_t>(config.silence_ms * 1e6);
}

void SupervisorWatch::heard(const msg::ModeState& state, std::uint64_t now_ns) {
  last_ = state;
  last_heard_ns_ = now_ns;
  silent_ = false;
}

std::optional<msg::ModeState> SupervisorWatch::check(std::uint64_t now_ns) {
  // A clock that reads earlier than the last sample is no silence.
  if (!last_ || silent_ || now_ns < last_heard_ns_ || now_ns - last_heard_ns_ < silence_ns_) return std::nullopt;
  silent_ = true;
  msg::ModeState locked = *last_;
  locked.mode = msg::Mode::kEmergencyLocked;
  locked.active_command_id = 0;
  return locked;
}

}  // namespace mvip::control
