// The allocation component on the bus: mvip/wrench_command (+ mvip/mode_state)
// -> AllocationStage -> mvip/coil_currents. Currents are computed and written
// on the middleware's thread in the command reader's on_data_available
// callback (lowest latency); the mode state is applied in its own callback;
// health and loop statistics are published from housekeeping() on the main
// thread. A mutex guards the stage between the three.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mvip/allocation/allocation_stage.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/loop_statistics.hpp"
#include "mvip/runtime/resend_answer.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::allocation {

class AllocationNode : public runtime::Node {
 public:
  AllocationNode(const runtime::NodeContext& context, const AllocationStageConfig& config = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

  // The callback bodies (public for hosts that poll instead).
  void process_pending_commands();
  void process_pending_mode_states();

 private:
  std::string name_;
  std::mutex mutex_;
  AllocationStage stage_;
  runtime::LoopStatisticsTracker loop_;
  std::vector<msg::WrenchCommand> commands_;
  std::vector<msg::ModeState> mode_states_;
  msg::CoilCurrents currents_;
  runtime::ResendAnswer resend_;  // lock-step: answer a resent input again
  std::unique_ptr<bus::Writer<msg::CoilCurrents>> writer_;
  // Interim until the loop runtime writes it off the loop thread: every 20th
  // output again on the 100 Hz monitor topic, for health's FDIR.
  std::unique_ptr<bus::Writer<msg::CoilCurrents>> monitor_writer_;
  std::uint64_t outputs_ = 0;
  runtime::HealthReporter health_;
  // Readers last: destroyed first, so no callback outlives the members it uses.
  std::unique_ptr<bus::Reader<msg::ModeState>> mode_reader_;
  std::unique_ptr<bus::Reader<msg::WrenchCommand>> command_reader_;
};

}  // namespace mvip::allocation
