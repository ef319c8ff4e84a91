// The platform's mode state machine (docs/operations.md, "Modes"). Driven
// by plain calls with explicit times: no clock, no thread, no DDS. Every
// call returns the command acks it produced, in order; mode-change and
// emergency events queue until take_events().
//
// One command executes at a time. A LOCK command preempts it (the preempted
// command FAILS naming the LOCK); any other command meanwhile is REJECTED.
// An emergency lock preempts everything (the command FAILS with its reason).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/health/mode_manager_config.hpp"
#include "mvip/health/platform_observation.hpp"
#include "mvip/health/settle_tracker.hpp"

namespace mvip::health {

// Event code of an acknowledged emergency lock (docs/icd.md event codes).
inline constexpr std::uint32_t kFaultAcknowledgedEvent = 410;

class ModeManager {
 public:
  // Starts LOCKED. Throws std::invalid_argument naming a bad config field.
  explicit ModeManager(ModeManagerConfig config = {}, std::uint64_t start_ns = 0);

  // One ModeCommand: [ACCEPTED, EXECUTING (, COMPLETED|FAILED)], possibly
  // preceded by the FAILED ack of a command a LOCK preempts, or [REJECTED]
  // alone with a reason naming the current mode and the commands it accepts.
  // An ACK_FAULT command in EMERGENCY_LOCKED, once the fault has cleared,
  // completes at once and moves the mode to LOCKED; LEVITATE is refused in
  // EMERGENCY_LOCKED until then.
  // Duplicate ids, freshness and rates are the CommandIntake's (one issuer's
  // ids, not the manager's state): handle() judges the command itself.
  std::vector<msg::CommandAck> handle(const msg::ModeCommand& cmd, std::uint64_t now_ns);

  // The REJECTED ack for `cmd` refused for `why` (by the intake): the reason
  // names the current mode and the commands it accepts, like handle()'s.
  msg::CommandAck rejection(const msg::ModeCommand& cmd, const std::string& why, std::uint64_t now_ns) const;

  // One observation: completes the executing command when its goal holds,
  // fails it once its deadline has passed.
  std::vector<msg::CommandAck> update(const PlatformObservation& obs, std::uint64_t now_ns);

  // From FDIR: clamp now. The executing command FAILS with `reason`.
  // Idempotent while EMERGENCY_LOCKED.
  std::vector<msg::CommandAck> order_emergency_lock(const std::string& reason, std::uint64_t now_ns);

  // The coils allocation may use (from the FaultMonitor), carried in ModeState.
  void set_coil_health(std::uint8_t mask, std::uint64_t now_ns);

  msg::ModeState state() const;
  msg::Mode mode() const { return mode_; }
  // When the executing command (or an uncommanded LOCKING) times out.
  std::optional<std::uint64_t> deadline_ns() const;
  // Events since the last call (code 100 mode changed, 400 emergency lock).
  std::vector<msg::Event> take_events();

 private:
  struct Active {
    msg::ModeCommand cmd;
    std::uint64_t deadline_ns;
  };

  std::optional<std::string> refusal(const msg::ModeCommand& cmd) const;
  std::optional<std::string> timeout_refusal(const msg::ModeCommand& cmd) const;
  std::optional<std::string> busy_refusal(const msg::ModeCommand& cmd) const;
  std::optional<std::string> ack_fault_refusal(const msg::ModeCommand& cmd) const;
  std::vector<msg::CommandAck> acknowledge_fault(const msg::ModeCommand& cmd, std::uint64_t now_ns);
  std::optional<std::string> precondition_refusal(msg::Mode requested) const;
  std::vector<msg::CommandAck> start(const msg::ModeCommand& cmd, std::uint64_t now_ns);
  void track_lift_off(const PlatformObservation& obs, std::uint64_t now_ns);
  void check_goal(std::uint64_t now_ns, std::vector<msg::CommandAck>& acks);
  void check_deadline(std::uint64_t now_ns, std::vector<msg::CommandAck>& acks);
  std::string goal_progress() const;
  double timeout_for(const msg::ModeCommand& cmd) const;
  msg::CommandAck ack(const msg::ModeCommand& cmd, msg::AckStage stage, std::uint64_t now_ns,
                      const std::string& reason = {}) const;
  msg::CommandAck finish(msg::AckStage stage, std::uint64_t now_ns, const std::string& reason = {});
  void enter_locking(std::uint64_t now_ns);
  void enter_emergency(const std::string& reason, std::uint64_t now_ns);
  void set_mode(msg::Mode mode, std::uint64_t now_ns);
  void touch(std::uint64_t now_ns);
  void emit(msg::Severity severity, std::uint32_t code, const std::string& text, std::uint64_t now_ns);

  ModeManagerConfig config_;
  msg::Mode mode_ = msg::Mode::kLocked;
  std::uint64_t seq_ = 0;
  std::uint64_t stamp_ns_ = 0;
  std::uint8_t coil_mask_ = 0xFF;
  std::optional<Active> active_;
  std::optional<std::uint64_t> locking_deadline_ns_;  // uncommanded LOCKING (after a failed LEVITATE)
  PlatformObservation last_obs_;
  bool fault_cleared_ = true;  // false from an emergency order until an observation shows no fault
  std::string emergency_reason_;  // of the last emergency lock, for the operator
  SettleTracker settle_;
  std::optional<double> lifted_off_since_s_;  // continuously lifted off since (the observation's clock)
  bool following_faded_ = false;  // lifted off for lift_off_follow_s: control no longer follows the stator
  std::vector<msg::Event> events_;
  std::uint64_t event_seq_ = 0;
};

}  // namespace mvip::health
