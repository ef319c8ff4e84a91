// Follows the acks of one command as they arrive on mvip/command_ack, with no
// DDS and no clock: which acks belong to the command, in which order, and when
// the command is finished.
//
// The topic is keep-last 1 per command id (QoS command_status), so a reader
// that takes late sees only the newest stage: ACCEPTED or EXECUTING can be
// skipped, never the final one. The tracker therefore accepts any stage that
// moves the command forward (ACCEPTED < EXECUTING < final) and ignores the
// rest: other ids, a stage seen again (the transient-local history repeats
// the last stage to every new reader), or a stage older than one already seen.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"

namespace mvip::ground {

struct CommandOutcome {
  msg::AckStage final_stage = msg::AckStage::kRejected;  // kCompleted, kFailed, kRejected
  bool timed_out = false;            // no final ack within the wait
  std::string reason;
  std::vector<msg::CommandAck> stages;  // every ack seen for this id, in order
};

// A stage's place in a command's life: ACCEPTED 1, EXECUTING 2, and 3 for the
// final stages COMPLETED, FAILED and REJECTED, which end it.
int stage_rank(msg::AckStage stage);
bool is_final(msg::AckStage stage);

class AckTracker {
 public:
  // Throws std::invalid_argument for id 0 (reserved: "no command").
  explicit AckTracker(std::uint64_t command_id);

  // One ack off the bus. True if it is a new stage of this command (report
  // it); false if it is ignored (see above), and then nothing changes.
  bool offer(const msg::CommandAck& ack);

  bool finished() const;
  std::uint64_t command_id() const { return command_id_; }
  const std::vector<msg::CommandAck>& stages() const { return stages_; }

  // The outcome so far. Before a final stage: timed_out, with a reason that
  // names the command, `waited_s` and the last stage seen.
  CommandOutcome outcome(double waited_s) const;

 private:
  std::uint64_t command_id_;
  std::vector<msg::CommandAck> stages_;
};

}  // namespace mvip::ground
