#include "mvip/calibration/calibration_node.hpp"

#include <spdlog/spdlog.h>

#include "mvip/bus/topics.hpp"

namespace mvip::calibration {

// Event code of an aborted calibration run (docs/icd.md, "Event codes").
inline constexpr std::uint32_t kCalibrationAbortedCode = 800;

CalibrationNode::CalibrationNode(const runtime::NodeContext& ctx, const CalibrationConfig& config)
    : name_(ctx.instance_name),
      run_(ctx.platform, config),
      result_writer_(ctx.participant.create_writer(bus::topics::kCalibrationResult)),
      event_writer_(ctx.participant.create_writer(bus::topics::kEvent)),
      health_(ctx.participant, ctx.instance_name),
      mode_reader_(ctx.participant.create_reader(bus::topics::kModeState)),
      command_reader_(ctx.participant.create_reader(bus::topics::kWrenchCommand)),
      estimate_reader_(ctx.participant.create_reader(bus::topics::kStateEstimate)) {
  mode_states_.reserve(256);  // take() appends at most 256: no allocation in the callbacks
  commands_.reserve(256);
  estimates_.reserve(256);
  due_.reserve(64);
  // Mode first: a transient-local ModeState already there applies before the first estimate.
  mode_reader_->on_data_available([this] { process_pending_mode_states(); });
  process_pending_mode_states();
  command_reader_->on_data_available([this] { process_pending_commands(); });
  estimate_reader_->on_data_available([this] { process_pending_estimates(); });
}

void CalibrationNode::process_pending_mode_states() {
  std::lock_guard lock(mutex_);
  mode_states_.clear();
  mode_reader_->take_data(mode_states_);
  for (const auto& s : mode_states_) run_.on_mode_state(s);  // every one: no CALIBRATE entry is missed
  if (!mode_states_.empty()) mode_ = mode_states_.back().mode;
}

void CalibrationNode::process_pending_commands() {
  std::lock_guard lock(mutex_);
  commands_.clear();
  command_reader_->take_data(commands_);
  for (const auto& c : commands_) run_.on_command(c);
}

void CalibrationNode::process_pending_estimates() {
  std::lock_guard lock(mutex_);
  estimates_.clear();
  estimate_reader_->take_data(estimates_);
  for (const auto& e : estimates_) {
    due_.clear();
    delay_line_.push(e, due_);
    for (const auto& d : due_) {
      if (const auto outcome = run_.on_estimate(d)) publish(*outcome);
    }
  }
}

void CalibrationNode::publish(const RunOutcome& outcome) {
  result_writer_->write(outcome.result);
  if (outcome.result.converged) {
    spdlog::info("{}: calibration run {} converged", name_, outcome.result.run_id);
    return;
  }
  msg::Event e;
  e.seq = ++event_seq_;
  e.stamp_ns = outcome.result.stamp_ns;
  e.severity = msg::Severity::kWarning;
  e.source = name_.substr(0, msg::kEventSourceMax);
  e.code = kCalibrationAbortedCode;
  e.text = abort_event_text(outcome).substr(0, msg::kEventTextMax);
  spdlog::warn("{}: event {} {}", name_, e.code, e.text);
  event_writer_->write(e);
}

void CalibrationNode::housekeeping(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  const auto assessment = run_.assess();
  health_.set_state(assessment.state, assessment.detail.substr(0, msg::kDetailMax));
  health_.set_mode(mode_);
  health_.tick(now_ns);
}

void CalibrationNode::stop(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  health_.report_stopping(now_ns);
}

}  // namespace mvip::calibration
