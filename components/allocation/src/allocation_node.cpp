#include "mvip/allocation/allocation_node.hpp"

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::allocation {

AllocationNode::AllocationNode(const runtime::NodeContext& ctx, const AllocationStageConfig& config)
    : name_(ctx.instance_name),
      stage_(ctx.platform, config),
      loop_(static_cast<std::uint64_t>(1e9 / ctx.platform.control.loop_rate_hz)),
      writer_(ctx.participant.create_writer(bus::topics::kCoilCurrents)),
      monitor_writer_(ctx.participant.create_writer(bus::topics::kCoilCurrentsMonitor)),
      health_(ctx.participant, ctx.instance_name),
      mode_reader_(ctx.participant.create_reader(bus::topics::kModeState)),
      command_reader_(ctx.participant.create_reader(bus::topics::kWrenchCommand)) {
  commands_.reserve(256);  // take() appends at most 256: no allocation in the callback
  mode_states_.reserve(256);
  // Mode first: a transient-local ModeState already there applies before the first command.
  mode_reader_->on_data_available([this] { process_pending_mode_states(); });
  process_pending_mode_states();
  command_reader_->on_data_available([this] { process_pending_commands(); });
}

void AllocationNode::process_pending_mode_states() {
  std::lock_guard lock(mutex_);
  mode_states_.clear();
  mode_reader_->take_data(mode_states_);
  if (!mode_states_.empty()) stage_.set_mode_state(mode_states_.back());
}

void AllocationNode::process_pending_commands() {
  std::lock_guard lock(mutex_);
  commands_.clear();
  command_reader_->take_data(commands_);
  for (const auto& command : commands_) {
    if (resend_.answer_repeat(command.seq, *writer_, currents_)) continue;
    const auto outcome = stage_.allocate(command, runtime::monotonic_ns(), currents_);
    if (outcome != CommandOutcome::kAllocated && outcome != CommandOutcome::kZeroLocked) continue;
    writer_->write(currents_);
    if (++outputs_ % 20 == 0) monitor_writer_->write(currents_);
    resend_.answered(command.seq);
    loop_.record(command.stamp_ns, runtime::monotonic_ns());
  }
}

void AllocationNode::housekeeping(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  const auto assessment = stage_.assess(now_ns);
  health_.set_state(assessment.state, assessment.detail);
  health_.set_mode(stage_.mode());
  health_.set_coil_health(static_cast<std::uint8_t>(stage_.healthy().to_ulong()));
  health_.set_loop(loop_.snapshot());
  health_.tick(now_ns);
}

void AllocationNode::stop(std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  health_.report_stopping(now_ns);
}

}  // namespace mvip::allocation
