// Latency samples of one measurement and their percentiles. Stores every
// sample (a 60 s run at 2 kHz is 120 000 of them, 1 MB), because p99.9 of a
// few hundred thousand samples must be exact, not an estimate.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mvip::latency {

struct LatencySummary {
  std::size_t count = 0;
  // Nearest-rank percentiles in nanoseconds; all zero when count == 0.
  std::uint64_t p50 = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;
  double mean = 0.0;
};

class LatencySamples {
 public:
  explicit LatencySamples(std::size_t expected = 0) { samples_.reserve(expected); }
  void add(std::uint64_t ns) { samples_.push_back(ns); }
  std::size_t size() const { return samples_.size(); }
  LatencySummary summarize() const;
  std::vector<std::uint64_t> sorted() const;

 private:
  std::vector<std::uint64_t> samples_;
};

// Nearest-rank percentile of sorted `v` (q in [0, 1]); 0 for an empty v.
std::uint64_t nearest_rank(const std::vector<std::uint64_t>& sorted, double q);

struct CdfPoint {
  std::uint64_t ns = 0;
  double fraction = 0.0;  // of samples <= ns
};
// At most about `points` points of the empirical CDF of `sorted` (evenly in
// rank, plus every sample of the last 0.1 %, where the tail that matters
// for a deadline is), always ending with the maximum.
std::vector<CdfPoint> cdf(const std::vector<std::uint64_t>& sorted, std::size_t points);

}  // namespace mvip::latency
