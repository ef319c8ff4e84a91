// The calibration component on the bus: mvip/mode_state, mvip/wrench_command
// and mvip/state_estimate -> CalibrationRun -> mvip/calibration_result (one
// per run) and, on abort, an Event 800 on mvip/event. The loop topics are
// keep-last-1, so commands and estimates are taken in their readers'
// on_data_available callbacks (middleware threads); the mode state in its
// own; health from housekeeping() on the main thread. A mutex guards the run.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mvip/calibration/estimate_delay_line.hpp"
#include "mvip/calibration/calibration_run.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::calibration {

class CalibrationNode : public runtime::Node {
 public:
  CalibrationNode(const runtime::NodeContext& context, const CalibrationConfig& config = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

  // The callback bodies (public for hosts that poll instead).
  void process_pending_mode_states();
  void process_pending_commands();
  void process_pending_estimates();

 private:
  void publish(const RunOutcome& outcome);

  std::string name_;
  std::mutex mutex_;
  CalibrationRun run_;
  msg::Mode mode_ = msg::Mode::kLocked;
  std::uint64_t event_seq_ = 0;
  std::vector<msg::ModeState> mode_states_;
  std::vector<msg::WrenchCommand> commands_;
  std::vector<msg::StateEstimate> estimates_;
  std::vector<msg::StateEstimate> due_;  // released by the delay line
  EstimateDelayLine delay_line_;
  std::unique_ptr<bus::Writer<msg::CalibrationResult>> result_writer_;
  std::unique_ptr<bus::Writer<msg::Event>> event_writer_;
  runtime::HealthReporter health_;
  // Readers last: destroyed first, so no callback outlives the members it uses.
  std::unique_ptr<bus::Reader<msg::ModeState>> mode_reader_;
  std::unique_ptr<bus::Reader<msg::WrenchCommand>> command_reader_;
  std::unique_ptr<bus::Reader<msg::StateEstimate>> estimate_reader_;
};

}  // namespace mvip::calibration
