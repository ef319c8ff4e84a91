#include "mvip/ground/console_state.hpp"

#include <algorithm>

#include "mvip/ground/ack_tracker.hpp"

namespace mvip::ground {

void ConsoleState::on_mode_state(const msg::ModeState& state) {
  if (runtime::ModeStateSequence::applies(sequence_.judge(state))) mode_state_ = state;
}

void ConsoleState::on_health(const msg::HealthStatus& status, std::uint64_t heard_ns) {
  components_[status.component_name] = HeardHealth{status, heard_ns, true};
}

void ConsoleState::on_health_gone(const std::string& component) {
  const auto it = components_.find(component);
  if (it != components_.end()) it->second.writer_alive = false;
}

void ConsoleState::on_ack(const msg::CommandAck& ack) {
  const auto [it, inserted] = acks_.try_emplace(ack.command_id, ack);
  if (!inserted) {
    if (stage_rank(ack.stage) >= stage_rank(it->second.stage)) it->second = ack;
    return;
  }
  ack_order_.push_back(ack.command_id);
  if (ack_order_.size() > kCommandsKept) {
    acks_.erase(ack_order_.front());
    ack_order_.pop_front();
  }
}

void ConsoleState::on_event(const msg::Event& event) {
  const bool held = std::any_of(events_.begin(), events_.end(), [&](const msg::Event& e) {
    return e.source == event.source && e.seq == event.seq;
  });
  if (held) return;
  events_.push_back(event);
  if (events_.size() > kEventsKept) events_.pop_front();
}

void ConsoleState::on_telemetry(const msg::PlatformTelemetry& sample, std::uint64_t heard_ns) {
  telemetry_ = HeardTelemetry{sample, heard_ns};
}

std::vector<msg::CommandAck> ConsoleState::acks() const {
  std::vector<msg::CommandAck> out;
  out.reserve(acks_.size());
  for (const auto& [id, ack] : acks_) out.push_back(ack);
  std::stable_sort(out.begin(), out.end(),
                   [](const msg::CommandAck& a, const msg::CommandAck& b) { return a.stamp_ns < b.stamp_ns; });
  return out;
}

}  // namespace mvip::ground
