// The two rate limits that make a mode change against a moving stator
// bumpless (docs/operations.md, "LOCK sequence"). DDS-free, one call per
// loop period.
//
// Stator following: control feeds forward weight * m * a_stator, the force
// that makes the floater move with the stator as the clamps do. The isolation
// loops are soft (0.4 Hz), so without it a floater does not follow a moving
// stator at all: releasing the clamps would leave it with the stator's
// velocity of that instant (52 mm/s at the paper's 0.1 g, 3 Hz worst case), a
// 20 mm excursion into the stroke limit, and clamping would catch it
// streaking past the centre. So in LOCKING the floater is brought to follow
// the stator (the weight slews from 0 to 1 over fade_s, so the change does
// not kick it) before the clamps close. Every other mode flies free of the
// stator (weight 0), and a lift-off starts free: following in LEVITATE too
// (tried) left the floater carrying the stator's low-frequency motion into
// ISOLATE, where the 2 s fade-out and the 0.4 Hz loops took seconds to
// shed it (pose noise 20x the static figure 1 s after ISOLATE completed),
// for no gain (a LEVITATE against the worst-case shake failed all the same).
//
// The stator acceleration fed forward is the accelerometer's reading through a
// first-order high-pass (stator_highpass_hz): that removes gravity and the
// sensor's bias, which the loops' integrators hold anyway, with 0.2 degree of
// phase at 3 Hz. It starts at rest on the first reading and runs on every
// estimate, clamped or not, so it is settled at lift-off.
//
// Return to the centre: in LOCKING the setpoint moves from wherever it was
// (an ISOLATE offset, the circle, the CALIBRATE sweep) to the centre at no
// more than return_speed_mps / return_rate_radps per axis.
#pragma once

#include "mvip/core/types.hpp"

namespace mvip::control {

struct LockApproachConfig {
  double fade_s = 2.0;                 // stator following 0 <-> 1: 6 periods of the 3 Hz worst case
  double return_speed_mps = 1e-3;      // translation setpoint rate in LOCKING
  double return_rate_radps = 10e-3;    // rotation setpoint rate in LOCKING
  double stator_highpass_hz = 0.01;    // DC block of the fed-forward stator acceleration
};

class LockApproach {
 public:
  // Throws std::invalid_argument naming a non-positive or non-finite field.
  LockApproach(const LockApproachConfig& config, double period_s);

  // Clamped: not following, no return in progress. The state every cycle starts from.
  void on_locked();
  // One floating period in LOCKING (locking) or another floating mode. `setpoint` is the
  // mode's own setpoint; the result is the one to fly (the return ramp in LOCKING).
  core::Pose setpoint(bool locking, const core::Pose& setpoint);
  // One period of the following weight toward 1 (following) or 0; returns it.
  double follow(bool following);
  // Every estimate's stator accelerometer reading (m/s^2), clamped or floating.
  void observe_stator(const core::Vec3& reading);
  // The feed-forward force of this period: weight * mass * high-passed stator acceleration.
  core::Vec3 feed_forward(double mass_kg) const { return weight() * mass_kg * stator_hp_; }

  double weight() const { return static_cast<double>(weight_steps_) / static_cast<double>(fade_steps_); }
  bool returning() const { return returning_; }

 private:
  long fade_steps_;  // periods in fade_s; the weight is weight_steps_ / fade_steps_, exactly 0 and 1 at the ends
  core::Vec6 max_step_;
  double hp_pole_;  // tau / (tau + Ts)
  bool hp_started_ = false;
  core::Vec3 stator_in_ = core::Vec3::Zero();
  core::Vec3 stator_hp_ = core::Vec3::Zero();
  long weight_steps_;
  bool returning_ = false;
  core::Vec6 last_ = core::Vec6::Zero();  // the setpoint flown in the last period
};

}  // namespace mvip::control
