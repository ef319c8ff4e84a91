// Which ModeState samples a consumer applies: the application's own check
// behind DDS access control (docs/icd.md, "ModeState sequence"). DDS-free,
// no clock: a pure function of the samples seen so far.
//
//   - epoch 0 is no mode manager's: refused;
//   - the first sample with an epoch is followed, whatever its mode (a
//     component started mid-flight must take the current mode);
//   - in the followed epoch, only a seq above the last applied one: a
//     repeat or an older sample is refused (the manager numbers every sample
//     it writes, the 1 Hz repeat included);
//   - a larger epoch is a restarted manager: followed from its first sample
//     in a clamped mode (LOCKED or EMERGENCY_LOCKED, where every manager
//     starts), so no new manager can make the platform float without having
//     been seen to start clamped; until then its samples are refused and,
//     with no sample applied, control's supervisor watch locks;
//   - a smaller epoch is a manager that was replaced: refused.
#pragma once

#include <cstdint>
#include <string>

#include "mvip/bus/messages.hpp"

namespace mvip::runtime {

class ModeStateSequence {
 public:
  enum class Verdict {
    kApplied,           // in sequence
    kFollowed,          // the first sample, or a restarted manager's first clamped one
    kNoEpoch,           // refused: epoch 0
    kOutOfSequence,     // refused: seq not above the last applied one
    kStaleEpoch,        // refused: an earlier manager's
    kUnclampedRestart,  // refused: a new manager's sample before one in a clamped mode
  };

  // Judges `state` and, when applied, makes it the last one.
  Verdict judge(const msg::ModeState& state);

  static bool applies(Verdict v) { return v == Verdict::kApplied || v == Verdict::kFollowed; }
  // For logs: "ModeState seq 4 of epoch 17 refused: not above the last applied seq 9".
  std::string describe(Verdict v, const msg::ModeState& state) const;

  std::uint64_t epoch() const { return epoch_; }  // 0 before the first applied sample
  std::uint64_t seq() const { return seq_; }
  std::uint64_t refused() const { return refused_; }

 private:
  Verdict refuse(Verdict v) {
    ++refused_;
    return v;
  }

  std::uint64_t epoch_ = 0;
  std::uint64_t seq_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace mvip::runtime
