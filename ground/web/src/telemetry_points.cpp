#include "mvip/ground/web/telemetry_points.hpp"

#include <algorithm>

namespace mvip::ground::web {

void PointHistory::add(const std::string& key, Point p) {
  auto& q = points_[key];
  if (!q.empty() && p.t_ms < q.back().t_ms) return;  // out of order (a replayed or restarted source): dropped
  q.push_back(p);
  while (!q.empty() && q.front().t_ms < p.t_ms - window_ms_) q.pop_front();
}

std::vector<Point> PointHistory::query(const std::string& key, double start_ms, double end_ms,
                                       std::size_t max_points) const {
  const auto it = points_.find(key);
  if (it == points_.end() || max_points == 0) return {};
  const auto& q = it->second;
  const auto by_time = [](const Point& p, double t) { return p.t_ms < t; };
  const auto first = std::lower_bound(q.begin(), q.end(), start_ms, by_time);
  const auto last = std::upper_bound(q.begin(), q.end(), end_ms, [](double t, const Point& p) { return t < p.t_ms; });
  const auto n = static_cast<std::size_t>(std::distance(first, last));
  const std::size_t stride = n > max_points ? (n + max_points - 1) / max_points : 1;
  std::vector<Point> out;
  out.reserve(std::min(n, max_points));
  for (std::size_t i = 0; i < n; i += stride) out.push_back(*(first + static_cast<std::ptrdiff_t>(i)));
  return out;
}

std::size_t PointHistory::size(const std::string& key) const {
  const auto it = points_.find(key);
  return it == points_.end() ? 0 : it->second.size();
}

}  // namespace mvip::ground::web
