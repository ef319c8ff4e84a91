#include "mvip/health/startup_survey.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mvip::health {

using msg::Mode;

namespace {

std::string safety_text(const std::optional<msg::SafetyState>& s) {
  return s ? msg::describe(*s) : std::string("no SafetyState");
}

std::string evidence_text(const StartupEvidence& e, double waited_s) {
  std::string text = waited_s > 0.0 ? "start after " + std::to_string(static_cast<int>(std::lround(waited_s))) +
                                           " s without all inputs: "
                                     : "start: ";
  text += safety_text(e.safety);
  text += std::string("; control ") + (e.control_mode ? msg::to_string(*e.control_mode) : "not heard");
  text += std::string("; loop ") + (e.loop_heard ? "heard" : "not heard");
  if (e.offset_m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, ", |pos| %.3f mm", *e.offset_m * 1e3);
    text += buf;
  }
  return text;
}

}  // namespace

StartFinding choose_start(const StartupEvidence& e, double waited_s) {
  StartFinding f;
  std::string why;
  if (e.fault) {
    f.mode = Mode::kEmergencyLocked;
    why = "fault: " + *e.fault;
  } else if (e.safety && e.safety->clamps_engaged) {
    f.mode = Mode::kLocked;
  } else if (e.loop_heard && e.controllable) {
    // Floating, or the clamps unknown: LOCKING closes them only at the centre.
    f.mode = Mode::kLocking;
  } else {
    f.mode = Mode::kEmergencyLocked;
    why = e.loop_heard ? "healthy coils cannot produce all six wrench directions" : "no control loop heard";
  }
  f.severity = f.mode == Mode::kLocked && waited_s == 0.0 ? msg::Severity::kInfo : msg::Severity::kWarning;
  if (f.mode == Mode::kEmergencyLocked) f.severity = msg::Severity::kCritical;
  f.reason = why;
  f.text = evidence_text(e, waited_s) + " -> " + msg::to_string(f.mode) + (why.empty() ? "" : " (" + why + ")");
  if (f.text.size() > msg::kEventTextMax) f.text.resize(msg::kEventTextMax);
  return f;
}

StartupSurvey::StartupSurvey(double wait_s, std::uint64_t start_ns) : wait_s_(wait_s), start_ns_(start_ns) {
  if (!std::isfinite(wait_s) || wait_s <= 0.0) {
    throw std::invalid_argument("StartupSurvey: wait_s must be finite and > 0 (got " + std::to_string(wait_s) + ")");
  }
}

std::optional<StartFinding> StartupSurvey::decide(const StartupEvidence& e, std::uint64_t now_ns) {
  if (decided_) return std::nullopt;
  const bool complete = e.safety && e.control_mode && e.loop_heard;
  const double elapsed_s = now_ns > start_ns_ ? static_cast<double>(now_ns - start_ns_) * 1e-9 : 0.0;
  if (!complete && elapsed_s < wait_s_) return std::nullopt;
  decided_ = true;
  return choose_start(e, complete ? 0.0 : wait_s_);
}

}  // namespace mvip::health
