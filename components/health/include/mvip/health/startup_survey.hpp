// What a starting mode manager does before it says anything: learn the
// platform's real state (docs/operations.md, "Mode manager start and
// restart"). A health process may start over a floating platform (it was
// killed or crashed during ISOLATE and the launcher restarted it), so it
// publishes no ModeState until it has the plant's SafetyState, control's mode
// (its WrenchCommand) and the loop, or until wait_s has passed; then it starts
//   LOCKED            clamps engaged (and no fault),
//   LOCKING           clamps open (or not known) with a controllable loop
//                     heard and no fault: control brings the floater to the
//                     centre and the clamps close there, never off centre,
//   EMERGENCY_LOCKED  a fault holds (FDIR), or the platform floats with no
//                     loop heard or too few coils: nothing could centre it.
// and says in event 110 what it found. DDS-free, no clock.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "mvip/bus/messages.hpp"

namespace mvip::health {

// Event code of the start finding (docs/icd.md event codes).
inline constexpr std::uint32_t kStartFindingEvent = 110;

struct StartupEvidence {
  std::optional<msg::SafetyState> safety;   // the plant's (or the drivers') latest
  std::optional<msg::Mode> control_mode;    // the mode of control's latest WrenchCommand
  bool loop_heard = false;                  // FDIR hears all three loop streams
  bool controllable = true;                 // the healthy coils span all six wrenches
  std::optional<std::string> fault;         // FDIR's emergency-lock reason, if one holds
  std::optional<double> offset_m;           // largest |translation| of the latest valid estimate
};

struct StartFinding {
  msg::Mode mode = msg::Mode::kLocked;      // LOCKED, LOCKING or EMERGENCY_LOCKED
  msg::Severity severity = msg::Severity::kInfo;
  std::string text;                         // event 110, within msg::kEventTextMax
  std::string reason;                       // why EMERGENCY_LOCKED (empty otherwise)
};

// The start mode for `e`; `waited_s` > 0 names the bound that ran out.
StartFinding choose_start(const StartupEvidence& e, double waited_s = 0.0);

class StartupSurvey {
 public:
  // Throws std::invalid_argument unless wait_s is finite and > 0.
  StartupSurvey(double wait_s, std::uint64_t start_ns);

  // Empty while the evidence is incomplete and wait_s has not passed since
  // start; then the finding, once (empty again afterwards).
  std::optional<StartFinding> decide(const StartupEvidence& e, std::uint64_t now_ns);
  bool decided() const { return decided_; }

 private:
  double wait_s_;
  std::uint64_t start_ns_;
  bool decided_ = false;
};

}  // namespace mvip::health
