// What the console knows about the platform, built from what it heard on the
// bus (or any other source of the same messages, e.g. a replay), with the
// console's own arrival times. DDS-free: the screens are drawn from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/runtime/mode_state_sequence.hpp"

namespace mvip::ground {

struct HeardHealth {
  msg::HealthStatus status;
  std::uint64_t heard_ns = 0;  // console clock
  bool writer_alive = true;    // false once DDS says the instance lost its writer
};

struct HeardTelemetry {
  msg::PlatformTelemetry sample;
  std::uint64_t heard_ns = 0;
};

class ConsoleState {
 public:
  static constexpr std::size_t kEventsKept = 64;  // the event topic's history depth
  // Commands whose last stage is kept: a flood of commands must not grow a
  // console's memory (docs/icd.md, CommandAck); the oldest heard go first.
  static constexpr std::size_t kCommandsKept = 256;

  // Applies `state` only in sequence from the mode manager the console
  // follows (runtime::ModeStateSequence, as every flight component).
  void on_mode_state(const msg::ModeState& state);
  void on_health(const msg::HealthStatus& status, std::uint64_t heard_ns);
  // The instance of `component` has no live writer (or was disposed).
  void on_health_gone(const std::string& component);
  // Keeps the latest stage of each command id (of the newest kCommandsKept
  // ids); an older stage of a known id (a repeat from transient-local
  // history) does not replace a newer one.
  void on_ack(const msg::CommandAck& ack);
  // Ignores an event already held (same source and seq: transient-local
  // history delivered again); keeps the newest kEventsKept.
  void on_event(const msg::Event& event);
  void on_telemetry(const msg::PlatformTelemetry& sample, std::uint64_t heard_ns);

  const std::optional<msg::ModeState>& mode_state() const { return mode_state_; }
  std::uint64_t mode_states_refused() const { return sequence_.refused(); }
  const std::map<std::string, HeardHealth>& components() const { return components_; }
  // The last stage of every command heard, in stamp order.
  std::vector<msg::CommandAck> acks() const;
  const std::deque<msg::Event>& events() const { return events_; }
  const std::optional<HeardTelemetry>& telemetry() const { return telemetry_; }

 private:
  std::optional<msg::ModeState> mode_state_;
  runtime::ModeStateSequence sequence_;
  std::map<std::string, HeardHealth> components_;
  std::map<std::uint64_t, msg::CommandAck> acks_;
  std::deque<std::uint64_t> ack_order_;  // ids of acks_, first heard first
  std::deque<msg::Event> events_;
  std::optional<HeardTelemetry> telemetry_;
};

}  // namespace mvip::ground
