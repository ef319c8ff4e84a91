#include "mvip/runtime/loop_statistics.hpp"

#include <time.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace mvip::runtime {

// ---------------------------------------------------------------- histogram

namespace {

constexpr int kSubBits = 6;                         // 64 bins per octave
constexpr std::uint64_t kExact = 2u << kSubBits;    // below 128 ns: one bin per ns

}  // namespace

// v >= 128 with its top bit at position m (>= 7): bin (m - 5) * 64 + the next
// six bits. Contiguous with the exact bins: m = 7 starts at bin 128.
std::size_t LatencyHistogram::bin_of(std::uint64_t ns) {
  if (ns < kExact) return static_cast<std::size_t>(ns);
  const int m = std::bit_width(ns) - 1;
  const std::uint64_t sub = (ns >> (m - kSubBits)) & ((1u << kSubBits) - 1);
  const std::size_t bin = static_cast<std::size_t>(m - kSubBits + 1) * (1u << kSubBits) + sub;
  return std::min(bin, kBins - 1);
}

std::uint64_t LatencyHistogram::bin_low_ns(std::size_t bin) {
  if (bin < kExact) return bin;
  const int m = static_cast<int>(bin >> kSubBits) + kSubBits - 1;
  const std::uint64_t sub = bin & ((1u << kSubBits) - 1);
  return ((1ull << kSubBits) + sub) << (m - kSubBits);
}

std::uint64_t LatencyHistogram::bin_width_ns(std::size_t bin) {
  if (bin < kExact) return 1;
  const int m = static_cast<int>(bin >> kSubBits) + kSubBits - 1;
  return 1ull << (m - kSubBits);
}

void LatencyHistogram::clear() {
  counts_.fill(0);
  total_ = 0;
}

void LatencyHistogram::percentiles_ns(std::span<const double> ps, std::uint64_t max_ns,
                                      std::span<std::uint64_t> out) const {
  std::fill(out.begin(), out.end(), 0);
  if (total_ == 0) return;
  std::size_t next = 0;
  std::uint64_t seen = 0;
  auto rank = [&](double p) {  // 1-based rank of the p-quantile: ceil(p * n), in [1, n]
    const double r = std::ceil(p * static_cast<double>(total_) - 1e-9);
    return std::clamp<std::uint64_t>(static_cast<std::uint64_t>(std::max(r, 1.0)), 1, total_);
  };
  for (std::size_t bin = 0; bin < kBins && next < ps.size(); ++bin) {
    seen += counts_[bin];
    while (next < ps.size() && seen >= rank(ps[next])) {
      // The last bin also holds everything longer than it: there the max is the better answer.
      const std::uint64_t mid = bin == kBins - 1 ? max_ns : bin_low_ns(bin) + bin_width_ns(bin) / 2;
      out[next++] = std::min(mid, max_ns);
    }
  }
}

// ---------------------------------------------------------------- tracker

namespace {

constexpr std::array<double, 3> kWindowPercentiles{0.50, 0.99, 0.999};

double us(std::uint64_t ns) { return static_cast<double>(ns) * 1e-3; }

}  // namespace

std::uint64_t LoopStatisticsTracker::calling_thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

LoopStatisticsTracker::LoopStatisticsTracker(std::uint64_t period_ns, ThreadCpuClock thread_cpu)
    : period_ns_(period_ns), thread_cpu_(thread_cpu) {
  if (period_ns == 0) throw std::invalid_argument("LoopStatisticsTracker: period must be > 0");
  if (thread_cpu == nullptr) throw std::invalid_argument("LoopStatisticsTracker: thread CPU clock must not be null");
}

void LoopStatisticsTracker::record(std::uint64_t input_stamp_ns, std::uint64_t done_ns) {
  // A clock step backwards must not turn into a huge unsigned latency.
  const std::uint64_t latency_ns = done_ns > input_stamp_ns ? done_ns - input_stamp_ns : 0;
  Window closed;
  const bool closing = window_open_ && done_ns >= window_start_ns_ + kWindowNs;
  if (closing) closed = close_window(done_ns);
  if (!window_open_) start_window(done_ns);

  const bool miss = latency_ns > period_ns_;
  misses_ += miss;
  window_misses_ += miss;
  max_latency_ns_ = std::max(max_latency_ns_, latency_ns);
  window_max_ns_ = std::max(window_max_ns_, latency_ns);
  window_.add(latency_ns);
  if (cycles_ > 0 && done_ns > last_done_ns_) {
    const double dev_us = (static_cast<double>(done_ns - last_done_ns_) - static_cast<double>(period_ns_)) * 1e-3;
    jitter_sq_sum_us2_ += dev_us * dev_us;
    ++jitter_count_;
  }
  last_done_ns_ = done_ns;
  ++cycles_;
  publish(closing ? &closed : nullptr);
}

