#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

constexpr double kStepAt = 1.0, kSize = 1e-3;

// Unit-step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), underdamped.
RunRecord second_order_step(double fn, double zeta, double offset) {
  const double wn = 2 * M_PI * fn, wd = wn * std::sqrt(1 - zeta * zeta);
  return test::make_record(6.0, [&](FrameRecord& f, double t) {
    const double u = t - kStepAt;
    const double y = u < 0 ? 0.0 : 1.0 - std::exp(-zeta * wn * u) * (std::cos(wd * u) + zeta * wn / wd * std::sin(wd * u));
    f.pose[0] = offset + kSize * y;
  });
}

TEST(StepMetrics, SecondOrderOvershootIsTheTextbookValue) {
  const double zeta = 0.5;
  const auto m = step_metrics(second_order_step(2.0, zeta, 3e-4), 0, kStepAt, kSize);
  EXPECT_NEAR(m.overshoot_percent, 100 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), 0.05);
  EXPECT_NEAR(m.final_value, kSize, 1e-8);  // relative to the pre-step offset
  // 2 % settling lies between the envelope bounds: the envelope reaches the band at ln(50 / sqrt(1-z^2)) / (z wn).
  const double wn = 2 * M_PI * 2.0;
  EXPECT_LE(m.settling_time_s, std::log(50.0 / std::sqrt(1 - zeta * zeta)) / (zeta * wn) + 1e-3);
  EXPECT_GT(m.settling_time_s, 0.5 * std::log(50.0) / (zeta * wn));
}

TEST(StepMetrics, FirstOrderRiseAndSettlingAreExact) {
  const double tau = 0.2;
  const auto rec = test::make_record(4.0, [&](FrameRecord& f, double t) {
    f.pose[2] = t < kStepAt ? 0.0 : -kSize * (1.0 - std::exp(-(t - kStepAt) / tau));
  });
  const auto m = step_metrics(rec, 2, kStepAt, -kSize);
  EXPECT_NEAR(m.overshoot_percent, 0.0, 1e-3);  // still rising: the last 10 % mean is a hair below the end
  EXPECT_NEAR(m.rise_time_s, tau * std::log(9.0), 1e-3);
  // Band around the measured final value (which is within 1e-9 of -kSize after 15 tau).
  EXPECT_NEAR(m.settling_time_s, tau * std::log(50.0), 1e-3);
}

TEST(StepMetrics, RecordEndingOutsideTheBandHasNaNSettling) {
  const auto rec = test::make_record(2.0, [&](FrameRecord& f, double t) { f.pose[0] = t < kStepAt ? 0.0 : kSize * std::sin(40 * t); });
  EXPECT_TRUE(std::isnan(step_metrics(rec, 0, kStepAt, kSize).settling_time_s));
}

TEST(StepMetrics, RefusesBadInputNamingTheProblem) {
  const auto rec = second_order_step(2.0, 0.5, 0.0);
  EXPECT_THROW(step_metrics(RunRecord{}, 0, kStepAt, kSize), std::invalid_argument);
  EXPECT_THROW(step_metrics(rec, 6, kStepAt, kSize), std::invalid_argument);
  EXPECT_THROW(step_metrics(rec, 0, kStepAt, 0.0), std::invalid_argument);
  EXPECT_THROW(step_metrics(rec, 0, kStepAt, kSize, 1.5), std::invalid_argument);
  try {
    step_metrics(rec, 0, 0.0, kSize);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no frames before the step"), std::string::npos) << e.what();
  }
  auto nan = rec;
  nan.frames[3000].pose[0] = INFINITY;
  EXPECT_THROW(step_metrics(nan, 0, kStepAt, kSize), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
