#include "mvip/runtime/loop_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mvip::runtime {

LoopStatisticsTracker::LoopStatisticsTracker(std::uint64_t period_ns) : period_ns_(period_ns) {
  if (period_ns == 0) throw std::invalid_argument("LoopStatisticsTracker: period must be > 0");
}

void LoopStatisticsTracker::record(std::uint64_t input_stamp_ns, std::uint64_t done_ns) {
  // A clock step backwards must not turn into a huge unsigned latency.
  const std::uint64_t latency_ns = done_ns > input_stamp_ns ? done_ns - input_stamp_ns : 0;
  const double latency_us = static_cast<double>(latency_ns) * 1e-3;
  latencies_us_[cycles_ % kWindow] = static_cast<float>(latency_us);
  max_latency_us_ = std::max(max_latency_us_, latency_us);
  if (latency_ns > period_ns_) ++misses_;
  if (cycles_ > 0 && done_ns > last_done_ns_) {
    const double dev_us = (static_cast<double>(done_ns - last_done_ns_) - static_cast<double>(period_ns_)) * 1e-3;
    jitter_sq_sum_us2_ += dev_us * dev_us;
    ++jitter_count_;
  }
  last_done_ns_ = done_ns;
  ++cycles_;
}

msg::LoopStatistics LoopStatisticsTracker::snapshot() const {
  msg::LoopStatistics s;
  s.cycles = cycles_;
  s.deadline_misses = misses_;
  s.period_jitter_rms_us = jitter_count_ ? std::sqrt(jitter_sq_sum_us2_ / static_cast<double>(jitter_count_)) : 0.0;
  s.latency_max_us = max_latency_us_;
  const std::size_t n = std::min<std::uint64_t>(cycles_, kWindow);
  if (n == 0) return s;
  std::vector<float> sorted(latencies_us_.begin(), latencies_us_.begin() + static_cast<std::ptrdiff_t>(n));
  auto pct = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n))) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
    return static_cast<double>(sorted[k]);
  };
  s.latency_p50_us = pct(0.50);
  s.latency_p99_us = pct(0.99);
  return s;
}

}  // namespace mvip::runtime
