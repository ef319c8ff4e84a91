// Tracks whether the floater has been settled at the centre for the hold
// time, with the hysteresis of SettledThresholds (entry band, exit band,
// exit persistence), on the motion as measured or, while the stator shakes
// (StatorShakeDetector), on its slow part (SlowMotionFilter). Time comes in
// as arguments, so the tracker is deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "mvip/health/mode_manager_config.hpp"
#include "mvip/health/platform_observation.hpp"

namespace mvip::health {

// True when pose and velocity of `obs` are inside `scale` times the bounds
// right now (1: the entry band, exit_factor: the exit band).
bool inside_settled_bounds(const PlatformObservation& obs, const SettledThresholds& t, double scale = 1.0);

// The pose through three first-order low-passes in series at `cutoff_hz`
// (exact discretisation for each step's own dt), and the velocity as that
// slow pose's derivative, cutoff * 2 pi * (second stage - third): the velocity
// estimate carries noise up to kHz that health's 100 Hz sampling would alias
// into the band (seen: 0.28 mm/s against the 0.12 of the true slow motion).
// 0 Hz passes pose and velocity through. It starts at the first sample, not
// at zero, so an off-centre floater never looks centred while it fills.
class SlowMotionFilter {
 public:
  explicit SlowMotionFilter(double cutoff_hz) : cutoff_hz_(cutoff_hz) {}
  // The slow pose and velocity after one more sample at `now_ns`.
  PlatformObservation filter(const PlatformObservation& obs, std::uint64_t now_ns);
  void restart() { last_ns_.reset(); }

 private:
  static constexpr int kStages = 3;
  double cutoff_hz_;
  std::optional<std::uint64_t> last_ns_;
  std::array<core::Vec6, kStages> pose_{};
};

// Whether the stator shakes: the rms of its acceleration (all three axes)
// about its mean, over an exponential window, against a threshold. The mean
// (over five windows) takes out what does not shake: 1 g on a ground test,
// a bias of the accelerometers.
class StatorShakeDetector {
 public:
  StatorShakeDetector(double threshold_rms_mps2, double window_s) : threshold_(threshold_rms_mps2), window_s_(window_s) {}
  bool observe(const core::Vec3& accel, std::uint64_t now_ns);
  bool shaken() const { return mean_square_ > threshold_ * threshold_; }

 private:
  static constexpr double kMeanWindows = 5.0;
  double threshold_, window_s_;
  core::Vec3 mean_ = core::Vec3::Zero();
  double mean_square_ = 0.0;
  std::optional<std::uint64_t> last_ns_;
};

class SettleTracker {
 public:
  explicit SettleTracker(SettledThresholds thresholds)
      : thresholds_(thresholds),
        slow_(thresholds.motion_cutoff_hz),
        shake_(thresholds.shaken_accel_rms_mps2, thresholds.shake_window_s) {}

  // Feeds one observation; returns settled() after it.
  bool observe(const PlatformObservation& obs, std::uint64_t now_ns);
  // Inside the bounds continuously for at least hold_s up to the last observation.
  bool settled() const { return settled_; }
  // The slow pose and velocity of the last observation, and whether the bands
  // were applied to it (a shaken stator) or to the motion as measured.
  const PlatformObservation& slow_motion() const { return slow_last_; }
  bool judging_slow_motion() const { return judging_slow_; }
  // Restarts the hold (a new mode's goal is judged afresh); the filter runs on.
  void reset() { since_ns_.reset(); outside_since_ns_.reset(); settled_ = false; }

 private:
  SettledThresholds thresholds_;
  SlowMotionFilter slow_;
  StatorShakeDetector shake_;
  PlatformObservation slow_last_;
  bool judging_slow_ = false;
  std::optional<std::uint64_t> since_ns_;          // start of the current hold (entered the entry band)
  std::optional<std::uint64_t> outside_since_ns_;  // first instant of the current excursion past the exit band
  bool settled_ = false;
};

}  // namespace mvip::health
