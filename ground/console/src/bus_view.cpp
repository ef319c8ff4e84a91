#include "mvip/ground/bus_view.hpp"

#include <thread>

#include "mvip/runtime/clock.hpp"

namespace mvip::ground {

BusView::BusView(bus::Participant& p)
    : mode_(p, bus::topics::kModeState),
      health_(p, bus::topics::kHealthStatus),
      acks_(p, bus::topics::kCommandAck),
      events_(p, bus::topics::kEvent),
      telemetry_(p, bus::topics::kPlatformTelemetry) {}

void BusView::poll(ConsoleState& state, std::uint64_t now_ns) {
  for (const auto& s : mode_.drain()) {
    if (s.info.valid_data) state.on_mode_state(s.data);
  }
  for (const auto& s : health_.drain()) {
    // An invalid sample carries the key only: the component's writer is gone.
    if (s.info.valid_data) {
      state.on_health(s.data, now_ns);
    } else if (s.info.no_writers || s.info.disposed) {
      state.on_health_gone(s.data.component_name);
    }
  }
  for (const auto& s : acks_.drain()) {
    if (s.info.valid_data) state.on_ack(s.data);
  }
  for (const auto& s : events_.drain()) {
    if (s.info.valid_data) state.on_event(s.data);
  }
  for (const auto& s : telemetry_.drain()) {
    if (s.info.valid_data) state.on_telemetry(s.data, now_ns);
  }
}

bool BusView::await_peer(ConsoleState& state, std::chrono::milliseconds timeout) {
  return listen(state, timeout, [this](const ConsoleState&) {
    return mode_.matched_writers() + health_.matched_writers() + acks_.matched_writers() + events_.matched_writers() +
               telemetry_.matched_writers() > 0;
  });
}

bool BusView::listen(ConsoleState& state, std::chrono::milliseconds duration,
                     const std::function<bool(const ConsoleState&)>& enough) {
  const auto deadline = std::chrono::steady_clock::now() + duration;
  while (true) {
    poll(state, runtime::monotonic_ns());
    if (enough && enough(state)) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(deadline - now, std::chrono::milliseconds(50)));
  }
}

}  // namespace mvip::ground
