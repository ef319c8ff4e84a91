// The control component on the bus: mvip/state_estimate -> ControlLaw ->
// mvip/wrench_command (+ mvip/monitor/wrench_command at 100 Hz and
// mvip/platform_telemetry at 50 Hz), as a runtime::LoopRunner stage. The
// law and the supervisor watch run on the loop thread only. The newest
// ModeState, CalibrationResult and CoilCurrents reach it through wait-free
// mailboxes; telemetry and calibration outcomes leave it through lock-free
// rings and are written or logged by housekeeping, which also assesses
// health from a copy of the law published at 100 Hz (runtime/loop_runner.hpp).
#pragma once

#include <string>

#include "mvip/control/control_law.hpp"
#include "mvip/control/supervisor_watch.hpp"
#include "mvip/runtime/hand_off.hpp"
#include "mvip/runtime/latest_input.hpp"
#include "mvip/runtime/latest_value.hpp"
#include "mvip/runtime/loop_runner.hpp"

namespace mvip::control {

class ControlNode : public runtime::Node, private runtime::LoopStage<msg::StateEstimate, msg::WrenchCommand> {
 public:
  ControlNode(const runtime::NodeContext& context, const ControlLawConfig& config = {},
              const SupervisorWatchConfig& supervisor = {});

  const std::string& name() const override { return name_; }
  void housekeeping(std::uint64_t now_ns) override { loop_.housekeeping(now_ns); }
  void stop(std::uint64_t now_ns) override { loop_.stop(now_ns); }

 private:
  struct Status {
    ControlLaw law;
    SupervisorWatch supervisor;
  };
  struct CalibrationOutcome {
    std::uint64_t run_id = 0;
    RectificationOutcome outcome;
  };

  void poll(std::uint64_t now_ns) override;
  bool step(const msg::StateEstimate& estimate, std::uint64_t now_ns, msg::WrenchCommand& out) override;
  void after_output(const msg::WrenchCommand& out) override;
  void publish_status(std::uint64_t now_ns) override;
  void report(std::uint64_t now_ns, runtime::LoopReport& report) override;
  void log_changes(const Status& s);

  std::string name_;
  ControlLaw law_;               // loop thread
  SupervisorWatch supervisor_;   // loop thread: no ModeState for a while -> EMERGENCY_LOCKED
  msg::PlatformTelemetry telemetry_;  // loop thread scratch
  runtime::LatestValue<Status> status_;
  runtime::SpscRing<CalibrationOutcome, 8> calibration_outcomes_;
  runtime::HandOff<msg::PlatformTelemetry> telemetry_out_;
  // Housekeeping thread: what was last logged.
  bool logged_mode_known_ = false;
  msg::Mode logged_mode_ = msg::Mode::kLocked;
  bool logged_silent_ = false;
  // Mailboxes last but one (their callbacks use nothing above), the loop last.
  runtime::LatestInput<msg::ModeState> mode_;
  runtime::LatestInput<msg::CalibrationResult> calibration_;
  runtime::LatestInput<msg::CoilCurrents> currents_;
  runtime::LoopRunner<msg::StateEstimate, msg::WrenchCommand> loop_;
};

}  // namespace mvip::control
