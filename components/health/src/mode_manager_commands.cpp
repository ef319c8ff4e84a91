// ModeManager: command intake (validation, the table, preconditions, start).
#include <cmath>
#include <sstream>

#include "mvip/health/mode_manager.hpp"
#include "mvip/health/mode_rules.hpp"

namespace mvip::health {

using msg::AckStage;
using msg::Mode;

namespace {

std::string truncated(std::string s, std::size_t bound) {
  if (s.size() > bound) s.resize(bound);
  return s;
}

}  // namespace

std::vector<msg::CommandAck> ModeManager::handle(const msg::ModeCommand& cmd, std::uint64_t now_ns) {
  if (auto why = refusal(cmd)) return {rejection(cmd, *why, now_ns)};
  return start(cmd, now_ns);
}

msg::CommandAck ModeManager::rejection(const msg::ModeCommand& cmd, const std::string& why,
                                       std::uint64_t now_ns) const {
  const std::string accepts = active_ ? std::string("LOCK") : allowed_commands(mode_);
  std::ostringstream reason;
  reason << why << "; mode " << msg::to_string(mode_) << " accepts: " << accepts;
  return ack(cmd, AckStage::kRejected, now_ns, reason.str());
}

// Why `cmd` is rejected, in the order an operator would fix things.
std::optional<std::string> ModeManager::refusal(const msg::ModeCommand& cmd) const {
  std::ostringstream why;
  const auto raw = static_cast<std::uint32_t>(cmd.requested_mode);
  if (cmd.command_id == 0) return "command id 0 is reserved (it means no command)";
  const auto kind = static_cast<std::uint32_t>(cmd.kind);
  if (kind >= msg::enum_count<msg::CommandKind>()) {
    why << "unknown command kind value " << kind;
    return why.str();
  }
  if (cmd.kind == msg::CommandKind::kAckFault) return ack_fault_refusal(cmd);
  if (!is_known_mode(raw)) {
    why << "unknown mode value " << raw;
    return why.str();
  }
  if (!is_commandable(cmd.requested_mode)) {
    why << msg::to_string(cmd.requested_mode) << " is entered by the mode manager, not commanded";
    return why.str();
  }
  if (auto bad = timeout_refusal(cmd)) return bad;
  if (auto busy = busy_refusal(cmd)) return busy;
  if (mode_ == Mode::kEmergencyLocked && cmd.requested_mode == Mode::kLevitate) {
    return "emergency lock not acknowledged: send ack-fault once the fault has cleared (locked because: " +
           emergency_reason_ + ")";
  }
  if (!table_allows(mode_, cmd.requested_mode)) {
    why << command_name(cmd.requested_mode) << " is not allowed from " << msg::to_string(mode_);
    return why.str();
  }
  return precondition_refusal(cmd.requested_mode);
}

std::optional<std::string> ModeManager::timeout_refusal(const msg::ModeCommand& cmd) const {
  if (cmd.timeout_s >= 0.0 && cmd.timeout_s <= config_.timeouts.max_timeout_s) return std::nullopt;
  std::ostringstream why;
  why << "timeout_s " << cmd.timeout_s << " outside [0, " << config_.timeouts.max_timeout_s << "] (0 = default)";
  return why.str();
}

std::optional<std::string> ModeManager::busy_refusal(const msg::ModeCommand& cmd) const {
  if (!active_ || (cmd.kind == msg::CommandKind::kModeChange && cmd.requested_mode == Mode::kLocked)) {
    return std::nullopt;
  }
  std::ostringstream why;
  why << "busy: command " << active_->cmd.command_id << " (" << command_name(active_->cmd.requested_mode)
      << ") is executing; only LOCK preempts it";
  return why.str();
}

// ACK_FAULT: the operator takes note of an emergency lock whose cause has
// gone. Only then may the platform leave it (to LOCKED, then LEVITATE as usual).
std::optional<std::string> ModeManager::ack_fault_refusal(const msg::ModeCommand& cmd) const {
  if (auto why = timeout_refusal(cmd)) return why;
  if (auto why = busy_refusal(cmd)) return why;
  if (mode_ != Mode::kEmergencyLocked) {
    return std::string("no emergency lock to acknowledge (mode ") + msg::to_string(mode_) + ")";
  }
  if (!fault_cleared_ || last_obs_.fault_active) {
    return "fault still active: " + (last_obs_.fault_reason.empty() ? std::string("awaiting a fault-free observation")
                                                                   : last_obs_.fault_reason);
  }
  return std::nullopt;
}

std::optional<std::string> ModeManager::precondition_refusal(Mode requested) const {
  if (requested == Mode::kLevitate && mode_ != Mode::kIsolate) {
    if (!fault_cleared_ || last_obs_.fault_active) {
      return "fault not cleared: " + (last_obs_.fault_reason.empty() ? std::string("awaiting a fault-free observation")
                                                                    : last_obs_.fault_reason);
    }
    if (!last_obs_.controllable) return "healthy coils cannot produce all six wrench directions";
    if (!last_obs_.loop_running) return "the flight loop is not running (" + last_obs_.loop_idle_reason + ")";
  }
  if (requested == Mode::kIsolate && !settle_.settled()) {
    std::ostringstream why;
    const auto& t = config_.settled;
    why << "floater not settled at the centre (needs " << (settle_.judging_slow_motion() ? "slow " : "") << "|pos| <= "
        << t.position_m * 1e6 << " um, |angle| <= "
        << t.angle_rad * 1e3 << " mrad, |vel| <= " << t.velocity_mps * 1e3 << " mm/s, |rate| <= "
        << t.rate_radps * 1e3 << " mrad/s for " << t.hold_s << " s)";
    return why.str();
  }
  return std::nullopt;
}

std::vector<msg::CommandAck> ModeManager::acknowledge_fault(const msg::ModeCommand& cmd, std::uint64_t now_ns) {
  std::vector<msg::CommandAck> acks{ack(cmd, AckStage::kAccepted, now_ns), ack(cmd, AckStage::kExecuting, now_ns)};
  emit(msg::Severity::kWarning, kFaultAcknowledgedEvent,
       "emergency lock acknowledged by '" + cmd.issuer + "' (locked because: " + emergency_reason_ + ")", now_ns);
  set_mode(Mode::kLocked, now_ns);
  acks.push_back(ack(cmd, AckStage::kCompleted, now_ns));
  return acks;
}

std::vector<msg::CommandAck> ModeManager::start(const msg::ModeCommand& cmd, std::uint64_t now_ns) {
  if (cmd.kind == msg::CommandKind::kAckFault) return acknowledge_fault(cmd, now_ns);
  std::vector<msg::CommandAck> acks;
  if (active_) {
    acks.push_back(finish(AckStage::kFailed, now_ns,
                          "preempted by LOCK command " + std::to_string(cmd.command_id)));
  }
  acks.push_back(ack(cmd, AckStage::kAccepted, now_ns));
  const auto timeout_ns = static_cast<std::uint64_t>(std::llround(timeout_for(cmd) * 1e9));
  active_ = Active{cmd, now_ns + timeout_ns};
  touch(now_ns);
  const Mode requested = cmd.requested_mode;
  if (requested == Mode::kLocked && (mode_ == Mode::kLocked || mode_ == Mode::kEmergencyLocked)) {
    acks.push_back(ack(cmd, AckStage::kExecuting, now_ns));
    acks.push_back(finish(AckStage::kCompleted, now_ns));  // already clamped, coils off
    return acks;
  }
  if (requested == Mode::kLocked && !last_obs_.controllable) {
    // Never attempt a controlled return without full authority: clamp at once.
    acks.push_back(ack(cmd, AckStage::kExecuting, now_ns));
    const std::string reason = "platform uncontrollable: emergency lock instead of a controlled return";
    acks.push_back(finish(AckStage::kFailed, now_ns, reason));
    enter_emergency(reason, now_ns);
    return acks;
  }
  if (requested == Mode::kLocked) {
    locking_deadline_ns_.reset();  // the command's own deadline governs now
    set_mode(Mode::kLocking, now_ns);
  } else {
    settle_.reset();  // the goal needs a fresh settle in the new mode
    set_mode(requested, now_ns);
  }
  acks.push_back(ack(cmd, AckStage::kExecuting, now_ns));
  return acks;
}

double ModeManager::timeout_for(const msg::ModeCommand& cmd) const {
  if (cmd.timeout_s > 0.0) return cmd.timeout_s;
  const auto& t = config_.timeouts;
  switch (cmd.requested_mode) {
    case Mode::kLevitate: return t.levitate_s;
    case Mode::kIsolate: return t.isolate_s;
    case Mode::kCalibrate: return t.calibrate_s;
    default: return t.lock_s;
  }
}

msg::CommandAck ModeManager::ack(const msg::ModeCommand& cmd, AckStage stage, std::uint64_t now_ns,
                                 const std::string& reason) const {
  msg::CommandAck a;
  a.command_id = cmd.command_id;
  a.stage = stage;
  a.requested_mode = cmd.requested_mode;
  a.current_mode = mode_;
  a.stamp_ns = now_ns;
  a.issuer = truncated(cmd.issuer, msg::kIssuerMax);
  a.reason = truncated(reason, msg::kReasonMax);
  a.kind = cmd.kind;
  a.ack_slot = msg::ack_slot_of(cmd.command_id);
  return a;
}

}  // namespace mvip::health
