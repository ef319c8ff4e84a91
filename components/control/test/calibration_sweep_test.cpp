#include "mvip/control/calibration_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "law_fixture.hpp"

namespace mvip::control {
namespace {

TEST(CalibrationSweep, StartsAtTheCentreAndStaysWithinItsAmplitude) {
  const SweepConfig c;
  const CalibrationSweep s(c);
  EXPECT_TRUE(s.at(0.0).isZero(0.0));
  double peak_x = 0.0;
  for (double t = 0.0; t < 120.0; t += 0.01) {
    const auto v = s.at(t);
    for (int i = 0; i < 3; ++i) ASSERT_LE(std::abs(v(i)), c.amplitude_m);
    for (int i = 3; i < 6; ++i) ASSERT_LE(std::abs(v(i)), c.amplitude_rad);
    peak_x = std::max(peak_x, std::abs(v(0)));
  }
  EXPECT_GT(peak_x, 0.99 * c.amplitude_m);
}

TEST(CalibrationSweep, FrequencyRunsF0ToF1AndBackWithAContinuousPhase) {
  const SweepConfig c;
  const CalibrationSweep s(c);
  const double dt = 1e-6, T = c.half_period_s;
  const auto freq = [&](double t) { return (s.phase(t + dt) - s.phase(t - dt)) / (4.0 * M_PI * dt); };
  EXPECT_NEAR(freq(1e-3), c.f0_hz, 1e-3);
  EXPECT_NEAR(freq(T), c.f1_hz, 1e-3);
  EXPECT_NEAR(freq(2.0 * T), c.f0_hz, 1e-3);
  EXPECT_NEAR(freq(T / 2), 0.5 * (c.f0_hz + c.f1_hz), 1e-3);
  for (double t : {T, 2.0 * T, 4.0 * T}) EXPECT_NEAR(s.phase(t + 1e-9), s.phase(t - 1e-9), 1e-6) << t;
}

TEST(CalibrationSweep, BadConfigIsRefusedByFieldName) {
  SweepConfig c;
  c.f1_hz = 0.05;  // below f0
  try {
    CalibrationSweep s(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("f1_hz"), std::string::npos);
  }
  c = {};
  c.amplitude_m = -1.0;
  EXPECT_THROW(CalibrationSweep{c}, std::invalid_argument);
}

TEST(ControlLawCalibrate, InCalibrateTheWrenchFollowsTheSweepAndInLevitateItDoesNot) {
  ControlLaw law(test::tuned_platform());
  law.set_mode_state(test::mode_state(msg::Mode::kCalibrate));
  msg::WrenchCommand out;
  std::uint64_t k = 0;
  double peak = 0.0;
  for (; k < 4000; ++k) {
    law.step(test::estimate(k), 5, out);
    peak = std::max(peak, out.wrench.head<3>().norm());
  }
  // The floater stays at the centre in this open-loop test, so the wrench
  // comes only from the moving setpoint through the integrators.
  EXPECT_GT(peak, 1e-3);
  ControlLaw still(test::tuned_platform());
  still.set_mode_state(test::mode_state(msg::Mode::kLevitate));
  for (k = 0; k < 4000; ++k) still.step(test::estimate(k), 5, out);
  EXPECT_TRUE(out.wrench.isZero(0.0));
}

}  // namespace
}  // namespace mvip::control
