// The calibration component on the bus: mvip/mode_state, mvip/wrench_command
// and mvip/state_estimate -> CalibrationRun -> mvip/calibration_result (one
// per run) and, on abort, an Event 800 on mvip/event. The loop topics are
// keep-last-1, so commands and estimates are taken in their readers'
// on_data_available callbacks (middleware threads); the mode state in its
// own; health from housekeeping() on the main thread. A mutex guards the run.
//
// The 2 kHz loop readers exist only while the mode is CALIBRATE: outside it
// the writers have no calibration reader to send to, so the process costs
// nothing at the loop rate. housekeeping() creates them when it sees the mode
// enter CALIBRATE and deletes them when it sees it leave; the run itself
// starts on the ModeState (CalibrationRun), so the few milliseconds of
// matching only shorten the data of a run that lasts a minute.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mvip/calibration/estimate_delay_line.hpp"
#include "mvip/calibration/calibration_run.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/latest_input.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::calibration {

class CalibrationNode : public runtime::Node {
 public:
  CalibrationNode(const runtime::NodeContext& context, const CalibrationConfig& config = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

  // The callback bodies (public for hosts that poll instead; the loop
  // topics' do nothing while their readers are closed).
  void process_pending_mode_states();
  void process_pending_commands();
  void process_pending_estimates();

  // Whether the 2 kHz readers exist (only in CALIBRATE, after housekeeping saw it).
  bool loop_readers_open() const { return command_reader_ != nullptr; }

 private:
  using CommandReader = bus::Reader<msg::WrenchCommand>;
  using EstimateReader = bus::Reader<msg::StateEstimate>;

  void open_loop_readers(std::uint64_t now_ns);
  void close_loop_readers();
  void take_commands(CommandReader& reader);
  void take_estimates(EstimateReader& reader);
  void publish(const RunOutcome& outcome);

  bus::Participant& participant_;
  std::string name_;
  std::mutex mutex_;
  CalibrationRun run_;
  msg::Mode mode_ = msg::Mode::kLocked;
  std::uint64_t calibrate_seen_ns_ = 0;  // when the mode state entering CALIBRATE arrived
  std::uint64_t readers_opened_ns_ = 0;
  bool first_estimate_seen_ = true;      // false from opening until the first estimate (logged)
  std::uint64_t event_seq_ = 0;
  std::vector<msg::ModeState> mode_states_;
  runtime::InputFilter<msg::ModeState> mode_filter_;
  std::vector<msg::WrenchCommand> commands_;
  std::vector<msg::StateEstimate> estimates_;
  std::vector<msg::StateEstimate> due_;  // released by the delay line
  EstimateDelayLine delay_line_;
  std::unique_ptr<bus::Writer<msg::CalibrationResult>> result_writer_;
  std::unique_ptr<bus::Writer<msg::Event>> event_writer_;
  runtime::HealthReporter health_;
  // Readers last: destroyed first, so no callback outlives the members it
  // uses. The loop readers' callbacks hold the reader itself, not these
  // members, which only the main thread touches.
  std::unique_ptr<bus::Reader<msg::ModeState>> mode_reader_;
  std::unique_ptr<CommandReader> command_reader_;
  std::unique_ptr<EstimateReader> estimate_reader_;
};

}  // namespace mvip::calibration
