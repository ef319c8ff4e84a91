// The instrument of the host-floor benchmark (run-host-floor.sh): one
// SCHED_IDLE poller per CPU, which keeps a virtualised host's vCPUs from
// halting. On a hypervisor an idle vCPU halts and returns to the host, and
// the next wake-up on it (a timer, a futex, a packet) waits until the host
// runs that vCPU again; with every vCPU kept busy by a task that yields at
// once to any other, the same wake-up is an in-guest preemption. Measuring
// the host's wake-up latency both ways tells the halting cost from the
// rest. It is not a deployment setting: beside the flight loop it cost the
// flight processes 40 % more CPU and did not remove the loop's stalls
// (docs/reliability.md, "Known hazard").
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace mvip::latency {

struct CpuPollerOptions {
  std::vector<int> cpus;   // empty: every CPU this process may run on
  double run_for_s = 0.0;  // > 0: stop by itself after this long
};

// Parses "0,1,3" into CPU numbers; throws std::invalid_argument naming the bad item.
std::vector<int> parse_cpu_list(const std::string& text);

// The CPUs this process may run on (its affinity mask).
std::vector<int> allowed_cpus();

// One SCHED_IDLE polling thread pinned to each CPU until `stop` is set or
// run_for_s has passed. Throws std::runtime_error (naming the CPU) when a
// thread cannot be pinned or cannot get SCHED_IDLE; no thread is left running then.
void poll_cpus(const CpuPollerOptions& options, const std::atomic<bool>& stop);

}  // namespace mvip::latency
