// What the sensing component reports as its health, from the estimator's
// state and the housekeeping clock (DDS-free, so the tests drive it).
//   STARTING  no frame accepted yet
//   DEGRADED  no frame for stale_after_ns; a channel invalid in the latest frame
//             (PSD: pose held); more than max_missed_fraction of the frames of
//             the last window lost (seq gaps)
//   NOMINAL   otherwise
// The detail names the cause but no changing numbers, so it changes (and the
// HealthReporter republishes) only when the cause does.
#pragma once

#include <cstdint>
#include <string>

#include "mvip/bus/messages.hpp"
#include "mvip/sensing/state_estimator.hpp"

namespace mvip::sensing {

struct SensingHealthConfig {
  std::uint64_t stale_after_ns = 100'000'000;  // 200 frames at 2 kHz
  std::uint64_t window_ns = 1'000'000'000;     // loss is judged per window
  double max_missed_fraction = 0.01;
};

struct HealthAssessment {
  msg::ComponentState state = msg::ComponentState::kStarting;
  std::string detail;
};

// Names of the channels whose bits are clear in `valid`, e.g. "psd p1y p3z, floater_accel x".
std::string invalid_channel_names(std::uint16_t valid);

class SensingHealthMonitor {
 public:
  explicit SensingHealthMonitor(const SensingHealthConfig& config = {});

  // now_ns: housekeeping time; last_frame_ns: when the last accepted frame
  // arrived (same clock; ignored before the first frame).
  HealthAssessment assess(const StateEstimator& estimator, std::uint64_t last_frame_ns, std::uint64_t now_ns);

 private:
  void roll_window(const EstimatorCounters& c, std::uint64_t now_ns);

  SensingHealthConfig config_;
  std::uint64_t window_start_ns_ = 0;
  EstimatorCounters window_start_{};
  bool lossy_ = false;  // verdict of the last complete window
};

}  // namespace mvip::sensing
