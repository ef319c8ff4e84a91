// Timing statistics of a periodic loop, measured by the loop itself and
// reported in HealthStatus.loop (idl/common.idl says what each field means).
//
// Two threads share a tracker: the loop thread calls record() once per cycle,
// a housekeeping thread calls snapshot() whenever it reports. record() is
// wait-free and never allocates, locks or makes a system call but one: when
// a cycle starts a new one-second window, that cycle closes the old one (a
// fixed pass over the histogram, about 1 us, once a second) and reads the
// calling thread's CPU clock. snapshot() never blocks the loop: it reads
// through a seqlock and retries if the loop published meanwhile.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include <pthread.h>

#include "mvip/bus/messages.hpp"

namespace mvip::runtime {

// Log-spaced latency histogram over nanoseconds: exact below 128 ns, then 64
// bins per octave (each at most 1/64 = 1.6 % wide) up to 2^30 ns (1.07 s);
// longer latencies land in the last bin. Bin arithmetic is shifts only.
class LatencyHistogram {
 public:
  static constexpr std::size_t kBins = 1600;

  static std::size_t bin_of(std::uint64_t ns);
  static std::uint64_t bin_low_ns(std::size_t bin);    // smallest latency in the bin
  static std::uint64_t bin_width_ns(std::size_t bin);

  void add(std::uint64_t ns) {
    ++counts_[bin_of(ns)];
    ++total_;
  }
  void clear();
  std::uint64_t total() const { return total_; }
  // For each fraction ps[i] (0 < p <= 1): the latency below which that
  // fraction of the samples lie, as the middle of its bin, at most `max_ns`;
  // 0 when empty. One pass over the bins for all of them (ps ascending).
  void percentiles_ns(std::span<const double> ps, std::uint64_t max_ns, std::span<std::uint64_t> out) const;

 private:
  std::array<std::uint32_t, kBins> counts_{};
  std::uint64_t total_ = 0;
};

class LoopStatisticsTracker {
 public:
  static constexpr std::uint64_t kWindowNs = 1'000'000'000ull;  // the "last second"

  // CPU time of the calling thread, ns; replaceable so tests can drive it.
  using ThreadCpuClock = std::uint64_t (*)();
  static std::uint64_t calling_thread_cpu_ns();  // CLOCK_THREAD_CPUTIME_ID

  // period_ns: the loop's nominal period; a cycle whose latency exceeds it
  // counts as a deadline miss. Throws std::invalid_argument if 0.
  explicit LoopStatisticsTracker(std::uint64_t period_ns, ThreadCpuClock thread_cpu = &calling_thread_cpu_ns);

  // One loop iteration, on the loop thread: `input_stamp_ns` is when its
  // input was produced, `done_ns` when its output left, both on the same
  // monotonic clock. The loop thread's CPU share is measured between the
  // window ends it sees; if the calling thread changed (the middleware's
  // callback threads today), that window's share is -1, unknown.
  void record(std::uint64_t input_stamp_ns, std::uint64_t done_ns);

  // From any thread: a consistent copy of the counters since start and of
  // the last complete window, as one record() left them.
  msg::LoopStatistics snapshot() const;

 private:
  // The figures of one closed window, as published.
  struct Window {
    std::uint64_t end_ns = 0;
    std::uint32_t cycles = 0;
    std::uint32_t misses = 0;
    std::array<std::uint64_t, 3> p50_p99_p999_ns{};
    std::uint64_t max_ns = 0;
    double thread_cpu_percent = -1.0;
  };
  // Written by the loop thread only (relaxed stores between the seqlock's
  // two increments); read by snapshot() under the seqlock.
  struct Published {
    std::atomic<std::uint64_t> cycles{0};
    std::atomic<std::uint64_t> misses{0};
    std::atomic<double> jitter_rms_us{0.0};
    std::atomic<std::uint64_t> max_latency_ns{0};
    std::atomic<std::uint64_t> window_end_ns{0};
    std::atomic<std::uint32_t> window_cycles{0};
    std::atomic<std::uint32_t> window_misses{0};
    std::array<std::atomic<std::uint64_t>, 3> window_percentiles_ns{};
    std::atomic<std::uint64_t> window_max_ns{0};
    std::atomic<double> thread_cpu_percent{0.0};
  };

  void start_window(std::uint64_t done_ns);
  Window close_window(std::uint64_t done_ns);
  double thread_cpu_percent_since_mark(std::uint64_t done_ns);
  void publish(const Window* closed);

  const std::uint64_t period_ns_;
  const ThreadCpuClock thread_cpu_;

  // Loop thread state.
  std::uint64_t cycles_ = 0;
  std::uint64_t misses_ = 0;
  std::uint64_t max_latency_ns_ = 0;
  std::uint64_t last_done_ns_ = 0;
  double jitter_sq_sum_us2_ = 0.0;
  std::uint64_t jitter_count_ = 0;
  bool window_open_ = false;
  std::uint64_t window_start_ns_ = 0;
  std::uint32_t window_misses_ = 0;
  std::uint64_t window_max_ns_ = 0;
  LatencyHistogram window_;
  // CPU clock mark at the previous window boundary: on which thread, when.
  pthread_t mark_thread_{};
  std::uint64_t mark_cpu_ns_ = 0;
  std::uint64_t mark_done_ns_ = 0;

  std::atomic<std::uint64_t> seq_{0};  // odd while the loop thread publishes
  Published out_;
};

}  // namespace mvip::runtime
