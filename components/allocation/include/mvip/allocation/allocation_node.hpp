// The allocation component on the bus: mvip/wrench_command (+ the newest
// mvip/mode_state) -> AllocationStage -> mvip/coil_currents (+
// mvip/monitor/coil_currents at 100 Hz), as a runtime::LoopRunner stage:
// the stage runs on the loop thread only, the mode state reaches it through
// a wait-free mailbox, and housekeeping assesses health from a copy of the
// stage that the loop thread publishes at 100 Hz (runtime/loop_runner.hpp).
#pragma once

#include <string>

#include "mvip/allocation/allocation_stage.hpp"
#include "mvip/runtime/latest_input.hpp"
#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/loop_runner.hpp"

namespace mvip::allocation {

class AllocationNode : public runtime::Node, private runtime::LoopStage<msg::WrenchCommand, msg::CoilCurrents> {
 public:
  AllocationNode(const runtime::NodeContext& context, const AllocationStageConfig& config = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override { loop_.housekeeping(now_ns); }
  void stop(std::uint64_t now_ns) override { loop_.stop(now_ns); }

 private:
  void poll(std::uint64_t now_ns) override;
  bool step(const msg::WrenchCommand& command, std::uint64_t now_ns, msg::CoilCurrents& out) override;
  void publish_status(std::uint64_t now_ns) override;
  void report(std::uint64_t now_ns, runtime::LoopReport& report) override;

  std::string name_;
  AllocationStage stage_;  // loop thread
  runtime::LatestValue<AllocationStage> status_;
  runtime::LatestInput<msg::ModeState> mode_;
  runtime::LoopRunner<msg::WrenchCommand, msg::CoilCurrents> loop_;  // last: its thread uses everything above
};

}  // namespace mvip::allocation
