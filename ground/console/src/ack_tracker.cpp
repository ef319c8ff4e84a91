#include "mvip/ground/ack_tracker.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mvip::ground {
int stage_rank(msg::AckStage stage) {
  switch (stage) {
    case msg::AckStage::kAccepted: return 1;
    case msg::AckStage::kExecuting: return 2;
    default: return 3;  // COMPLETED, FAILED, REJECTED
  }
}

bool is_final(msg::AckStage stage) { return stage_rank(stage) == 3; }

AckTracker::AckTracker(std::uint64_t command_id) : command_id_(command_id) {
  if (command_id == 0) throw std::invalid_argument("AckTracker: command id 0 is reserved (no command)");
}

bool AckTracker::offer(const msg::CommandAck& ack) {
  if (ack.command_id != command_id_ || finished()) return false;
  if (!stages_.empty() && stage_rank(ack.stage) <= stage_rank(stages_.back().stage)) return false;
  stages_.push_back(ack);
  return true;
}

bool AckTracker::finished() const { return !stages_.empty() && is_final(stages_.back().stage); }

CommandOutcome AckTracker::outcome(double waited_s) const {
  CommandOutcome out;
  out.stages = stages_;
  if (finished()) {
    out.final_stage = stages_.back().stage;
    out.reason = stages_.back().reason;
    return out;
  }
  out.timed_out = true;
  const std::string last = stages_.empty() ? "none" : msg::to_string(stages_.back().stage);
  out.reason = fmt::format("no final ack for command {} within {:.1f} s (last stage seen: {})", command_id_,
                           waited_s, last);
  return out;
}

}  // namespace mvip::ground
