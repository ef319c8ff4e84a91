// The subcommands of mvip-ground, each on a participant it is given and
// writing to `out` / `err`; they return the process's exit code:
//   0 success; 1 the command was REJECTED or FAILED; 2 bad arguments or
//   configuration; 3 nothing answered in time (no final ack, no health
//   component, no ModeState / telemetry heard).
#pragma once

#include <chrono>
#include <ostream>
#include <string>

#include "mvip/bus/participant.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::ground {

enum ExitCode : int { kExitOk = 0, kExitCommandFailed = 1, kExitUsage = 2, kExitNoAnswer = 3 };

struct ModeArgs {
  std::string mode_name;
  double goal_timeout_s = 0.0;  // 0: health's default for the mode
  double wait_s = 0.0;          // 0: the goal timeout plus a margin
  std::string issuer = "console";
};
int run_mode(bus::Participant& participant, const ModeArgs& args, std::ostream& out, std::ostream& err);

// ack-fault: the operator's acknowledgement of an emergency lock (an
// ACK_FAULT ModeCommand), with the same stages and exit codes as a mode
// command. mode_name and goal_timeout_s are not used.
int run_ack_fault(bus::Participant& participant, const ModeArgs& args, std::ostream& out, std::ostream& err);

// Every bus subcommand first waits this long at most for a peer to be
// discovered (BusView::await_peer), then listens for its own time.
inline constexpr std::chrono::milliseconds kDiscoveryTimeout{5000};

struct StatusArgs {
  bool json = false;
  // After the first peer: > the 1 Hz period of HealthStatus, and > Fast DDS's
  // 3 s endpoint-discovery repair, which some participants need on a busy bus.
  double listen_s = 3.5;
};
int run_status(bus::Participant& participant, const StatusArgs& args, std::ostream& out, std::ostream& err);

struct WatchArgs {
  double duration_s = 0.0;  // 0: until SIGINT / SIGTERM
  bool once = false;        // one plain frame, no escape codes
  double refresh_hz = 5.0;
};
int run_watch(bus::Participant& participant, const core::PlatformConfig& platform, const WatchArgs& args,
              std::ostream& out, std::ostream& err);

struct HistoryArgs {
  double listen_s = 3.5;  // after discovery, as for status
  std::string archive;    // read every recorded stage from this archive instead of the bus
};
int run_history(bus::Participant& participant, const HistoryArgs& args, std::ostream& out, std::ostream& err);

}  // namespace mvip::ground
