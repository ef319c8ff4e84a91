#include "mvip/calibration/calibration_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::calibration {

// Event code of an aborted calibration run (docs/icd.md, "Event codes").
inline constexpr std::uint32_t kCalibrationAbortedCode = 800;

CalibrationNode::CalibrationNode(const runtime::NodeContext& ctx, const CalibrationConfig& config)
    : participant_(ctx.participant),
      name_(ctx.instance_name),
      run_(ctx.platform, config),
      result_writer_(ctx.participant.create_writer(bus::topics::kCalibrationResult)),
      event_writer_(ctx.participant.create_writer(bus::topics::kEvent)),
      health_(ctx.participant, ctx.instance_name),
      mode_reader_(ctx.participant.create_reader(bus::topics::kModeState)) {
  mode_states_.reserve(256);  // take() appends at most 256: no allocation in the callbacks
  commands_.reserve(256);
  estimates_.reserve(256);
  due_.reserve(64);
  // Mode first: a transient-local ModeState already there applies before the first estimate.
  mode_reader_->on_data_available([this] { process_pending_mode_states(); });
  process_pending_mode_states();
}

// Main thread. Created outside the mutex: a callback may fire at once and take it.
void CalibrationNode::open_loop_readers(std::uint64_t now_ns) {
  command_reader_ = participant_.create_reader(bus::topics::kWrenchCommand);
  estimate_reader_ = participant_.create_reader(bus::topics::kStateEstimate);
  std::uint64_t seen_ns = 0;
  {
    std::lock_guard lock(mutex_);
    readers_opened_ns_ = now_ns;
    first_estimate_seen_ = false;
    seen_ns = std::min(now_ns, calibrate_seen_ns_);
  }
  command_reader_->on_data_available([this, r = command_reader_.get()] { take_commands(*r); });
  estimate_reader_->on_data_available([this, r = estimate_reader_.get()] { take_estimates(*r); });
  spdlog::info("{}: CALIBRATE: loop readers open ({:.1f} ms after the mode state)", name_,
               1e-6 * static_cast<double>(now_ns - seen_ns));
}

// Main thread, without the mutex: deleting a reader waits for its running
// callback, which needs the mutex.
void CalibrationNode::close_loop_readers() {
  auto commands = std::move(command_reader_);
  auto estimates = std::move(estimate_reader_);
  commands.reset();
  estimates.reset();
  std::lock_guard lock(mutex_);
  delay_line_.clear();  // the next run pairs only its own frames
  spdlog::info("{}: left CALIBRATE: loop readers closed", name_);
}

void CalibrationNode::process_pending_mode_states() {
  std::lock_guard lock(mutex_);
  mode_states_.clear();
  mode_reader_->take_data(mode_states_);
  // Only the mode manager's, in sequence (runtime::InputFilter, docs/icd.md).
  std::erase_if(mode_states_, [this](const msg::ModeState& s) { return !mode_filter_.admit(s); });
  for (const auto& s : mode_states_) run_.on_mode_state(s);  // every one: no CALIBRATE entry is missed
  if (mode_states_.empty()) return;
  const msg::Mode mode = mode_states_.back().mode;
  if (mode == msg::Mode::kCalibrate && mode_ != msg::Mode::kCalibrate) calibrate_seen_ns_ = runtime::monotonic_ns();
  mode_ = mode;
}

void CalibrationNode::process_pending_commands() {
  if (command_reader_) take_commands(*command_reader_);
}

void CalibrationNode::process_pending_estimates() {
  if (estimate_reader_) take_estimates(*estimate_reader_);
}

void CalibrationNode::take_commands(CommandReader& reader) {
  std::lock_guard lock(mutex_);
  commands_.clear();
  reader.take_data(commands_);
  for (const auto& c : commands_) run_.on_command(c);
}

void CalibrationNode::take_estimates(EstimateReader& reader) {
  std::lock_guard lock(mutex_);
  estimates_.clear();
  reader.take_data(estimates_);
  if (!first_estimate_seen_ && !estimates_.empty()) {  // how long matching took, once per run
    first_estimate_seen_ = true;
    spdlog::info("{}: first estimate {:.1f} ms after the loop readers opened", name_,
                 1e-6 * static_cast<double>(runtime::monotonic_ns() - readers_opened_ns_));
  }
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
  bool calibrating = false;
  {
    std::lock_guard lock(mutex_);
    calibrating = mode_ == msg::Mode::kCalibrate;
  }
  if (calibrating && !loop_readers_open()) open_loop_readers(now_ns);
  if (!calibrating && loop_readers_open()) close_loop_readers();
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
