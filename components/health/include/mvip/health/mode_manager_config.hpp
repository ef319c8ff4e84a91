// Thresholds and time bounds of the mode manager. The numbers are those of
// docs/operations.md ("Modes"); change both together.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mvip/core/lift_off.hpp"

namespace mvip::health {

// "Settled at the centre", with hysteresis: a hold starts when every
// component of pose and velocity (as measured, or slow: below) is inside its
// bound (the entry band) and lasts while every component stays inside exit_factor times its
// bound (the exit band); only leaving the exit band for longer than
// exit_persist_s ends it, so one noisy sample never restarts the hold.
// Settled once the hold has lasted hold_s. The bounds are ~100x the
// closed-loop static noise (< 1 um, paper section 5), yet tight against the
// +/-5 mm stroke.
//
// On a quiet stator the bands apply to the pose and velocity as measured, so
// a ringing of the loops is seen in full. When the stator shakes (its
// accelerometers' rms over shake_window_s above shaken_accel_rms_mps2) the
// relative motion is mostly the stator's, and the bands apply to the slow
// motion, below motion_cutoff_hz (under the loops' 0.6 Hz crossover): what
// the loops control. Faster motion the loops let pass (LEVITATE) or isolate
// against (ISOLATE); the worst-case shake (2.76 mm, 52 mm/s at 3 Hz) comes
// through as ~6 um and ~0.12 mm/s. Either way the hold ends at once with an
// instantaneous position beyond max_excursion_m (a margin to the stroke
// guard, not noise). motion_cutoff_hz 0 never uses the filter.
struct SettledThresholds {
  double position_m = 50e-6;
  double angle_rad = 0.5e-3;
  double velocity_mps = 0.2e-3;
  double rate_radps = 2e-3;
  double hold_s = 0.5;           // longer than the slowest closed-loop transient's ringing
  double exit_factor = 2.0;      // exit band / entry band
  double exit_persist_s = 0.05;  // outside the exit band this long ends the hold (5 health steps)
  double motion_cutoff_hz = 0.4;    // three first-order low-passes in series (SlowMotionFilter)
  // 2.5 mm/s^2 rms (0.36 mg amplitude): where, at 3 Hz, an inertially still
  // floater's relative velocity reaches the 0.2 mm/s entry band. At rest the
  // accelerometers read ~0.3 mm/s^2 (quantisation).
  double shaken_accel_rms_mps2 = 2.5e-3;
  double shake_window_s = 1.0;      // time constant of that rms
  double max_excursion_m = 3.5e-3;  // instantaneous |x|, |y|, |z|: 0.5 mm inside the 4 mm guard
};

// Default goal timeouts (ModeCommand.timeout_s == 0). A command may ask for
// any timeout in (0, max_timeout_s].
struct ModeTimeouts {
  double levitate_s = 10.0;
  double isolate_s = 10.0;
  double calibrate_s = 300.0;
  double lock_s = 10.0;
  double max_timeout_s = 600.0;
};

struct ModeManagerConfig {
  SettledThresholds settled{};
  // A lift-off follows the stator at first and control fades that out over
  // this time (docs/operations.md, "Lift-off"): LEVITATE completes only once
  // the floater has been lifted off this long, and the settle hold restarts
  // then, so it is judged on a floater free of the stator.
  double lift_off_follow_s = core::kLiftOffFollowFadeS;
  ModeTimeouts timeouts{};
};

}  // namespace mvip::health
