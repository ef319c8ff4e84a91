// Tracks whether the floater has been settled at the centre for the hold
// time, with the hysteresis of SettledThresholds (entry band, exit band,
// exit persistence). Time comes in as arguments, so the tracker is deterministic.
#pragma once

#include <cstdint>
#include <optional>

#include "mvip/health/mode_manager_config.hpp"
#include "mvip/health/platform_observation.hpp"

namespace mvip::health {

// True when pose and velocity of `obs` are inside `scale` times the bounds
// right now (1: the entry band, exit_factor: the exit band).
bool inside_settled_bounds(const PlatformObservation& obs, const SettledThresholds& t, double scale = 1.0);

class SettleTracker {
 public:
  explicit SettleTracker(SettledThresholds thresholds) : thresholds_(thresholds) {}

  // Feeds one observation; returns settled() after it.
  bool observe(const PlatformObservation& obs, std::uint64_t now_ns);
  // Inside the bounds continuously for at least hold_s up to the last observation.
  bool settled() const { return settled_; }
  void reset() { since_ns_.reset(); outside_since_ns_.reset(); settled_ = false; }

 private:
  SettledThresholds thresholds_;
  std::optional<std::uint64_t> since_ns_;          // start of the current hold (entered the entry band)
  std::optional<std::uint64_t> outside_since_ns_;  // first instant of the current excursion past the exit band
  bool settled_ = false;
};

}  // namespace mvip::health
