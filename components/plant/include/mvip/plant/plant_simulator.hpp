// The simulated hardware as one DDS-free object: PlantModel + SensorModel,
// advanced one loop period per SensorFrame, with the mechanical lock that
// follows the mode, the coil drivers' hardware watchdog, scheduled fault
// injection and the events and status the plant component reports.
// Single-threaded: the pacer's thread owns it. See docs/components/plant.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/core/plant_model.hpp"
#include "mvip/core/sensor_model.hpp"
#include "mvip/plant/fault_spec.hpp"

namespace mvip::plant {

// HealthStatus.fault_bits of the plant.
inline constexpr std::uint32_t kFaultWatchdog = 1u << 0;  // coils zeroed and lock engaged by the watchdog
inline constexpr std::uint32_t kFaultContact = 1u << 1;   // hit an end stop since the last release
inline constexpr std::uint32_t kFaultInjected = 1u << 2;  // an injected coil or sensor fault is active

// Event codes (docs/icd.md; 510 and 600 are the plant's own).
inline constexpr std::uint32_t kEventWatchdog = 400;       // critical, text starts with "watchdog"
inline constexpr std::uint32_t kEventContact = 510;        // error, end-stop contact
inline constexpr std::uint32_t kEventFaultInjected = 600;  // warning, a scheduled fault became active

// LOCKING: the clamps close only once the floater has been inside their
// capture window around the centre, in pose and in velocity relative to the
// stator, continuously for dwell_s: closing them off centre or on a floater
// still moving relative to the stator would strike it. The mode manager sees
// them closed and orders LOCKED, and the coils go off (docs/operations.md,
// "LOCK sequence"). The window is far above the closed-loop noise at the
// centre (< 5 um, < 0.02 mm/s), and wide enough for a floater that follows a
// stator shaken at the worst case to within a few per cent; a tenth of that
// stator's 52 mm/s, and the dwell longer than a pass of a 3 Hz swing through
// 0.2 mm, keep the clamps off a floater that streaks past the centre.
struct ClampCapture {
  double position_m = 0.2e-3;    // every translation, relative to the stator
  double angle_rad = 2e-3;       // every rotation
  double velocity_mps = 5e-3;    // every translational rate: a tenth of the worst-case stator speed
  double rate_radps = 10e-3;     // every Euler-angle rate
  double dwell_s = 0.2;          // continuously inside before the clamps close
};

struct PlantSimulatorConfig {
  double watchdog_timeout_s = 0.020;  // no CoilCurrents this long while levitated -> trip
  ClampCapture capture{};
  std::string excitation = "none";    // core::make_excitation grammar
  std::optional<bool> gravity;        // overrides PlatformConfig::gravity_on when set
  std::uint64_t seed = 1;             // sensor noise
  std::uint32_t source_id = 1;        // SensorFrame.source_id
  std::vector<ScheduledFault> faults;
};

struct PlantStatus {
  double time_s = 0.0;
  std::uint64_t frames = 0;
  bool locked = true;
  bool lifted_off = false;      // free and touching no end stop
  bool watchdog_tripped = false;
  std::uint64_t contacts = 0;   // contact events since start
  std::uint8_t coil_health_mask = 0xFF;
  std::uint32_t fault_bits = 0;
  core::Pose relative{};        // true floater pose relative to the stator
};

// One line for HealthStatus.detail (never longer than msg::kDetailMax).
std::string summary(const PlantStatus& status);

class PlantSimulator {
 public:
  // Throws std::invalid_argument on a bad excitation spec, watchdog timeout or
  // fault (naming it), before any state is built.
  PlantSimulator(const core::PlatformConfig& platform, const PlantSimulatorConfig& config);

  // Advances one loop period with the currents last applied, then samples the
  // sensors. seq counts from 1; stamp_ns is left 0 for the publisher to set.
  msg::SensorFrame next_frame();
  // Latest coil currents (held until the next call; ignored while the watchdog
  // holds the coils off). Throws std::invalid_argument on non-finite currents.
  void apply(const msg::CoilCurrents& currents);
  // LOCKED / EMERGENCY_LOCKED engage the lock (and re-arm a tripped watchdog);
  // LOCKING keeps it as it is and engages it once the floater is inside the
  // capture envelope; any other mode releases it unless the watchdog tripped.
  void set_mode(msg::Mode mode);

  PlantStatus status() const;
  core::PlantState truth() const { return model_.state(); }
  // Moves the events raised since the last call to `out` (seq, stamp, source unset).
  void take_events(std::vector<msg::Event>& out);

  double period_s() const { return period_s_; }
  double time_s() const { return static_cast<double>(frames_) * period_s_; }

 private:
  void engage_lock();
  void capture_if_held(const core::PlantState& truth);
  void apply_due_faults();
  void check_watchdog();
  void collect_contacts();
  void raise(msg::Severity severity, std::uint32_t code, std::string text);

  double period_s_;
  std::uint64_t watchdog_frames_;
  ClampCapture capture_;
  core::PlantModel model_;
  core::SensorModel sensors_;
  std::vector<ScheduledFault> schedule_;  // sorted by time
  std::size_t next_fault_ = 0;
  std::uint32_t source_id_;
  std::uint64_t frames_ = 0;
  std::uint64_t last_command_frame_ = 0;
  bool locked_ = false;  // mirrors the model's lock (cheaper than state())
  bool capturing_ = false;  // LOCKING: close the clamps once held in the window
  std::uint64_t dwell_frames_;
  std::uint64_t inside_frames_ = 0;  // consecutive frames inside the capture window
  bool watchdog_tripped_ = false;
  bool contact_since_release_ = false;
  bool sensor_fault_active_ = false;
  std::uint64_t contacts_ = 0;
  core::CoilMask coil_health_ = core::all_coils_healthy();
  std::vector<msg::Event> events_;
};

}  // namespace mvip::plant
