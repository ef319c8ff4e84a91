// The headline numbers of a transmissibility curve (paper Fig. 15).
// Cut-off is the -3 dB point, as core::LoopAnalysis::closed_loop_cutoff_hz
// defines it for the model. Why -3 dB: the paper's "closed-loop cut-off
// frequency is 1 Hz" (Fig. 10b) is the bandwidth of the complementary
// sensitivity, and eq. 28 (no cable) makes the acceleration transmissibility
// exactly that transfer function, C / (C + s^2 (m + W_A K_A e^{-Ts})); so
// Fig. 15's "cut-off 0.8 Hz" is the same quantity, measured. The 0 dB
// crossing (where isolation starts) is reported beside it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"

namespace mvip::verification {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double db(double magnitude) { return 20.0 * std::log10(magnitude); }

std::vector<TonePoint> sorted_checked(const std::vector<TonePoint>& points, const char* who) {
  if (points.empty()) throw std::invalid_argument(std::string(who) + ": no points");
  for (const auto& p : points) {
    if (!std::isfinite(p.frequency_hz) || !(p.frequency_hz > 0.0) || !std::isfinite(p.magnitude) ||
        !(p.magnitude > 0.0)) {
      throw std::invalid_argument(std::string(who) + ": point at " + std::to_string(p.frequency_hz) +
                                  " Hz has a non-finite or non-positive frequency or magnitude");
    }
  }
  auto s = points;
  std::sort(s.begin(), s.end(), [](const TonePoint& a, const TonePoint& b) { return a.frequency_hz < b.frequency_hz; });
  return s;
}

// First fall through `level_db` at or after index `from`, interpolated linearly in log f.
double first_fall_through(const std::vector<TonePoint>& s, std::size_t from, double level_db) {
  for (std::size_t i = from + 1; i < s.size(); ++i) {
    const double a = db(s[i - 1].magnitude), b = db(s[i].magnitude);
    if (a >= level_db && b < level_db) {
      const double u = (a - level_db) / (a - b);
      const double la = std::log10(s[i - 1].frequency_hz), lb = std::log10(s[i].frequency_hz);
      return std::pow(10.0, la + u * (lb - la));
    }
  }
  return kNaN;
}

}  // namespace

double fit_slope_db_per_decade(const std::vector<TonePoint>& points, double f_lo_hz, double f_hi_hz) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : sorted_checked(points, "fit_slope_db_per_decade")) {
    if (p.frequency_hz < f_lo_hz || p.frequency_hz > f_hi_hz) continue;
    const double x = std::log10(p.frequency_hz), y = db(p.magnitude);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double det = n * sxx - sx * sx;
  if (n < 2 || !(det > 0.0)) return kNaN;
  return (n * sxy - sx * sy) / det;
}

BodeSummary summarise_bode(const std::vector<TonePoint>& points) {
  const auto s = sorted_checked(points, "summarise_bode");
  const auto peak = static_cast<std::size_t>(
      std::max_element(s.begin(), s.end(), [](const TonePoint& a, const TonePoint& b) { return a.magnitude < b.magnitude; }) -
      s.begin());
  BodeSummary b;
  b.peak_db = db(s[peak].magnitude);
  b.peak_hz = s[peak].frequency_hz;
  b.cutoff_hz = first_fall_through(s, peak, -3.0);
  b.unity_crossing_hz = first_fall_through(s, peak, 0.0);
  b.slope_1_10_db_per_dec = fit_slope_db_per_decade(s, 1.0, 10.0);
  b.slope_10_100_db_per_dec = fit_slope_db_per_decade(s, 10.0, 100.0);
  return b;
}

}  // namespace mvip::verification
