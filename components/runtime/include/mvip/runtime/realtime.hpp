// Real-time settings of a process's loop threads, from the deployment
// descriptor's partition (docs/deployment.md, "Real-time settings"). The
// launcher passes them in the environment; the process applies them itself:
// mlockall once for the process, SCHED_FIFO and CPU affinity by each loop
// thread on itself (never on the main, DDS or housekeeping threads).
//   MVIP_RT_PRIORITY  SCHED_FIFO priority 1..99 of the loop threads (unset: normal scheduling)
//   MVIP_RT_CPUS      CPU list of the loop threads, e.g. "1" or "0,1" (unset: any CPU)
//   MVIP_RT_MLOCK     1: mlockall(MCL_CURRENT|MCL_FUTURE) and a pre-faulted loop stack
//   MVIP_RT_REQUIRED  required (default when any of the above is set) or optional
// required: a setting the system refuses stops the process from starting
// (RealtimeError, exit code 4) with a message naming the missing privilege;
// optional: a warning, and the process runs on without it.
// Supervision: when the loop threads get a priority, every process's main
// thread, which does the housekeeping (100 Hz monitor samples, HealthStatus,
// health's FDIR and mode manager), runs SCHED_FIFO kSupervisionBelowLoop
// below them, and takes it before the participant exists so that the
// middleware's threads (which deliver every loop sample and every FDIR
// input) inherit it: above every normal program, so that a busy one beside
// the flight software (a browser, a build) delays neither a hop nor FDIR's
// evidence, and below the loops, so that it never delays a cycle.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mvip::runtime {

struct RealtimeSettings {
  std::optional<int> priority;  // SCHED_FIFO 1..99
  std::vector<int> cpus;        // empty: no affinity
  bool lock_memory = false;
  bool required = true;
  bool any() const { return priority.has_value() || !cpus.empty() || lock_memory; }
  // The main (housekeeping) thread's SCHED_FIFO priority; none without `priority`.
  std::optional<int> supervision_priority() const;
};

inline constexpr int kSupervisionBelowLoop = 10;

// A required real-time setting the system refuses.
class RealtimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The MVIP_RT_* variables; throws std::invalid_argument naming the variable
// on a malformed value (so a typo is not silently "no real time").
RealtimeSettings realtime_from_environment();

// The process-wide part (mlockall), on the main thread before the bus
// exists. Returns the problem ("" when applied or nothing asked); throws
// RealtimeError when it is required.
std::string apply_process_realtime(const RealtimeSettings& settings);

// The calling thread's part (affinity, SCHED_FIFO, stack pre-fault). Returns
// every refusal, each naming what is missing; "" when all applied. Never throws.
std::string apply_thread_realtime(const RealtimeSettings& settings);

// What component_main and host_main do first: the settings from the
// environment, the process part applied (a refusal of an optional one
// logged as a warning), and one info line saying what the loop threads get.
RealtimeSettings start_process_realtime(const std::string& process_name);

// The calling (main) thread to the supervision priority, when there is one;
// threads it starts afterwards inherit it. A refusal throws RealtimeError
// when required, else is logged as a warning.
void start_supervision_realtime(const std::string& process_name, const RealtimeSettings& settings);

// One line for logs: "SCHED_FIFO 80, cpus 1, mlockall, required" or "normal scheduling".
std::string describe(const RealtimeSettings& settings);

}  // namespace mvip::runtime
