// Publishes a component's HealthStatus at a fixed period and at once on any
// change of state, mode, faults or coil mask; the heartbeat increments at
// every report, and every report carries the process's CPU share. Each
// component owns one; the shape is the same everywhere.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "mvip/bus/participant.hpp"

namespace mvip::runtime {

// The launcher's restart count of this process (MVIP_RESTART_COUNT; 0 when
// unset or not a number).
std::uint32_t restart_count_from_environment();

// CPU share of a process between samples at least `min_interval_ns` apart:
// 100 * (cpu time used) / (wall time), % of one core (200 % is two cores
// busy). Until two samples that far apart, -1 (not measured yet).
class CpuShareMeter {
 public:
  explicit CpuShareMeter(std::uint64_t min_interval_ns = 1'000'000'000ull) : min_interval_ns_(min_interval_ns) {}
  // Feeds a (wall clock, CPU clock) pair; returns the current share.
  double sample(std::uint64_t wall_ns, std::uint64_t cpu_ns);
  double percent() const { return percent_; }

 private:
  std::uint64_t min_interval_ns_;
  bool have_mark_ = false;
  std::uint64_t mark_wall_ns_ = 0;
  std::uint64_t mark_cpu_ns_ = 0;
  double percent_ = -1.0;
};

// CLOCK_PROCESS_CPUTIME_ID: CPU time of every thread of this process, ns.
std::uint64_t process_cpu_ns();

// A process restarted by the launcher says so in every report: its detail
// ends in " [restart N]" (docs/deployment.md, "Supervision"). Every report
// carries the process's bus failure counts (callback_exceptions,
// samples_rejected: bus/fault_counters.hpp) and the loop's exception count
// its owner sets; they ride with the periodic report, so a storm of
// failures does not turn into a storm of reports.
class HealthReporter {
 public:
  HealthReporter(bus::Participant& participant, std::string component_name,
                 std::uint64_t period_ns = 1'000'000'000ull);

  void set_state(msg::ComponentState state, std::string detail = {});
  void set_mode(msg::Mode mode);
  void set_faults(std::uint32_t fault_bits, std::vector<std::uint32_t> codes = {});
  void set_coil_health(std::uint8_t mask);
  void set_loop(const msg::LoopStatistics& loop);
  void set_loop_exceptions(std::uint64_t count) { status_.loop_exceptions = count; }

  // Publishes if the period elapsed or something changed; returns true if it
  // did. `now_ns` is the monotonic clock: process_cpu_percent is measured
  // against it, over about the last report period.
  bool tick(std::uint64_t now_ns);

  // The last report of a node that is shutting down: STOPPING, sent at once.
  void report_stopping(std::uint64_t now_ns);

  const msg::HealthStatus& current() const { return status_; }

 private:
  void mark_changed() { changed_ = true; }

  std::unique_ptr<bus::Writer<msg::HealthStatus>> writer_;
  msg::HealthStatus status_;
  std::uint64_t period_ns_;
  std::uint64_t last_sent_ns_ = 0;
  bool changed_ = true;
  std::string restart_note_;  // " [restart N]" or empty
  CpuShareMeter process_cpu_;
};

}  // namespace mvip::runtime
