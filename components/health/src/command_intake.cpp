#include "mvip/health/command_intake.hpp"

#include <sstream>

#include "mvip/health/mode_rules.hpp"

namespace mvip::health {

CommandIntake::Outcome CommandIntake::handle(ModeManager& manager, const msg::ModeCommand& cmd,
                                             std::uint64_t now_ns) {
  ++counters_.received;
  const auto decision = gate_.screen(cmd, now_ns);
  if (decision.verdict == CommandGate::Verdict::kDuplicate) return duplicate(cmd, decision.reason, now_ns);
  Outcome out;
  if (decision.verdict == CommandGate::Verdict::kReject) {
    if (decision.cause == CommandGate::Cause::kRateLimited) ++counters_.rate_limited;
    if (decision.cause == CommandGate::Cause::kStale) ++counters_.stale;
    out.acks = {manager.rejection(cmd, decision.reason, now_ns)};
  } else {
    out.acks = manager.handle(cmd, now_ns);
  }
  count(out.acks, cmd.command_id);
  for (const auto& a : out.acks) {
    if (a.command_id != cmd.command_id || a.stage != msg::AckStage::kRejected) continue;
    std::ostringstream line;
    line << "command " << cmd.command_id << " from '" << cmd.issuer << "' REJECTED: " << a.reason;
    out.log = budgeted(line.str(), now_ns);
  }
  return out;
}

void CommandIntake::fill(msg::ModeState& s) const {
  s.commands_received = counters_.received;
  s.commands_accepted = counters_.accepted;
  s.commands_rejected = counters_.rejected;
  s.commands_rate_limited = counters_.rate_limited;
  s.commands_stale = counters_.stale;
  s.commands_duplicate = counters_.duplicate;
}

CommandIntake::Outcome CommandIntake::duplicate(const msg::ModeCommand& cmd, const std::string& why,
                                                std::uint64_t now_ns) {
  ++counters_.duplicate;
  Outcome out;
  std::ostringstream text;
  text << why << " (" << command_name(cmd.requested_mode) << ") dropped; the acks of the first command "
       << cmd.command_id << " stand";
  out.log = budgeted(text.str(), now_ns);
  if (!out.log) return out;  // no event either: a flood of repeats must not flood the event topic
  msg::Event e;
  e.stamp_ns = now_ns;
  e.severity = msg::Severity::kWarning;
  e.code = kDuplicateCommandEvent;
  e.text = text.str().substr(0, msg::kEventTextMax);
  out.event = e;
  return out;
}

// The first ack about the command itself says how it was received (a LOCK
// may first FAIL the command it preempts).
void CommandIntake::count(const std::vector<msg::CommandAck>& acks, std::uint64_t command_id) {
  for (const auto& a : acks) {
    if (a.command_id != command_id) continue;
    if (a.stage == msg::AckStage::kRejected) {
      ++counters_.rejected;
    } else {
      ++counters_.accepted;
    }
    return;
  }
}

std::optional<std::string> CommandIntake::budgeted(const std::string& line, std::uint64_t now_ns) {
  if (!log_.allow(now_ns)) return std::nullopt;
  const auto left_out = log_.take_suppressed();
  if (left_out == 0) return line;
  return line + " (" + std::to_string(left_out) + " rejected or duplicate commands not logged before this one)";
}

}  // namespace mvip::health
