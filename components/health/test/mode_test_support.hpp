// What the mode-manager tests share: time units, a ground command, and the
// observation of a floater that is levitating off the clamps.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "mvip/health/mode_manager.hpp"

namespace mvip::health::test {

inline constexpr std::uint64_t kMs = 1'000'000;

// The mode rules without the lift-off's wait for control's stator following
// to fade out (lift_off_follow_test.cpp tests that wait) and without the
// slow-motion filter (settle_tracker_test.cpp and the shaken goals of
// mode_command_goals_test.cpp test it): LEVITATE completes once settled for
// the hold, and a step in the pose counts at once, as the tests of the other
// rules assume.
inline ModeManagerConfig settle_only() {
  ModeManagerConfig c;
  c.lift_off_follow_s = 0.0;
  c.settled.motion_cutoff_hz = 0.0;
  return c;
}

inline msg::ModeCommand command(std::uint64_t id, msg::Mode m, double timeout_s = 0.0) {
  return msg::ModeCommand{id, m, "ground", 0, timeout_s};
}

// The operator's acknowledgement of an emergency lock (mvip-ground ack-fault).
inline msg::ModeCommand ack_fault(std::uint64_t id) {
  msg::ModeCommand c{id, msg::Mode::kLocked, "ground", 0, 0.0};
  c.kind = msg::CommandKind::kAckFault;
  return c;
}

// Lifted off, coils driven, valid estimate, at x = x_m (else centred).
inline PlatformObservation floating(double x_m = 0.0) {
  PlatformObservation o;
  o.estimate_valid = true;
  o.clamped = false;
  o.lifted_off = true;
  o.coils_off = false;
  o.pose(0) = x_m;
  return o;
}

// Lifted off at relative x = offset + amplitude sin(2 pi f t) at time t_s:
// with `stator_shakes` the swing is the stator's under an inertially still
// floater, and its accelerometers read that shake; else a quiet stator.
inline PlatformObservation swinging(double offset_m, double amplitude_m, double f_hz, double t_s,
                                    bool stator_shakes = true) {
  const double w = 2.0 * std::numbers::pi * f_hz;
  auto o = floating(offset_m + amplitude_m * std::sin(w * t_s));
  o.velocity(0) = amplitude_m * w * std::cos(w * t_s);
  if (stator_shakes) o.stator_accel(0) = amplitude_m * w * w * std::sin(w * t_s);
  return o;
}

}  // namespace mvip::health::test
