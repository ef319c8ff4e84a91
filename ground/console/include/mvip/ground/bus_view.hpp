// The console's ears: one Inbox per topic it shows (ModeState, HealthStatus,
// CommandAck, Event, PlatformTelemetry), poured into a ConsoleState with the
// console's clock as arrival time. The only DDS the screens ever see.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

#include "mvip/bus/participant.hpp"
#include "mvip/ground/console_state.hpp"
#include "mvip/ground/inbox.hpp"

namespace mvip::ground {

class BusView {
 public:
  explicit BusView(bus::Participant& participant);

  // Moves everything that arrived since the last poll into `state`.
  void poll(ConsoleState& state, std::uint64_t now_ns);

  // Polls until a writer of any of the five topics matched (a peer has been
  // discovered), for up to `timeout`; true if one did. Discovery on the
  // loopback profile usually takes milliseconds, but now and then a new
  // process is found only at the peers' next announcement (seen: up to ~3 s),
  // so listening for a fixed time from start-up would sometimes hear nothing.
  bool await_peer(ConsoleState& state, std::chrono::milliseconds timeout);

  // Polls for up to `duration` (every 50 ms), or until `enough(state)` holds.
  // Returns true if it stopped because `enough` held.
  bool listen(ConsoleState& state, std::chrono::milliseconds duration,
              const std::function<bool(const ConsoleState&)>& enough = {});

 private:
  Inbox<msg::ModeState> mode_;
  Inbox<msg::HealthStatus> health_;
  Inbox<msg::CommandAck> acks_;
  Inbox<msg::Event> events_;
  Inbox<msg::PlatformTelemetry> telemetry_;
};

}  // namespace mvip::ground
