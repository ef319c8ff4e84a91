// What a launcher will do for one computer of a descriptor (or all of them):
// the exact command line, environment, CPU/priority/memory settings and
// restart policy of every process, and the DDS configuration files it writes
// first. A pure function of the descriptor, so `--dry-run` and the tests see
// exactly what a real launch does.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mvip/deployment/descriptor.hpp"

namespace mvip::deployment {

struct ProcessPlan {
  std::string name;
  std::string computer;
  std::vector<std::string> components;
  std::vector<std::string> argv;                         // argv[0]: the executable
  // The DDS configuration it must use, and the real-time settings its loop
  // threads apply to themselves (MVIP_RT_*, runtime/realtime.hpp).
  std::vector<std::pair<std::string, std::string>> env;
  std::vector<int> cpus;
  std::optional<int> priority;
  bool lock_memory = false;
  bool realtime_required = true;
  std::optional<std::uint64_t> memory_limit_mb;  // applied by the launcher (RLIMIT_AS)
  RestartPolicy restart;
  std::string log_path;
  // A daemon the components need (iceoryx RouDi): started first, stopped
  // last, and the launch ends when only daemons are left.
  bool daemon = false;
  // The launcher waits up to a few seconds for this path to appear before
  // starting the next process (empty: no wait).
  std::string ready_path;
};

struct ConfigFile {
  std::string path;
  std::string content;
};

struct LaunchPlan {
  std::vector<ConfigFile> files;      // written before any process starts
  std::vector<ProcessPlan> processes;  // in start order; stopped in reverse
  // The DDS Security folder every process reads (MVIP_SECURITY_DIR), which
  // the launcher makes or checks with mvip-pki first; empty: security off.
  std::string security_dir;
};

struct PlanOptions {
  std::optional<std::string> computer;  // empty: every computer (single-host run)
  std::optional<std::uint32_t> domain;  // overrides every partition's domain (tests, parallel runs)
  double run_for_s = 0.0;               // > 0: every process stops by itself (--run-for)
  std::string run_dir;                  // logs and generated DDS files
  std::string loopback_dds_dir;         // deployment/dds
  // "mvip-sensing" -> its path; throws when missing.
  std::function<std::string(const std::string&)> locate;
  bool dds_config_only = false;  // a computer that hosts no process (a ground station) is no error
  std::string roudi_executable = "/usr/bin/iox-roudi";  // Debian package iceoryx
  std::string security_dir;  // empty: RUN_DIR/security (when the descriptor has security on)
};

// Throws DescriptorError for an unknown computer, or one that hosts nothing
// (unless dds_config_only). A computer with a Cyclone DDS partition that asks
// for shared_memory gets the iceoryx RouDi daemon as its first process,
// restarted whenever it fails (it aborts when a client it stops has already
// gone).
LaunchPlan build_plan(const Descriptor& descriptor, const PlanOptions& options);

// Human-readable plan, one block per process (`mvip-launch --dry-run`).
std::string describe(const LaunchPlan& plan);

}  // namespace mvip::deployment
