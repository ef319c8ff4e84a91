// Circular contouring (paper Fig. 13): tracking error per axis against the
// commanded point, and contour error against the commanded circle.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "channels.hpp"
#include "mvip/verification/metrics.hpp"

namespace mvip::verification {

ContourMetrics contour_metrics(const RunRecord& rec,
                               const std::function<std::array<double, 2>(std::uint64_t)>& reference,
                               double centre_x, double centre_y, double radius) {
  const char* who = "contour_metrics";
  detail::require_frames(rec, who);
  if (!reference) throw std::invalid_argument(std::string(who) + ": no reference function");
  if (!std::isfinite(centre_x) || !std::isfinite(centre_y) || !std::isfinite(radius) || !(radius > 0.0)) {
    throw std::invalid_argument(std::string(who) + ": need a finite centre and radius > 0");
  }
  const auto x = detail::samples(rec, detail::pose(0), who, "pose x").v;
  const auto y = detail::samples(rec, detail::pose(1), who, "pose y").v;
  ContourMetrics m;
  double sq_x = 0.0, sq_y = 0.0, sq_c = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto r = reference(rec.frames[i].frame);
    if (!std::isfinite(r[0]) || !std::isfinite(r[1])) {
      throw std::invalid_argument(std::string(who) + ": non-finite reference at frame " +
                                  std::to_string(rec.frames[i].frame));
    }
    const double ex = std::abs(x[i] - r[0]), ey = std::abs(y[i] - r[1]);
    const double ec = std::abs(std::hypot(x[i] - centre_x, y[i] - centre_y) - radius);
    m.max_tracking_error_x = std::max(m.max_tracking_error_x, ex);
    m.max_tracking_error_y = std::max(m.max_tracking_error_y, ey);
    m.max_contour_error = std::max(m.max_contour_error, ec);
    sq_x += ex * ex;
    sq_y += ey * ey;
    sq_c += ec * ec;
  }
  const double n = static_cast<double>(x.size());
  m.rms_tracking_error_x = std::sqrt(sq_x / n);
  m.rms_tracking_error_y = std::sqrt(sq_y / n);
  m.rms_contour_error = std::sqrt(sq_c / n);
  return m;
}

}  // namespace mvip::verification