void LoopStatisticsTracker::start_window(std::uint64_t done_ns) {
  window_open_ = true;
  window_start_ns_ = done_ns;
  mark_thread_ = pthread_self();
  mark_cpu_ns_ = thread_cpu_();
  mark_done_ns_ = done_ns;
}

// Called by the first cycle at or after the window's end, before it counts:
// the window holds exactly the cycles that completed inside it. After a
// stall of several windows the next one starts at the last boundary before
// done_ns, so windows stay on the one-second grid of the first cycle.
LoopStatisticsTracker::Window LoopStatisticsTracker::close_window(std::uint64_t done_ns) {
  Window w;
  w.end_ns = window_start_ns_ + kWindowNs;
  w.cycles = static_cast<std::uint32_t>(window_.total());
  w.misses = window_misses_;
  w.max_ns = window_max_ns_;
  window_.percentiles_ns(kWindowPercentiles, window_max_ns_, w.p50_p99_p999_ns);
  w.thread_cpu_percent = thread_cpu_percent_since_mark(done_ns);
  window_.clear();
  window_misses_ = 0;
  window_max_ns_ = 0;
  window_start_ns_ += (done_ns - window_start_ns_) / kWindowNs * kWindowNs;
  return w;
}

// CPU share of this thread since the previous boundary, and a new mark. If
// another thread made that mark, the figure would mix two threads: unknown.
double LoopStatisticsTracker::thread_cpu_percent_since_mark(std::uint64_t done_ns) {
  const pthread_t self = pthread_self();
  const std::uint64_t cpu_ns = thread_cpu_();
  double percent = -1.0;
  if (pthread_equal(self, mark_thread_) && done_ns > mark_done_ns_ && cpu_ns >= mark_cpu_ns_) {
    percent = 100.0 * static_cast<double>(cpu_ns - mark_cpu_ns_) / static_cast<double>(done_ns - mark_done_ns_);
  }
  mark_thread_ = self;
  mark_cpu_ns_ = cpu_ns;
  mark_done_ns_ = done_ns;
  return percent;
}

// Seqlock writer: odd while the fields change. The loop thread is the only
// writer, so the stores need no read-modify-write and never wait.
void LoopStatisticsTracker::publish(const Window* closed) {
  const std::uint64_t s = seq_.load(std::memory_order_relaxed);
  seq_.store(s + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  constexpr auto r = std::memory_order_relaxed;
  out_.cycles.store(cycles_, r);
  out_.misses.store(misses_, r);
  out_.jitter_rms_us.store(jitter_count_ ? std::sqrt(jitter_sq_sum_us2_ / static_cast<double>(jitter_count_)) : 0.0, r);
  out_.max_latency_ns.store(max_latency_ns_, r);
  if (closed != nullptr) {
    out_.window_end_ns.store(closed->end_ns, r);
    out_.window_cycles.store(closed->cycles, r);
    out_.window_misses.store(closed->misses, r);
    for (std::size_t i = 0; i < closed->p50_p99_p999_ns.size(); ++i) {
      out_.window_percentiles_ns[i].store(closed->p50_p99_p999_ns[i], r);
    }
    out_.window_max_ns.store(closed->max_ns, r);
    out_.thread_cpu_percent.store(closed->thread_cpu_percent, r);
  }
  seq_.store(s + 2, std::memory_order_release);
}

msg::LoopStatistics LoopStatisticsTracker::snapshot() const {
  constexpr auto r = std::memory_order_relaxed;
  msg::LoopStatistics s;
  for (;;) {
    const std::uint64_t before = seq_.load(std::memory_order_acquire);
    s.cycles = out_.cycles.load(r);
    s.deadline_misses = out_.misses.load(r);
    s.period_jitter_rms_us = out_.jitter_rms_us.load(r);
    s.latency_max_us = us(out_.max_latency_ns.load(r));
    s.last_second_end_ns = out_.window_end_ns.load(r);
    s.last_second_cycles = out_.window_cycles.load(r);
    s.last_second_misses = out_.window_misses.load(r);
    s.last_second_p50_us = us(out_.window_percentiles_ns[0].load(r));
    s.last_second_p99_us = us(out_.window_percentiles_ns[1].load(r));
    s.last_second_p999_us = us(out_.window_percentiles_ns[2].load(r));
    s.last_second_max_us = us(out_.window_max_ns.load(r));
    s.loop_thread_cpu_percent = out_.thread_cpu_percent.load(r);
    std::atomic_thread_fence(std::memory_order_acquire);
    if ((before & 1u) == 0 && seq_.load(r) == before) return s;
  }
}

}  // namespace mvip::runtime
