// Health's ModeCommand intake: the CommandGate, then the ModeManager, with
// the counters ModeState carries and a log that a flood cannot fill
// (docs/operations.md, "Command intake"). DDS-free, explicit times.
//
//   gate REJECTED   -> one REJECTED ack with the gate's reason
//   gate duplicate  -> no ack (the first command's acks stand), event 700
//   gate pass       -> the ModeManager's acks (REJECTED with a reason when
//                      it refuses: an unknown kind or mode value, a bad
//                      timeout, the transition table, busy, preconditions)
// Every outcome is counted; rejections and duplicates are logged (and
// duplicates raised as events) at most log_lines_per_s a second, the next
// line saying how many were left out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/health/command_gate.hpp"
#include "mvip/health/mode_manager.hpp"
#include "mvip/runtime/log_budget.hpp"

namespace mvip::health {

// Event code of a command dropped as a duplicate id (published as an Event,
// not as an ack, so that the acks of the first command stand).
inline constexpr std::uint32_t kDuplicateCommandEvent = 700;  // docs/icd.md event codes

// The intake's counters since start (carried in ModeState).
struct CommandCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;      // any REJECTED ack, gate's or mode manager's
  std::uint64_t rate_limited = 0;  // of rejected
  std::uint64_t stale = 0;         // of rejected
  std::uint64_t duplicate = 0;     // dropped with no ack
  bool operator==(const CommandCounters&) const = default;
};

struct CommandIntakeConfig {
  CommandGateConfig gate{};
  std::uint32_t log_lines_per_s = 5;  // rejected and duplicate commands, together
};

class CommandIntake {
 public:
  explicit CommandIntake(CommandIntakeConfig config = {}) : gate_(config.gate), log_(config.log_lines_per_s) {}

  struct Outcome {
    std::vector<msg::CommandAck> acks;  // to publish on mvip/command_ack
    std::optional<msg::Event> event;    // duplicate notice (seq left 0), when the log budget allows
    std::optional<std::string> log;     // a line for a rejection or duplicate, when the budget allows
  };
  Outcome handle(ModeManager& manager, const msg::ModeCommand& cmd, std::uint64_t now_ns);

  const CommandCounters& counters() const { return counters_; }
  // Writes the counters into a ModeState's command fields.
  void fill(msg::ModeState& state) const;

 private:
  Outcome duplicate(const msg::ModeCommand& cmd, const std::string& why, std::uint64_t now_ns);
  void count(const std::vector<msg::CommandAck>& acks, std::uint64_t command_id);
  std::optional<std::string> budgeted(const std::string& line, std::uint64_t now_ns);

  CommandGate gate_;
  runtime::LogBudget log_;
  CommandCounters counters_;
};

}  // namespace mvip::health
