#include "mvip/allocation/allocation_node.hpp"

#include "mvip/bus/topics.hpp"

namespace mvip::allocation {

AllocationNode::AllocationNode(const runtime::NodeContext& ctx, const AllocationStageConfig& config)
    : name_(ctx.instance_name),
      stage_(ctx.platform, config),
      status_(stage_),
      mode_(ctx.participant, bus::topics::kModeState),
      loop_(ctx, {bus::topics::kWrenchCommand, bus::topics::kCoilCurrents, bus::topics::kCoilCurrentsMonitor}, *this) {}

void AllocationNode::poll(std::uint64_t) {
  if (const auto* state = mode_.take()) stage_.set_mode_state(*state);
}

bool AllocationNode::step(const msg::WrenchCommand& command, std::uint64_t now_ns, msg::CoilCurrents& out) {
  const auto outcome = stage_.allocate(command, now_ns, out);
  return outcome == CommandOutcome::kAllocated || outcome == CommandOutcome::kZeroLocked;
}

void AllocationNode::publish_status(std::uint64_t) { status_.publish(stage_); }

void AllocationNode::report(std::uint64_t now_ns, runtime::LoopReport& report) {
  const AllocationStage& s = status_.latest();
  const auto assessment = s.assess(now_ns);
  report.health().set_state(assessment.state, assessment.detail);
  report.health().set_mode(s.mode());
  report.health().set_coil_health(static_cast<std::uint8_t>(s.healthy().to_ulong()));
}

}  // namespace mvip::allocation
