// The control component on the bus: mvip/state_estimate -> ControlLaw ->
// mvip/wrench_command (+ mvip/platform_telemetry at 50 Hz). Commands are
// computed and written on the middleware's thread in the estimate reader's
// on_data_available callback (lowest latency); mode state, calibration
// results and coil currents are applied in their own callbacks; health is
// published from housekeeping() on the main thread. A mutex guards the law.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mvip/control/control_law.hpp"
#include "mvip/control/supervisor_watch.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/loop_statistics.hpp"
#include "mvip/runtime/resend_answer.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::control {

class ControlNode : public runtime::Node {
 public:
  ControlNode(const runtime::NodeContext& context, const ControlLawConfig& config = {},
              const SupervisorWatchConfig& supervisor = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

  // The callback bodies (public for hosts that poll instead).
  void process_pending_estimates();
  void process_pending_mode_states();
  void process_pending_calibrations();
  void process_pending_currents();

 private:
  void apply_latest_currents();

  std::string name_;
  std::mutex mutex_;
  ControlLaw law_;
  SupervisorWatch supervisor_;  // no ModeState for a while: EMERGENCY_LOCKED (guarded by mutex_)
  runtime::LoopStatisticsTracker loop_;
  msg::LoopStatistics loop_snapshot_;  // refreshed by housekeeping()
  std::vector<msg::StateEstimate> estimates_;
  std::vector<msg::ModeState> mode_states_;
  std::vector<msg::CalibrationResult> calibrations_;
  // Guarded by currents_mutex_ alone, never by mutex_: co-located with
  // allocation, the currents arrive synchronously inside control's own
  // WrenchCommand write (Fast DDS intra-process delivery), while mutex_ is
  // held; taking mutex_ there deadlocked the loop.
  std::mutex currents_mutex_;
  std::vector<msg::CoilCurrents> currents_;
  std::optional<msg::CoilCurrents> latest_currents_;
  msg::WrenchCommand command_;
  runtime::ResendAnswer resend_;  // lock-step: answer a resent input again
  msg::PlatformTelemetry telemetry_;
  std::unique_ptr<bus::Writer<msg::WrenchCommand>> command_writer_;
  // Interim until the loop runtime writes it off the loop thread: every 20th
  // output again on the 100 Hz monitor topic, for health's FDIR.
  std::unique_ptr<bus::Writer<msg::WrenchCommand>> monitor_writer_;
  std::uint64_t outputs_ = 0;
  std::unique_ptr<bus::Writer<msg::PlatformTelemetry>> telemetry_writer_;
  runtime::HealthReporter health_;
  // Readers last: destroyed first, so no callback outlives the members it uses.
  std::unique_ptr<bus::Reader<msg::ModeState>> mode_reader_;
  std::unique_ptr<bus::Reader<msg::CalibrationResult>> calibration_reader_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> currents_reader_;
  std::unique_ptr<bus::Reader<msg::StateEstimate>> estimate_reader_;
};

}  // namespace mvip::control
