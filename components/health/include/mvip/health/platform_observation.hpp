// What the health component knows about the platform at one step, gathered
// by its main loop from the bus (StateEstimate, the plant's or drivers'
// HealthStatus, the calibration result) and from the FaultMonitor. The
// ModeManager decides goals and preconditions from this alone.
#pragma once

#include <string>

#include "mvip/core/types.hpp"

namespace mvip::health {

enum class CalibrationProgress { kIdle, kRunning, kConverged, kAborted };

struct PlatformObservation {
  // Latest StateEstimate (pose relative to the centre; velocity).
  bool estimate_valid = false;
  core::Vec6 pose = core::Vec6::Zero();
  core::Vec6 velocity = core::Vec6::Zero();
  // The stator's accelerometers (m/s^2), zero unless the estimate and all
  // three are valid: whether the stator shakes (SettleTracker).
  core::Vec3 stator_accel = core::Vec3::Zero();
  // The platform's own clock: the estimate's sensor frame count times the
  // frame period (s); < 0 when unknown. Control times the lift-off's stator
  // following in frames, so the mode manager times its wait for it so too:
  // in lock-step simulation the platform runs slower than the wall clock.
  double platform_s = -1.0;

  bool clamped = true;       // clamps engaged on the floater
  bool lifted_off = false;   // clamps open and the floater free of them
  bool coils_off = true;     // every coil current at zero

  bool compensation_active = false;  // control runs ISOLATE's acceleration feed-forward

  // The run started by the current CALIBRATE command; main resets it to
  // kRunning when a run starts so that an old result never completes a new run.
  CalibrationProgress calibration = CalibrationProgress::kIdle;
  std::string calibration_detail;  // why it aborted

  // From the FaultMonitor.
  bool loop_running = true;        // sensing, control and allocation streams all fresh
  std::string loop_idle_reason;    // which are not, when not
  bool controllable = true;        // the healthy coils span all six wrenches
  bool fault_active = false;       // a condition that orders an emergency lock holds
  std::string fault_reason;
};

}  // namespace mvip::health
