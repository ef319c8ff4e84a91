#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

std::vector<TonePoint> sample(const test::SecondOrder& h, double f_lo, double f_hi, int n) {
  std::vector<TonePoint> out;
  for (int k = 0; k < n; ++k) {
    const double f = f_lo * std::pow(f_hi / f_lo, static_cast<double>(k) / (n - 1));
    out.push_back({f, std::abs(h.at(f)), std::arg(h.at(f)), 1.0});
  }
  return out;
}

TEST(BodeSummary, SecondOrderLowPassGivesItsCutoffPeakAndSlope) {
  const test::SecondOrder h{0.6, 0.2};
  const auto s = summarise_bode(sample(h, 0.1, 100.0, 301));
  EXPECT_NEAR(s.cutoff_hz / h.cutoff_hz(), 1.0, 0.003);
  // Resonance peak of a second-order low-pass: 1 / (2 zeta sqrt(1 - zeta^2)) at fn sqrt(1 - 2 zeta^2).
  EXPECT_NEAR(s.peak_db, 20 * std::log10(1.0 / (2 * 0.2 * std::sqrt(1 - 0.04))), 0.01);
  EXPECT_NEAR(s.peak_hz, 0.6 * std::sqrt(1 - 2 * 0.04), 0.01);
  // |H| = 1 again where (f/fn)^2 = 2 (1 - 2 zeta^2).
  EXPECT_NEAR(s.unity_crossing_hz, 0.6 * std::sqrt(2 * (1 - 2 * 0.04)), 0.003);
  EXPECT_NEAR(s.slope_10_100_db_per_dec, -40.0, 0.05);
  EXPECT_LT(s.slope_1_10_db_per_dec, -40.0);  // the resonance's fall is steeper than the asymptote near fn
}

TEST(BodeSummary, PowerLawSlopeIsExact) {
  std::vector<TonePoint> points;
  for (double f : {1.0, 2.0, 3.0, 5.0, 7.0, 10.0, 20.0, 50.0, 100.0}) points.push_back({f, 1.0 / (f * f * f), 0.0, 1.0});
  EXPECT_NEAR(fit_slope_db_per_decade(points, 1.0, 10.0), -60.0, 1e-9);
  EXPECT_NEAR(fit_slope_db_per_decade(points, 10.0, 100.0), -60.0, 1e-9);
  EXPECT_TRUE(std::isnan(fit_slope_db_per_decade(points, 200.0, 300.0)));  // no points in the band
}

TEST(BodeSummary, NoFallThroughMinus3DbGivesNaNCutoff) {
  const std::vector<TonePoint> flat{{0.1, 1.0, 0, 1}, {1.0, 0.9, 0, 1}, {10.0, 0.8, 0, 1}};
  EXPECT_TRUE(std::isnan(summarise_bode(flat).cutoff_hz));
}

TEST(BodeSummary, UnsortedInputIsSortedFirst) {
  const test::SecondOrder h{0.6, 0.3};
  auto points = sample(h, 0.1, 100.0, 101);
  std::reverse(points.begin(), points.end());
  EXPECT_NEAR(summarise_bode(points).cutoff_hz / h.cutoff_hz(), 1.0, 0.01);
}

TEST(BodeSummary, RefusesBadPointsNamingTheFrequency) {
  EXPECT_THROW(summarise_bode({}), std::invalid_argument);
  try {
    summarise_bode({{1.0, 1.0, 0, 1}, {2.0, 0.0, 0, 1}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2.0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(summarise_bode({{std::nan(""), 1.0, 0, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
