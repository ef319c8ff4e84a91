// A flight component's watch on its supervisor: the mode manager (health)
// publishes ModeState on change and at least every mode_state_period_s (1 s).
// If none arrives for `silence_ns` after the first one, the mode manager is
// gone (crashed, or its computer cut off the bus) and nobody supervises the
// platform any more. The component then falls back on its own to the safe
// mode of the last one it was told: a clamped mode stays as it is, and a
// floating one becomes LOCKING, the controlled return to the centre that ends
// with the clamps closed there (control flies it, the plant's clamp driver
// closes the clamps once the floater is centred and still). Never a clamp
// wherever the floater happens to be, and never a floater left unpowered.
// The next ModeState ends the silence and is applied as usual.
// DDS-free; used by control and by the plant (docs/operations.md,
// "Losing the mode manager").
#pragma once

#include <cstdint>
#include <optional>

#include "mvip/bus/messages.hpp"

namespace mvip::runtime {

struct SupervisorWatchConfig {
  // Three 1 s ModeState periods, as health's own heartbeat timeout: one lost
  // or late sample must not lock the platform.
  double silence_ms = 3000.0;
};

// The mode a component falls back to without its supervisor: LOCKED and
// EMERGENCY_LOCKED stay, every floating mode (and LOCKING) is LOCKING.
msg::Mode unsupervised_mode(msg::Mode last);

class SupervisorWatch {
 public:
  // Throws std::invalid_argument unless silence_ms is finite and >= 1.
  explicit SupervisorWatch(const SupervisorWatchConfig& config = {});

  void heard(const msg::ModeState& state, std::uint64_t now_ns);
  // Once per silence, when it has lasted silence_ns: the last ModeState with
  // its mode replaced by unsupervised_mode() and no command executing, for
  // the component to apply. Empty otherwise (also before the first
  // ModeState: a component without a supervisor yet stays clamped).
  std::optional<msg::ModeState> check(std::uint64_t now_ns);
  bool silent() const { return silent_; }
  double silence_ms() const { return static_cast<double>(silence_ns_) * 1e-6; }

 private:
  std::uint64_t silence_ns_;
  std::optional<msg::ModeState> last_;
  std::uint64_t last_heard_ns_ = 0;
  bool silent_ = false;
};

}  // namespace mvip::runtime
