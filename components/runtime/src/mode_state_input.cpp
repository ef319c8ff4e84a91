// InputFilter<msg::ModeState>: the sequence rules plus their log lines.
#include <spdlog/spdlog.h>

#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/latest_input.hpp"

namespace mvip::runtime {

bool InputFilter<msg::ModeState>::admit(const msg::ModeState& state) {
  const std::uint64_t last_epoch = sequence.epoch();
  const auto verdict = sequence.judge(state);
  if (verdict == ModeStateSequence::Verdict::kFollowed) {
    if (last_epoch != 0) {
      spdlog::warn("mode manager restarted (epoch {} -> {}): {}", last_epoch, state.epoch,
                   sequence.describe(verdict, state));
    } else {
      spdlog::info("{}", sequence.describe(verdict, state));
    }
  } else if (!ModeStateSequence::applies(verdict) && refusal_log.allow(monotonic_ns())) {
    const auto left_out = refusal_log.take_suppressed();
    spdlog::warn("{} ({} refused in all{})", sequence.describe(verdict, state), sequence.refused(),
                 left_out ? ", " + std::to_string(left_out) + " not logged" : std::string());
  }
  return ModeStateSequence::applies(verdict);
}

}  // namespace mvip::runtime
