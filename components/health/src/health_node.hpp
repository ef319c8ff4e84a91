// The health component on the bus (docs/components/health.md): ModeManager
// and FaultMonitor wired to the topics. Everything runs in housekeeping() on
// the main thread at 100 Hz: every reader is polled there and every sample is
// stamped with that call's time, so the logic sees one clock and needs no
// lock; 10 ms of arrival-time resolution is far below every FDIR bound.
//
// The pieces that decide something are DDS-free and tested alone:
// parse_plant_report, build_observation, CalibrationRunTracker, CommandIntake
// (command_intake.hpp).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mvip/health/command_intake.hpp"
#include "mvip/health/fault_monitor.hpp"
#include "mvip/health/mode_manager.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/node.hpp"

namespace mvip::health {

// Health's HealthStatus.fault_bits: set while health does not hear all three
// 2 kHz loop streams (it refuses LEVITATE then). A ground tool waits for it
// to clear instead of retrying LEVITATE.
inline constexpr std::uint32_t kFaultLoopNotHeard = 1u << 0;

// What a coil reporter (the plant, the coil drivers) says about the clamps
// and the coil drivers in HealthStatus.detail, as whitespace-, comma- or
// semicolon-separated tokens: "clamps=engaged|open", "coils=off|on", and the
// plant simulator's own summary words "locked|free" (clamps) and "lift=1|0"
// (floater free of the clamps). Unknown tokens are ignored; a field not
// mentioned stays unknown.
struct PlantReport {
  std::optional<bool> clamps_engaged;
  std::optional<bool> coils_off;
  std::optional<bool> lifted_off;
};
PlantReport parse_plant_report(const std::string& detail);

// The report of the first reporter in `reporters` (config order) that is past
// COMPONENT_STARTING and states anything; empty if none does.
PlantReport select_plant_report(const std::vector<std::string>& reporters,
                                const std::map<std::string, msg::HealthStatus>& latest);

// The run started by the current CALIBRATE: kRunning from the moment the mode
// enters CALIBRATE; a CalibrationResult stamped after that start ends it
// (converged -> kConverged, else kAborted). Older results (the transient-local
// one of a previous run) never end a new run.
class CalibrationRunTracker {
 public:
  void on_mode(msg::Mode mode, std::uint64_t now_ns);
  void on_result(const msg::CalibrationResult& result);
  CalibrationProgress progress() const { return progress_; }
  const std::string& detail() const { return detail_; }

 private:
  msg::Mode mode_ = msg::Mode::kLocked;
  CalibrationProgress progress_ = CalibrationProgress::kIdle;
  std::uint64_t run_start_ns_ = 0;
  std::string detail_;
};

// The latest bus inputs the observation is made from.
struct ObservationInputs {
  msg::Mode mode = msg::Mode::kLocked;                 // the mode manager's mode
  double loop_rate_hz = 2000.0;                        // sensor frames per second: the platform's clock
  std::optional<msg::StateEstimate> estimate;
  std::optional<msg::WrenchCommand> wrench;
  std::optional<msg::CoilCurrents> currents;
  PlantReport plant;
  CalibrationProgress calibration = CalibrationProgress::kIdle;
  std::string calibration_detail;
};

// PlatformObservation from the inputs and the FDIR assessment:
//   estimate_valid: an estimate with all six PSD bits valid and finite values;
//   platform_s: the estimate's sensor_seq / loop_rate_hz (with any estimate);
//   clamped: the plant's "clamps=" if it says, else the mode (LOCKED, EMERGENCY_LOCKED);
//   coils_off: the plant's "coils=" if it says, else every latest current exactly 0
//     (no CoilCurrents heard: off);
//   lifted_off: not clamped, in a floating mode, with a valid estimate, and
//     the plant's "lift=" when it says;
//   compensation_active: control's latest WrenchCommand was made in ISOLATE;
//   controllable, fault_active, fault_reason: from the assessment.
PlatformObservation build_observation(const ObservationInputs& in, const FdirAssessment& fdir);

struct HealthOptions {
  ModeManagerConfig mode_manager{};
  FaultMonitorConfig fault_monitor{};
  // FDIR counts components that were never heard as lost only this long after
  // start (plus its heartbeat timeout), so a slow boot does not emergency-lock.
  double startup_grace_s = 10.0;
  double mode_state_period_s = 1.0;  // ModeState republished at least this often
  CommandIntakeConfig intake{};      // freshness, per-issuer ids and rate, rejection log
};

class HealthNode : public runtime::Node {
 public:
  HealthNode(const runtime::NodeContext& context, const HealthOptions& options = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override;
  void stop(std::uint64_t now_ns) override;

 private:
  void take_health(std::uint64_t now_ns);
  void take_loop_streams(std::uint64_t now_ns);  // the 100 Hz monitor topics
  void take_commands(std::uint64_t now_ns);
  void publish(const std::vector<msg::CommandAck>& acks, bool log = true);
  void publish(msg::Event event);
  void publish_mode_state(std::uint64_t now_ns);
  void log_loop_heard(const std::string& idle_reason, std::uint64_t now_ns);

  std::string name_;
  HealthOptions options_;
  ModeManager manager_;
  FaultMonitor monitor_;
  CommandIntake intake_;
  CalibrationRunTracker calibration_;
  ObservationInputs inputs_;
  std::map<std::string, msg::HealthStatus> reporters_;  // latest of each coil reporter
  int alive_health_writers_ = 0;
  std::uint64_t event_seq_ = 0;
  // ModeState numbering (docs/icd.md, "ModeState sequence"): the epoch is
  // the wall clock at start, so a restarted health's is larger; seq counts
  // every sample written in it. last_published_ holds the manager's own
  // state (its seq: the count of changes) to tell a change from a repeat.
  std::uint64_t epoch_;
  std::uint64_t published_seq_ = 0;
  std::optional<msg::ModeState> last_published_;
  std::uint64_t last_mode_state_ns_ = 0;
  std::optional<bool> last_heard_, logged_heard_;  // log_loop_heard: now, and as last logged
  std::optional<std::uint64_t> last_heard_log_ns_;
  int unlogged_flips_ = 0;

  std::unique_ptr<bus::Writer<msg::CommandAck>> ack_writer_;
  std::unique_ptr<bus::Writer<msg::ModeState>> mode_writer_;
  std::unique_ptr<bus::Writer<msg::Event>> event_writer_;
  runtime::HealthReporter health_;
  std::unique_ptr<bus::Reader<msg::ModeCommand>> command_reader_;
  std::unique_ptr<bus::Reader<msg::HealthStatus>> health_reader_;
  std::unique_ptr<bus::Reader<msg::StateEstimate>> estimate_reader_;
  std::unique_ptr<bus::Reader<msg::WrenchCommand>> wrench_reader_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> currents_reader_;
  std::unique_ptr<bus::Reader<msg::CalibrationResult>> calibration_reader_;
};

}  // namespace mvip::health
