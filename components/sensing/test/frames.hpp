// Test helpers: SensorFrames for a known floater pose (eq. 8 forward model).
#pragma once

#include "mvip/bus/messages.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/core/psd_pose_solver.hpp"
#include "mvip/sensing/state_estimator.hpp"

namespace mvip::sensing::test {

inline constexpr std::uint64_t kPeriodNs = 500'000;  // 2 kHz

inline msg::SensorFrame frame_at(const core::PlatformConfig& p, std::uint64_t seq, const core::Vec6& pose) {
  const core::PsdPoseSolver solver(p.psd_arms_m);
  msg::SensorFrame f;
  f.seq = seq;
  f.stamp_ns = 1'000'000'000ull + seq * kPeriodNs;
  f.psd = solver.measure(core::axis_to_eq8_order(pose));
  f.floater_accel = core::Vec3(0.01, -0.02, 0.03);
  f.stator_accel = core::Vec3(-0.1, 0.2, -0.3);
  f.valid_mask = kAllChannelBits;
  return f;
}

inline core::Vec6 off_centre_pose() {
  core::Vec6 v;
  v << 1.0e-3, -2.0e-3, 0.5e-3, 0.01, -0.02, 0.005;
  return v;
}

}  // namespace mvip::sensing::test
