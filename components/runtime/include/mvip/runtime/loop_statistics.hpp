// Timing statistics of a periodic loop, measured by the loop itself and
// reported in HealthStatus.loop. Fixed memory (a ring of recent latencies),
// O(1) per cycle; percentiles are computed only when a report is made.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "mvip/bus/messages.hpp"

namespace mvip::runtime {

class LoopStatisticsTracker {
 public:
  static constexpr std::size_t kWindow = 4096;  // latencies kept for percentiles

  // period_ns: the loop's nominal period; a cycle whose latency exceeds it
  // counts as a deadline miss. Throws std::invalid_argument if 0.
  explicit LoopStatisticsTracker(std::uint64_t period_ns);

  // One loop iteration: `input_stamp_ns` is when its input was produced,
  // `done_ns` when its output left. Both on the same clock.
  void record(std::uint64_t input_stamp_ns, std::uint64_t done_ns);

  // Counters since start, jitter over all cycles, percentiles over the window.
  msg::LoopStatistics snapshot() const;

 private:
  std::uint64_t period_ns_;
  std::uint64_t cycles_ = 0;
  std::uint64_t misses_ = 0;
  std::uint64_t last_done_ns_ = 0;
  double jitter_sq_sum_us2_ = 0.0;
  std::uint64_t jitter_count_ = 0;
  double max_latency_us_ = 0.0;
  std::array<float, kWindow> latencies_us_{};
};

}  // namespace mvip::runtime
