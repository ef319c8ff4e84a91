#include "mvip/control/control_node.hpp"

#include <spdlog/spdlog.h>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::control {
namespace {

std::uint64_t loop_period_ns(const core::PlatformConfig& p) {
  return static_cast<std::uint64_t>(1e9 / p.control.loop_rate_hz);
}

}  // namespace

ControlNode::ControlNode(const runtime::NodeContext& ctx, const ControlLawConfig& config,
                         const SupervisorWatchConfig& supervisor)
    : name_(ctx.instance_name),
      law_(ctx.platform, config),
      supervisor_(supervisor),
      loop_(loop_period_ns(ctx.platform)),
      command_writer_(ctx.participant.create_writer(bus::topics::kWrenchCommand)),
      monitor_writer_(ctx.participant.create_writer(bus::topics::kWrenchCommandMonitor)),
      telemetry_writer_(ctx.participant.create_writer(bus::topics::kPlatformTelemetry)),
      health_(ctx.participant, ctx.instance_name),
      mode_reader_(ctx.participant.create_reader(bus::topics::kModeState)),
      calibration_reader_(ctx.participant.create_reader(bus::topics::kCalibrationResult)),
      currents_reader_(ctx.participant.create_reader(bus::topics::kCoilCurrents)),
      estimate_reader_(ctx.participant.create_reader(bus::topics::kStateEstimate)) {
  // take() appends at most 256: no allocation in the 2 kHz callbacks.
  estimates_.reserve(256);
  currents_.reserve(256);
  mode_states_.reserve(16);
  mode_reader_->on_data_available([this] { process_pending_mode_states(); });
  calibration_reader_->on_data_available([this] { process_pending_calibrations(); });
  currents_reader_->on_data_available([this] { process_pending_currents(); });
  estimate_reader_->on_data_available([this] { process_pending_estimates(); });
}

void ControlNode::process_pending_estimates() {
  std::lock_guard lock(mutex_);
  apply_latest_currents();
  estimates_.clear();
  estimate_reader_->take_data(estimates_);
  for (const auto& estimate : estimates_) {
    if (resend_.answer_repeat(estimate.seq, *command_writer_, command_)) continue;
    const auto outcome = law_.step(estimate, runtime::monotonic_ns(), command_);
    if (outcome != StepOutcome::kCommanded && outcome != StepOutcome::kZeroLocked) continue;
    command_writer_->write(command_);
    if (++outputs_ % 20 == 0) monitor_writer_->write(command_);
    resend_.answered(estimate.seq);
    loop_.record(estimate.stamp_ns, runtime::monotonic_ns());
    // After the command, so telemetry never delays the loop's output. The
    // loop statistics are the housekeeping snapshot (<= 10 ms old): taking
    // one here would sort and allocate in the 2 kHz callback.
    if (law_.take_telemetry(loop_snapshot_, telemetry_)) telemetry_writer_->write(telemetry_);
  }
}

void ControlNode::process_pending_mode_states() {
  std::lock_guard lock(mutex_);
  mode_states_.clear();
  mode_reader_->take_data(mode_states_);
  for (const auto& state : mode_states_) {
    if (state.mode != law_.mode() || !law_.mode_known()) {
      spdlog::info("{}: mode {}", name_, msg::to_string(state.mode));
    }
    law_.set_mode_state(state);
    supervisor_.heard(state, runtime::monotonic_ns());
  }
}

void ControlNode::process_pending_calibrations() {
  std::vector<msg::CalibrationResult> results;  // rare, not the hot path
  calibration_reader_->take_data(results);
  std::lock_guard lock(mutex_);
  for (const auto& result : results) {
    const auto outcome = law_.apply_calibration(result);
    if (outcome.applied) {
      spdlog::info("{}: rectification of calibration run {} applied", name_, result.run_id);
    } else {
      spdlog::warn("{}: rectification ignored: {}", name_, outcome.reason);
    }
  }
}

void ControlNode::process_pending_currents() {
  std::lock_guard lock(currents_mutex_);
  currents_.clear();
  currents_reader_->take_data(currents_);
  if (!currents_.empty()) latest_currents_ = currents_.back();
}

// Under mutex_: hands the latest currents (telemetry, power) to the law.
void ControlNode::apply_latest_currents() {
  std::lock_guard lock(currents_mutex_);
  if (latest_currents_) law_.set_coil_currents(*latest_currents_);
  latest_currents_.reset();
}

void ControlNode::housekeeping(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  if (const auto locked = supervisor_.check(now_ns)) {
    spdlog::error("{}: no ModeState for {:.0f} ms: mode manager lost, EMERGENCY_LOCKED (zero wrench)", name_,
                  supervisor_.silence_ms());
    law_.set_mode_state(*locked);
  }
  const auto assessment = law_.assess();
  health_.set_state(assessment.state, assessment.detail);
  if (supervisor_.silent()) health_.set_state(msg::ComponentState::kDegraded, "supervisor silent: EMERGENCY_LOCKED");
  health_.set_mode(law_.mode());
  health_.set_coil_health(law_.coil_health_mask());
  loop_snapshot_ = loop_.snapshot();
  health_.set_loop(loop_snapshot_);
  health_.tick(now_ns);
}

void ControlNode::stop(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  health_.report_stopping(now_ns);
}

}  // namespace mvip::control
