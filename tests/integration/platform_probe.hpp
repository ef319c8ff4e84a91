// The integration test's own view of the running flight system: a participant
// on the system's domain (the test is a ground station) that follows
// ModeState, Event and the 2 kHz StateEstimate, and collects what a test
// measures. Every wait is bounded.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"

namespace mvip::integration {

// Health's HealthStatus.fault_bits bit: set while health does not hear the
// 2 kHz loop streams, when it refuses LEVITATE (docs/icd.md).
inline constexpr std::uint32_t kHealthLoopNotHeard = 1u << 0;

class PlatformProbe {
 public:
  PlatformProbe(const std::string& stack, std::uint32_t domain);

  bus::Participant& participant() { return *participant_; }

  // The latest ModeState heard (empty before the first).
  std::optional<msg::ModeState> mode_state();
  // Until a ModeState with `mode` arrives; false on timeout.
  bool wait_for_mode(msg::Mode mode, std::chrono::milliseconds timeout);
  // The next `frames` StateEstimates from now (consecutive sensor frames of
  // the platform's time), or fewer if `wall_bound` passes first.
  std::vector<msg::StateEstimate> collect_estimates(std::size_t frames, std::chrono::milliseconds wall_bound);
  // Until `component`'s HealthStatus has none of `fault_bits` set and is not
  // FAULT (e.g. health hearing the loop); false on timeout. DEGRADED counts:
  // a loop that misses deadlines on a loaded machine is still heard, and
  // health accepts LEVITATE then.
  bool wait_for_health(const std::string& component, std::uint32_t fault_bits, std::chrono::milliseconds timeout);
  // Every Event heard so far (the probe keeps them all).
  std::vector<msg::Event> events();
  // The first event whose code is `code` and whose text contains `text`, waiting up to `timeout`.
  std::optional<msg::Event> wait_for_event(std::uint32_t code, const std::string& text,
                                           std::chrono::milliseconds timeout);

 private:
  void drain();
  std::unique_ptr<bus::Participant> participant_;
  std::unique_ptr<bus::Reader<msg::ModeState>> mode_reader_;
  std::unique_ptr<bus::Reader<msg::Event>> event_reader_;
  std::unique_ptr<bus::Reader<msg::StateEstimate>> estimate_reader_;
  std::unique_ptr<bus::Reader<msg::HealthStatus>> health_reader_;
  std::optional<msg::ModeState> mode_;
  std::vector<msg::Event> events_;
};

// Summary statistics the tests print and assert on.
struct AxisNoise {
  double rms[6];  // of pose about its mean, m and rad
};
AxisNoise pose_noise(const std::vector<msg::StateEstimate>& estimates);
double max_abs_pose_translation(const std::vector<msg::StateEstimate>& estimates);
// Floater over stator acceleration amplitude along `axis` (0..2) at `frequency_hz`
// (lock-in fit over the estimates, timed by sensor frame count at `rate_hz`).
double acceleration_transmissibility(const std::vector<msg::StateEstimate>& estimates, int axis,
                                     double frequency_hz, double rate_hz);

}  // namespace mvip::integration
