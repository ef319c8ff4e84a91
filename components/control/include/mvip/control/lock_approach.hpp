// The two rate limits that make a mode change against a moving stator
// bumpless (docs/operations.md, "LOCK sequence"). DDS-free, one call per
// loop period.
//
// Stator following: control feeds forward weight * m * a_stator, the force
// that makes the floater move with the stator as the clamps do. The isolation
// loops are soft (0.4 Hz), so without it a floater does not follow a moving
// stator at all. Two places need it:
//  - Lift-off: a release from a moving stator leaves a free floater with the
//    stator's velocity of that instant (52 mm/s at the paper's 0.1 g, 3 Hz
//    worst case), which the 0.4 Hz loops absorb only after an ~11 mm
//    excursion: far past the 4 mm near-stroke guard. So every lift-off starts
//    following (weight 1: released, the floater keeps moving with the
//    stator) and the following fades out over lift_off_fade_s
//    (core::kLiftOffFollowFadeS) in every mode but LOCKING. The fade is slow
//    against the stator's motion, so the floater sheds the stator's motion
//    gradually and ends inertially still: the relative swing grows smoothly
//    to the free floater's 2.99 mm. The mode manager's LEVITATE goal waits
//    for the fade to end, so ISOLATE and CALIBRATE never start following
//    (the fed-forward accelerometer noise, ~0.8 um rms, would be 2-3x the
//    0.3 um isolation noise).
//  - LOCKING: the floater is brought to follow the stator again (the weight
//    rises to 1 over fade_s) before the clamps close, so they do not catch
//    it streaking past the centre.
// The weight is a raised cosine of a progress that moves linearly (at the
// fade-in rate in LOCKING, the fade-out rate elsewhere): its slope is zero at
// both ends, so neither end kicks the floater, and the velocity a fade leaves
// behind falls as 1/(T w)^2 instead of 1/(T w) for a linear ramp.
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

#include "mvip/core/lift_off.hpp"
#include "mvip/core/types.hpp"

namespace mvip::control {

struct LockApproachConfig {
  double fade_s = 2.0;                 // LOCKING: stator following 0 -> 1, 6 periods of the 3 Hz worst case
  double lift_off_fade_s = core::kLiftOffFollowFadeS;  // after a release: following 1 -> 0
  double return_speed_mps = 1e-3;      // translation setpoint rate in LOCKING
  double return_rate_radps = 10e-3;    // rotation setpoint rate in LOCKING
  double stator_highpass_hz = 0.01;    // DC block of the fed-forward stator acceleration
  // A lift-off follows the stator only if it moved faster than this in the
  // last seconds: a release velocity v costs the loops ~0.27 s x v of
  // excursion (13.9 mm at 52 mm/s), 0.5 mm at 2 mm/s. Below it the release is
  // harmless and following would only feed the accelerometer's noise forward
  // (~0.8 um of wander, against the isolation's 0.3 um).
  double lift_off_follow_above_mps = 2e-3;
  double stator_velocity_window_s = 1.0;  // peak stator speed decays over this (> 1 period of the slowest motion followed)
};

class LockApproach {
 public:
  // Throws std::invalid_argument naming a non-positive or non-finite field.
  LockApproach(const LockApproachConfig& config, double period_s);

  // Clamped, no return in progress: the state every cycle starts from. The
  // next lift-off starts following the stator (weight 1) if the stator moved
  // faster than lift_off_follow_above_mps lately, else free of it (weight 0).
  void on_locked();
  // One floating period in LOCKING (locking) or another floating mode. `setpoint` is the
  // mode's own setpoint; the result is the one to fly (the return ramp in LOCKING).
  core::Pose setpoint(bool locking, const core::Pose& setpoint);
  // One period of the following weight toward 1 (locking, fade_s) or toward 0
  // (lift_off_fade_s); returns it.
  double follow(bool locking);
  // Every estimate's stator accelerometer reading (m/s^2), clamped or floating.
  void observe_stator(const core::Vec3& reading);
  // The feed-forward force of this period: weight * mass * high-passed stator acceleration.
  core::Vec3 feed_forward(double mass_kg) const { return weight() * mass_kg * stator_hp_; }

  double weight() const;
  bool returning() const { return returning_; }
  // Recent peak stator speed (m/s, any axis): the leaky integral of the
  // high-passed acceleration, its peak decaying over stator_velocity_window_s.
  double stator_speed_peak() const { return speed_peak_; }

 private:
  // The progress is progress_ticks_ / (fade_in_steps_ * fade_out_steps_): a
  // period in LOCKING adds fade_out_steps_ ticks, any other takes
  // fade_in_steps_ away, so both fades end exactly at 0 and 1.
  long fade_in_steps_;   // periods in fade_s
  long fade_out_steps_;  // periods in lift_off_fade_s
  core::Vec6 max_step_;
  double hp_pole_;  // tau / (tau + Ts)
  bool hp_started_ = false;
  core::Vec3 stator_in_ = core::Vec3::Zero();
  core::Vec3 stator_hp_ = core::Vec3::Zero();
  double period_s_;
  double velocity_pole_;  // leak of the stator velocity integrator (0.1 Hz)
  double peak_decay_;     // per period
  double follow_above_mps_;
  core::Vec3 stator_velocity_ = core::Vec3::Zero();
  double speed_peak_ = 0.0;
  long progress_ticks_;  // starts at the full span: a lift-off starts following
  bool returning_ = false;
  core::Vec6 last_ = core::Vec6::Zero();  // the setpoint flown in the last period
};

}  // namespace mvip::control
