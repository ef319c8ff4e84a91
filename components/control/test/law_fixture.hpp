// Shared set-up of the ControlLaw tests: the shipped gains on the default
// platform and 2 kHz estimates with consecutive seqs and stamps.
#pragma once

#include "mvip/control/control_law.hpp"
#include "mvip/core/platform_controller.hpp"

namespace mvip::control::test {

inline constexpr std::uint64_t kPeriodNs = 500'000;  // 2 kHz

inline core::PlatformConfig tuned_platform(bool gravity_on = false) {
  core::PlatformConfig p;
  p.control = core::default_tuned_control();
  p.gravity_on = gravity_on;
  return p;
}

inline msg::ModeState mode_state(msg::Mode mode) {
  static std::uint64_t seq = 0;  // as the mode manager numbers its samples: consumers refuse repeats
  msg::ModeState s;
  s.epoch = 1;
  s.seq = ++seq;
  s.mode = mode;
  s.coil_health_mask = 0xFF;
  return s;
}

// Estimate number k (seq k+1), stamped k periods after t = 1 s.
inline msg::StateEstimate estimate(std::uint64_t k, const core::Vec6& pose = core::Vec6::Zero()) {
  msg::StateEstimate e;
  e.seq = k + 1;
  e.sensor_seq = k + 100;
  e.stamp_ns = 1'000'000'000ull + k * kPeriodNs;
  e.pose = pose;
  e.valid_mask = 0x3F;
  return e;
}

}  // namespace mvip::control::test
