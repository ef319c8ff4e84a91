// Test helpers: the shipped platform with its calibrated actuator model, and
// commands at a known pose.
#pragma once

#include "mvip/allocation/allocation_stage.hpp"
#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/actuator_model.hpp"

namespace mvip::allocation::test {

inline core::PlatformConfig shipped_platform() {
  core::PlatformConfig p;
  p.actuators.fill(core::calibrated_fem_model(p.force_constant_npa));  // as in default.yaml
  return p;
}

inline msg::ModeState mode_state(msg::Mode mode, std::uint8_t mask = 0xFF) {
  static std::uint64_t seq = 0;  // as the mode manager numbers its samples: consumers refuse repeats
  msg::ModeState s;
  s.epoch = 1;
  s.seq = ++seq;
  s.mode = mode;
  s.coil_health_mask = mask;
  return s;
}

inline msg::WrenchCommand command(std::uint64_t seq, const core::Vec6& wrench, const core::Vec6& pose) {
  msg::WrenchCommand c;
  c.seq = seq;
  c.stamp_ns = 5'000'000'000ull + seq * 500'000;
  c.wrench = wrench;
  c.pose = pose;
  c.mode = msg::Mode::kIsolate;
  c.sensor_seq = 1000 + seq;
  c.sensor_stamp_ns = c.stamp_ns - 120'000;
  return c;
}

inline core::Vec6 off_centre_pose() {
  core::Vec6 v;
  v << 2.0e-3, -1.0e-3, 1.5e-3, 0.01, 0.005, -0.008;
  return v;
}

inline core::Vec6 moderate_wrench() {
  core::Vec6 w;
  w << 3.0, -2.0, 1.0, 0.1, -0.05, 0.08;
  return w;
}

// The wrench the currents produce through C_K * diag(Q) at `pose`.
inline core::Vec6 produced_wrench(const AllocationStage& stage, const core::PlatformConfig& p,
                                  const core::Vec6& pose, const core::Vec8& currents) {
  const core::Vec8 q =
      core::force_constants(p.actuators, stage.geometry().coil_positions_in_yokes(core::Pose::from_vector(pose)));
  return core::actuation_matrix(p.l1_m, p.l2_m) * q.asDiagonal() * currents;
}

}  // namespace mvip::allocation::test
