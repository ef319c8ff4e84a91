// Sends one ModeCommand and follows its acks: the bus adapter around
// AckTracker. One client per console process; it owns a Writer<ModeCommand>,
// an Inbox<CommandAck> and a Reader<ModeState> (for the manager's clock,
// which issued_ns is on) on the participant it is given.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "mvip/bus/participant.hpp"
#include "mvip/ground/ack_tracker.hpp"
#include "mvip/ground/inbox.hpp"
#include "mvip/ground/manager_clock.hpp"

namespace mvip::ground {

// No health component is on the bus to take the command (nothing matched
// within the match timeout). The command was not sent.
class NoHealthError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandClient {
 public:
  CommandClient(bus::Participant& participant, std::string issuer);

  // Sends one ModeCommand (goal timeout goal_timeout_s, 0 = health's default),
  // follows its acks until a final stage or `wait` passes (then timed_out =
  // true). Calls on_stage for each new stage as it arrives. Throws
  // NoHealthError if no health reader matched within the match timeout.
  CommandOutcome command_mode(msg::Mode mode, double goal_timeout_s, std::chrono::milliseconds wait,
                              const std::function<void(const msg::CommandAck&)>& on_stage = {});
  // The same for any command kind; ACK_FAULT ignores `mode` (sent as LOCKED).
  CommandOutcome command(msg::CommandKind kind, msg::Mode mode, double goal_timeout_s, std::chrono::milliseconds wait,
                         const std::function<void(const msg::CommandAck&)>& on_stage = {});

  // How long to wait for health's endpoints to match before sending (5 s:
  // discovery of a new process now and then waits for the peers' next
  // announcement, ~3 s).
  void set_match_timeout(std::chrono::milliseconds timeout) { match_timeout_ = timeout; }
  // Called once per command, right after it is first written (to print its
  // id and start the operator's clock at the moment it left).
  void on_sent(std::function<void(const msg::ModeCommand&)> hook) { on_sent_ = std::move(hook); }
  // The id of the last command sent (0 before any).
  std::uint64_t last_command_id() const { return last_id_; }

 private:
  void await_health();
  void hear_mode_states();
  msg::ModeCommand make_command(msg::CommandKind kind, msg::Mode mode, double goal_timeout_s);

  std::string issuer_;
  std::unique_ptr<bus::Writer<msg::ModeCommand>> writer_;
  Inbox<msg::CommandAck> acks_;
  // A plain reader, taken only when a command is made: its keep-last history
  // bounds what an idle client holds (an Inbox would queue every 1 Hz sample).
  std::unique_ptr<bus::Reader<msg::ModeState>> modes_;
  ManagerClock manager_clock_;
  std::chrono::milliseconds match_timeout_{5000};
  std::uint64_t last_id_ = 0;
  std::function<void(const msg::ModeCommand&)> on_sent_;
};

}  // namespace mvip::ground
