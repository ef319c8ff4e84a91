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

std::vector<std::uint64_t> LatencySamples::sorted() const {
  std::vector<std::uint64_t> out = samples_;
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<CdfPoint> cdf(const std::vector<std::uint64_t>& sorted, std::size_t points) {
  std::vector<CdfPoint> out;
  const std::size_t n = sorted.size();
  if (n == 0 || points == 0) return out;
  const std::size_t step = std::max<std::size_t>(1, n / points);
  const std::size_t tail = n - std::min(n, std::max<std::size_t>(1, n / 1000));
  for (std::size_t i = 0; i < n; i = i < tail ? std::min(i + step, tail) : i + 1) {
    out.push_back({sorted[i], static_cast<double>(i + 1) / static_cast<double>(n)});
  }
  if (out.back().fraction < 1.0) out.push_back({sorted.back(), 1.0});
  return out;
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
