#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

constexpr double kR = 3e-3, kCx = 1e-4, kCy = -2e-4, kOmega = 2 * M_PI * 0.5;

std::array<double, 2> on_circle(double t, double r) { return {kCx + r * std::cos(kOmega * t), kCy + r * std::sin(kOmega * t)}; }

TEST(ContourMetrics, PureLagHasTrackingErrorButNoContourError) {
  const double lag = 1e-3;  // s
  const auto rec = test::make_record(4.0, [&](FrameRecord& f, double t) {
    const auto p = on_circle(t - lag, kR);
    f.pose[0] = p[0];
    f.pose[1] = p[1];
  });
  const auto reference = [](std::uint64_t frame) { return on_circle(static_cast<double>(frame) / test::kRate, kR); };
  const auto m = contour_metrics(rec, reference, kCx, kCy, kR);
  // Lagging by dt along a circle: the chord 2 R sin(w dt / 2), split sinusoidally between x and y.
  const double chord = 2 * kR * std::sin(kOmega * lag / 2);
  EXPECT_NEAR(m.max_tracking_error_x / chord, 1.0, 1e-3);
  EXPECT_NEAR(m.max_tracking_error_y / chord, 1.0, 1e-3);
  EXPECT_NEAR(m.rms_tracking_error_x / (chord / std::sqrt(2.0)), 1.0, 1e-3);
  EXPECT_LT(m.max_contour_error, 1e-15);
}

TEST(ContourMetrics, RadialErrorIsContourError) {
  const double dr = 1.5e-6;
  const auto rec = test::make_record(2.0, [&](FrameRecord& f, double t) {
    const auto p = on_circle(t, kR + dr);
    f.pose[0] = p[0];
    f.pose[1] = p[1];
  });
  const auto reference = [](std::uint64_t frame) { return on_circle(static_cast<double>(frame) / test::kRate, kR); };
  const auto m = contour_metrics(rec, reference, kCx, kCy, kR);
  EXPECT_NEAR(m.max_contour_error, dr, 1e-12);
  EXPECT_NEAR(m.rms_contour_error, dr, 1e-12);
  EXPECT_NEAR(m.max_tracking_error_x, dr, 1e-9);
}

TEST(ContourMetrics, RefusesBadInputNamingTheProblem) {
  const auto rec = test::make_record(0.1, [](FrameRecord&, double) {});
  const auto reference = [](std::uint64_t) { return std::array<double, 2>{0, 0}; };
  EXPECT_THROW(contour_metrics(RunRecord{}, reference, 0, 0, kR), std::invalid_argument);
  EXPECT_THROW(contour_metrics(rec, nullptr, 0, 0, kR), std::invalid_argument);
  EXPECT_THROW(contour_metrics(rec, reference, 0, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(contour_metrics(rec, [](std::uint64_t) { return std::array<double, 2>{NAN, 0}; }, 0, 0, kR),
               std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
