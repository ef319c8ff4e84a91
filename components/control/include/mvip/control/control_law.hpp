// StateEstimate (+ the latest ModeState, CalibrationResult, CoilCurrents) ->
// WrenchCommand and decimated PlatformTelemetry: the control component's
// logic, DDS-free (docs/components/control.md).
//
// Per estimate, by the latest ModeState's mode:
//   LOCKED, EMERGENCY_LOCKED (and before any ModeState): zero wrench; the
//     loops are re-armed so the first floating step starts bumpless.
//   LEVITATE, LOCKING, CALIBRATE: PlatformController in kLevitate (no
//     acceleration compensation); ISOLATE: kIsolate.
// Setpoint: the centre; in ISOLATE the SetpointProgram (centre, an offset or the
// 6 mm circle); in CALIBRATE the centre plus a small sweep-sine (CalibrationSweep).
// The loops' F_T' goes through FeedbackLinearisation (cable + gravity of the
// platform) to the commanded F_C.
// LOCKING returns the setpoint to the centre at a bounded rate. A
// stator-following feed-forward (LockApproach) makes the floater move with
// the stator when it is released (fading out over the lift-off's first
// core::kLiftOffFollowFadeS, so ISOLATE and CALIBRATE fly free of the stator)
// and again before the clamps close in LOCKING, so that neither releasing nor
// clamping a floater against a moving stator kicks it. Every locked step resets the running
// state (loops, setpoint program, sweep, LockApproach): LEVITATE after any
// number of cycles starts like the first. An applied rectification is
// calibration data and is kept across cycles.
#pragma once

#include <cstdint>
#include <string>

#include "mvip/bus/messages.hpp"
#include "mvip/control/calibration_excitation.hpp"
#include "mvip/control/calibration_sweep.hpp"
#include "mvip/control/lock_approach.hpp"
#include "mvip/control/setpoint_program.hpp"
#include "mvip/core/feedback_linearisation.hpp"
#include "mvip/core/platform_config.hpp"
#include "mvip/core/platform_controller.hpp"

namespace mvip::control {

// One coil's resistance: power = sum I_i^2 * this (6.85 ohm per winding
// set, four in parallel per coil).
inline constexpr double kCoilResistanceOhm = 6.85 / 4.0;

struct ControlLawConfig {
  double telemetry_rate_hz = 50.0;       // PlatformTelemetry decimation
  double max_rectification_condition = 100.0;  // cond(R_rt) above this is refused
  std::uint64_t restart_window = 2000;   // seq drop (estimates) taken as a sensing restart
  SweepConfig sweep{};                   // CALIBRATE setpoint
  ExcitationConfig excitation{};         // CALIBRATE wrench chirp on top of it
  SetpointSpec setpoint{};               // ISOLATE setpoint program (centre by default)
  LockApproachConfig approach{};         // lift-off and LOCKING rate limits
};

enum class StepOutcome { kCommanded, kZeroLocked, kIgnored, kRejected };

struct ControlCounters {
  std::uint64_t commanded = 0;
  std::uint64_t zero_locked = 0;
  std::uint64_t ignored = 0;   // repeated or older seq
  std::uint64_t rejected = 0;  // non-finite estimate
  std::uint64_t restarts = 0;
  std::uint64_t rectifications_applied = 0;
  std::uint64_t rectifications_refused = 0;
};

struct ControlHealth {
  msg::ComponentState state = msg::ComponentState::kStarting;
  std::string detail;
};

struct RectificationOutcome {
  bool applied = false;
  std::string reason;  // why it was refused (empty when applied)
};

class ControlLaw {
 public:
  // Throws std::invalid_argument naming the parameter (gains, mass, cable,
  // telemetry rate, condition bound, sweep).
  explicit ControlLaw(const core::PlatformConfig& platform, const ControlLawConfig& config = {});

  void set_mode_state(const msg::ModeState& state);
  void set_coil_currents(const msg::CoilCurrents& currents) { currents_ = currents.current; }
  // Applies R_rt of a converged, finite, well-conditioned result; otherwise
  // leaves the current rectification and says why.
  RectificationOutcome apply_calibration(const msg::CalibrationResult& result);

  // Hot path, no allocation. `out` is written only for kCommanded and
  // kZeroLocked; now_ns stamps it.
  StepOutcome step(const msg::StateEstimate& estimate, std::uint64_t now_ns, msg::WrenchCommand& out);

  // After a step: true (and `out` filled from that step) when a telemetry
  // sample is due, at telemetry_rate_hz on the estimates' stamps.
  bool take_telemetry(const msg::LoopStatistics& loop, msg::PlatformTelemetry& out);

  // STARTING before the first estimate or ModeState; DEGRADED while the
  // last estimate was rejected; NOMINAL otherwise.
  ControlHealth assess() const;

  msg::Mode mode() const { return mode_; }
  std::uint8_t coil_health_mask() const { return coil_mask_; }
  bool mode_known() const { return mode_known_; }
  const ControlCounters& counters() const { return counters_; }
  const core::PlatformController& controller() const { return controller_; }
  const char* last_rejection() const { return last_rejection_; }
  const LockApproach& approach() const { return approach_; }

 private:
  bool accept_seq(std::uint64_t seq);
  void reset_running_state();
  bool last_step_rejected_ = false;
  core::Pose setpoint_at(std::uint64_t stamp_ns);
  double calibration_time_s(std::uint64_t frame_ns) const;
  void schedule_telemetry(std::uint64_t stamp_ns);

  core::PlatformController controller_;
  core::FeedbackLinearisation linearisation_;
  SetpointProgram setpoints_;
  CalibrationSweep sweep_;
  CalibrationExcitation excitation_;
  LockApproach approach_;
  ControlLawConfig config_;
  double mass_kg_;
  std::uint64_t telemetry_period_ns_;
  std::uint64_t frame_period_ns_;  // one sensor frame: the setpoints' clock

  msg::Mode mode_ = msg::Mode::kLocked;
  bool mode_known_ = false;
  std::uint8_t coil_mask_ = 0xFF;
  bool armed_ = false;  // loops reset since the last locked step
  std::uint64_t sweep_start_ns_ = 0;
  bool sweeping_ = false;

  bool have_seq_ = false;
  std::uint64_t last_seq_ = 0;
  std::uint64_t seq_ = 0;
  const char* last_rejection_ = "";
  ControlCounters counters_;

  core::Vec8 currents_ = core::Vec8::Zero();
  msg::StateEstimate last_estimate_;
  msg::WrenchCommand last_command_;
  bool telemetry_pending_ = false;
  bool telemetry_scheduled_ = false;
  std::uint64_t next_telemetry_ns_ = 0;
  std::uint64_t telemetry_seq_ = 0;
};

}  // namespace mvip::control
