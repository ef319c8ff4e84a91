// mvip-launch: loads a descriptor, writes the DDS configuration, starts the
// chosen computer's processes with their CPU/priority/memory settings,
// supervises them, prints their logs prefixed with their names, keeps
// RUN_DIR/status.json current (state and restart count of every process),
// and on SIGINT/SIGTERM stops them in reverse order.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace mvip::deployment {

struct LaunchOptions {
  std::string descriptor;
  std::optional<std::string> computer;
  std::optional<std::uint32_t> domain;
  double run_for_s = 0.0;
  std::string run_dir;     // empty: a fresh /tmp/mvip-launch.XXXXXX
  std::string build_dir;   // where mvip-* executables are found
  unsigned grace_ms = 3000;
  bool dry_run = false;
  // Write the chosen computer's DDS configuration to run_dir and exit: what
  // a ground console (or any tool) on that computer points MVIP_FASTDDS_PROFILE at.
  bool dds_config_only = false;
  // The DDS Security folder (docs/security.md): made by mvip-pki when
  // missing, its identities renewed when missing or expiring; empty:
  // RUN_DIR/security.
  std::string security_dir;
};

// Exit codes: 0 stopped cleanly (signal, or every process exited 0), 1 a
// process was given up, 2 a bad descriptor or option.
int launch(const LaunchOptions& options);

}  // namespace mvip::deployment
