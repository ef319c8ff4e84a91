// Control's watch on its supervisor: the mode manager (health) publishes
// ModeState on change and at least every mode_state_period_s (1 s). If none
// arrives for `silence_ns` after the first one, the mode manager is gone
// (crashed, or its computer cut off the bus) and nobody supervises the loop
// any more: control then treats the platform as EMERGENCY_LOCKED (zero
// wrench, no loops) instead of flying on unsupervised. The next ModeState
// ends the silence and is applied as usual. DDS-free (docs/components/control.md).
#pragma once

#include <cstdint>
#include <optional>

#include "mvip/bus/messages.hpp"

namespace mvip::control {

struct SupervisorWatchConfig {
  // Three 1 s ModeState periods, as health's own heartbeat timeout: one lost
  // or late sample must not lock the platform.
  double silence_ms = 3000.0;
};

class SupervisorWatch {
 public:
  // Throws std::invalid_argument unless silence_ms is finite and >= 1.
  explicit SupervisorWatch(const SupervisorWatchConfig& config = {});

  void heard(const msg::ModeState& state, std::uint64_t now_ns);
  // Once per silence, when it has lasted silence_ns: the last ModeState with
  // mode EMERGENCY_LOCKED, for the law to apply. Empty otherwise (also
  // before the first ModeState: without a supervisor yet, control is locked).
  std::optional<msg::ModeState> check(std::uint64_t now_ns);
  bool silent() const { return silent_; }
  double silence_ms() const { return static_cast<double>(silence_ns_) * 1e-6; }

 private:
  std::uint64_t silence_ns_;
  std::optional<msg::ModeState> last_;
  std::uint64_t last_heard_ns_ = 0;
  bool silent_ = false;
};

}  // namespace mvip::control
