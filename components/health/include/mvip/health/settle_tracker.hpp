// Tracks whether the floater has been settled at the centre for the hold
// time. Time comes in as arguments, so the tracker is deterministic.
#pragma once

#include <cstdint>
#include <optional>

#include "mvip/health/mode_manager_config.hpp"
#include "mvip/health/platform_observation.hpp"

namespace mvip::health {

// True when pose and velocity of `obs` are inside the bounds right now.
bool inside_settled_bounds(const PlatformObservation& obs, const SettledThresholds& t);

class SettleTracker {
 public:
  explicit SettleTracker(SettledThresholds thresholds) : thresholds_(thresholds) {}

  // Feeds one observation; returns settled() after it.
  bool observe(const PlatformObservation& obs, std::uint64_t now_ns);
  // Inside the bounds continuously for at least hold_s up to the last observation.
  bool settled() const { return settled_; }
  void reset() { since_ns_.reset(); settled_ = false; }

 private:
  SettledThresholds thresholds_;
  std::optional<std::uint64_t> since_ns_;  // first instant of the current inside-bounds run
  bool settled_ = false;
};

}  // namespace mvip::health
