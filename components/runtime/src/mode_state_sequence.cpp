#include "mvip/runtime/mode_state_sequence.hpp"

namespace mvip::runtime {

namespace {
bool clamped(msg::Mode m) { return m == msg::Mode::kLocked || m == msg::Mode::kEmergencyLocked; }
}  // namespace

ModeStateSequence::Verdict ModeStateSequence::judge(const msg::ModeState& s) {
  if (s.epoch == 0) return refuse(Verdict::kNoEpoch);
  Verdict verdict = Verdict::kApplied;
  if (epoch_ == 0) {
    verdict = Verdict::kFollowed;
  } else if (s.epoch < epoch_) {
    return refuse(Verdict::kStaleEpoch);
  } else if (s.epoch > epoch_) {
    if (!clamped(s.mode)) return refuse(Verdict::kUnclampedRestart);
    verdict = Verdict::kFollowed;
  } else if (s.seq <= seq_) {
    return refuse(Verdict::kOutOfSequence);
  }
  epoch_ = s.epoch;
  seq_ = s.seq;
  return verdict;
}

std::string ModeStateSequence::describe(Verdict v, const msg::ModeState& s) const {
  const std::string sample = "ModeState seq " + std::to_string(s.seq) + " of epoch " + std::to_string(s.epoch) +
                             " (" + msg::to_string(s.mode) + ")";
  switch (v) {
    case Verdict::kApplied: return sample + " applied";
    case Verdict::kFollowed: return sample + ": following this mode manager";
    case Verdict::kNoEpoch: return sample + " refused: epoch 0 is no mode manager's";
    case Verdict::kOutOfSequence:
      return sample + " refused: not above the last applied seq " + std::to_string(seq_);
    case Verdict::kStaleEpoch:
      return sample + " refused: older than the followed manager's epoch " + std::to_string(epoch_);
    case Verdict::kUnclampedRestart:
      return sample + " refused: a restarted mode manager is followed from its first LOCKED or EMERGENCY_LOCKED state";
  }
  return sample;
}

}  // namespace mvip::runtime
