#include "latency_samples.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mvip::latency {

std::uint64_t nearest_rank(const std::vector<std::uint64_t>& sorted, double q) {
  if (sorted.empty()) return 0;
  // Rank ceil(q*n), 1-based: the smallest sample that at least a fraction q
  // of all samples do not exceed.
  const auto n = static_cast<double>(sorted.size());
  auto rank = static_cast<std::size_t>(std::ceil(q * n));
  rank = std::clamp<std::size_t>(rank, 1, sorted.size());
  return sorted[rank - 1];
}

LatencySummary LatencySamples::summarize() const {
  LatencySummary s;
  s.count = samples_.size();
  if (s.count == 0) return s;
  std::vector<std::uint64_t> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  s.p50 = nearest_rank(sorted, 0.50);
  s.p90 = nearest_rank(sorted, 0.90);
  s.p99 = nearest_rank(sorted, 0.99);
  s.p999 = nearest_rank(sorted, 0.999);
  s.max = sorted.back();
  s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(s.count);
  return s;
}

}  // namespace mvip::latency
