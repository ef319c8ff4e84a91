// Publishes a component's HealthStatus at a fixed period and at once on any
// change of state, mode, faults or coil mask; the heartbeat increments at
// every report. Each component owns one; the shape is the same everywhere.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "mvip/bus/participant.hpp"

namespace mvip::runtime {

// The launcher's restart count of this process (MVIP_RESTART_COUNT; 0 when
// unset or not a number).
std::uint32_t restart_count_from_environment();

// A process restarted by the launcher says so in every report: its detail
// ends in " [restart N]" (docs/deployment.md, "Supervision").
class HealthReporter {
 public:
  HealthReporter(bus::Participant& participant, std::string component_name,
                 std::uint64_t period_ns = 1'000'000'000ull);

  void set_state(msg::ComponentState state, std::string detail = {});
  void set_mode(msg::Mode mode);
  void set_faults(std::uint32_t fault_bits, std::vector<std::uint32_t> codes = {});
  void set_coil_health(std::uint8_t mask);
  void set_loop(const msg::LoopStatistics& loop);

  // Publishes if the period elapsed or something changed; returns true if it did.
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
};

}  // namespace mvip::runtime
