#include "mvip/ground/manager_clock.hpp"

#include <algorithm>

namespace mvip::ground {

void ManagerClock::heard(const msg::ModeState& state, std::uint64_t local_ns) {
  if (state.clock_ns == 0 || state.epoch == 0) return;  // not a mode manager's sample
  if (state.epoch != epoch_) {
    epoch_ = state.epoch;  // a restarted manager: its clock may be another computer's
    offset_ns_.reset();
  }
  const auto offset = static_cast<std::int64_t>(state.clock_ns - local_ns);
  offset_ns_ = offset_ns_ ? std::max(*offset_ns_, offset) : offset;
}

std::uint64_t ManagerClock::now_ns(std::uint64_t local_ns) const {
  return local_ns + static_cast<std::uint64_t>(offset_ns_.value_or(0));
}

}  // namespace mvip::ground
