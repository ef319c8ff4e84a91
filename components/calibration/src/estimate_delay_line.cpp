#include "mvip/calibration/estimate_delay_line.hpp"

#include <algorithm>

namespace mvip::calibration {

EstimateDelayLine::EstimateDelayLine(std::size_t delay_frames) : delay_(delay_frames) {
  held_.reserve(4 * delay_frames + 4);
}

void EstimateDelayLine::push(const msg::StateEstimate& estimate, std::vector<msg::StateEstimate>& out) {
  const auto at = std::lower_bound(held_.begin(), held_.end(), estimate.sensor_seq,
                                   [](const msg::StateEstimate& e, std::uint64_t seq) { return e.sensor_seq < seq; });
  if (at != held_.end() && at->sensor_seq == estimate.sensor_seq) return;  // a lock-step repeat
  held_.insert(at, estimate);
  const std::uint64_t newest = held_.back().sensor_seq;
  std::size_t due = 0;
  while (due < held_.size() && (held_[due].sensor_seq + delay_ <= newest || held_.size() - due > 4 * delay_ + 2)) {
    out.push_back(held_[due++]);
  }
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(due));
}

}  // namespace mvip::calibration
