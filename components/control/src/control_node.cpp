#include "mvip/control/control_node.hpp"

#include <spdlog/spdlog.h>

#include "mvip/bus/topics.hpp"

namespace mvip::control {

ControlNode::ControlNode(const runtime::NodeContext& ctx, const ControlLawConfig& config,
                         const SupervisorWatchConfig& supervisor)
    : name_(ctx.instance_name),
      law_(ctx.platform, config),
      supervisor_(supervisor),
      status_(Status{law_, supervisor_}),
      telemetry_out_(ctx.participant, bus::topics::kPlatformTelemetry),
      mode_(ctx.participant, bus::topics::kModeState),
      calibration_(ctx.participant, bus::topics::kCalibrationResult),
      // The currents only go into the 50 Hz telemetry: the 100 Hz monitor
      // decimation is enough, and reading the 2 kHz topic cost ~6.6 % of a core.
      currents_(ctx.participant, bus::topics::kCoilCurrentsMonitor),
      loop_(ctx, {bus::topics::kStateEstimate, bus::topics::kWrenchCommand, bus::topics::kWrenchCommandMonitor}, *this) {}

void ControlNode::poll(std::uint64_t now_ns) {
  if (const auto* state = mode_.take()) {
    law_.set_mode_state(*state);
    supervisor_.heard(*state, now_ns);
  }
  if (const auto locked = supervisor_.check(now_ns)) law_.set_mode_state(*locked);
  if (const auto* currents = currents_.take()) law_.set_coil_currents(*currents);
  // Rare (once per calibration run): the law's outcome text is the one
  // allocation the loop thread may make; the text is moved, not copied, to
  // housekeeping, which logs it.
  if (const auto* result = calibration_.take()) {
    calibration_outcomes_.push(CalibrationOutcome{result->run_id, law_.apply_calibration(*result)});
  }
}

bool ControlNode::step(const msg::StateEstimate& estimate, std::uint64_t now_ns, msg::WrenchCommand& out) {
  const auto outcome = law_.step(estimate, now_ns, out);
  return outcome == StepOutcome::kCommanded || outcome == StepOutcome::kZeroLocked;
}

// After the command left, so telemetry never delays the loop's output. The
// loop statistics are filled in by housekeeping, which writes the sample.
void ControlNode::after_output(const msg::WrenchCommand&) {
  if (law_.take_telemetry(msg::LoopStatistics{}, telemetry_)) telemetry_out_.post(telemetry_);
}

void ControlNode::publish_status(std::uint64_t) { status_.publish(Status{law_, supervisor_}); }

void ControlNode::log_changes(const Status& s) {
  if (s.law.mode_known() && (!logged_mode_known_ || s.law.mode() != logged_mode_)) {
    spdlog::info("{}: mode {}", name_, msg::to_string(s.law.mode()));
    logged_mode_known_ = true;
    logged_mode_ = s.law.mode();
  }
  if (s.supervisor.silent() && !logged_silent_) {
    spdlog::error("{}: no ModeState for {:.0f} ms: mode manager lost, EMERGENCY_LOCKED (zero wrench)", name_,
                  s.supervisor.silence_ms());
  }
  logged_silent_ = s.supervisor.silent();
  CalibrationOutcome c;
  while (calibration_outcomes_.pop(c)) {
    if (c.outcome.applied) spdlog::info("{}: rectification of calibration run {} applied", name_, c.run_id);
    else spdlog::warn("{}: rectification ignored: {}", name_, c.outcome.reason);
  }
}

void ControlNode::report(std::uint64_t now_ns, runtime::LoopReport& report) {
  (void)now_ns;
  const Status& s = status_.latest();
  log_changes(s);
  telemetry_out_.flush([&](msg::PlatformTelemetry& t) { t.loop = report.last_loop(); });
  auto& health = report.health();
  const auto assessment = s.law.assess();
  health.set_state(assessment.state, assessment.detail);
  if (s.supervisor.silent()) health.set_state(msg::ComponentState::kDegraded, "supervisor silent: EMERGENCY_LOCKED");
  health.set_mode(s.law.mode());
  health.set_coil_health(s.law.coil_health_mask());
}

}  // namespace mvip::control
