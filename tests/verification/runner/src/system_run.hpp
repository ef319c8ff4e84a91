// One run of the whole flight system for the campaign: the six processes on
// their own DDS domain (lock-step unless real time), LEVITATE, optionally
// CALIBRATE, ISOLATE, then the platform's clock runs to end_s while the
// collector records every frame. Every wait is bounded; a run that cannot be
// completed says why in `failure` and keeps what it recorded.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mvip/verification/run_record.hpp"
#include "frame_assembler.hpp"

namespace mvip::verification {

struct RunPlan {
  std::string name;                       // unique in a campaign; scenarios share runs by it
  std::string pacing = "lockstep";        // or realtime
  std::vector<std::string> plant_args;    // --excitation, --fault, --platform (a CoM-shifted truth)
  std::vector<std::string> control_args;  // --setpoint, --setpoint-start-at-s
  bool calibrate = false;                 // CALIBRATE between LEVITATE and ISOLATE
  double calibrate_timeout_s = 90.0;      // health's goal timeout for it
  double end_s = 30.0;                    // platform time at which the run ends
  double isolate_by_s = 1e9;              // ISOLATE must be reached before this (the excitation's onset)
};

struct RunEnvironment {
  std::string dds = "fast";      // the flight processes' stack
  std::uint32_t domain = 60;
  // The runner's own participant (tap and commands). Cyclone: in our runs its
  // best-effort reader kept every 2 kHz frame where Fast DDS's lost ~3 %
  // under load (as docs/archive.md found for the recorder), and a gap breaks
  // the orthogonality of the multi-tone lock-in.
  std::string tap_dds = "cyclone";
};

struct RunOutcome {
  RunRecord record;
  AssemblyCounts counts;
  double wall_s = 0.0;
  double isolate_at_s = 0.0;              // platform time ISOLATE completed (0: never)
  std::string calibration;                // final stage and reason of CALIBRATE, if run
  std::string failure;                    // empty when the run went as planned
  std::string logs;                       // tail of every process log when it failed
  bool ok() const { return failure.empty(); }
};

RunOutcome execute(const RunPlan& plan, const RunEnvironment& env);

}  // namespace mvip::verification
