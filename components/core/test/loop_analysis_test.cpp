#include "mvip/core/loop_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mvip/core/platform_config.hpp"
#include "mvip/core/platform_controller.hpp"

using namespace mvip::core;

namespace {

constexpr auto kD = LoopModel::kDigital;
constexpr auto kC = LoopModel::kContinuous;
constexpr double kRate = 2000.0;

double axis_inertia(int i) {
  const PlatformConfig p;
  return i < 3 ? p.mass_kg : p.inertia_kgm2(i - 3, i - 3);
}

double phase_deg(std::complex<double> c) { return std::arg(c) * 180.0 / std::numbers::pi; }

}  // namespace

TEST(LoopAnalysis, DigitalLoopMatchesContinuousAtLowFrequency) {
  const LoopAnalysis a(default_tuned_control().axes[kX], 8.0, kRate);
  for (double f = 0.02; f <= 3.0; f *= 1.2) {
    const auto ld = a.open_loop(f, kD), lc = a.open_loop(f, kC);
    EXPECT_NEAR(std::abs(ld) / std::abs(lc), 1.0, 0.01) << f;
    EXPECT_NEAR(phase_deg(ld / lc), 0.0, 1.0) << f;
    const auto td = a.transmissibility(f, kD), tc = a.transmissibility(f, kC);
    EXPECT_NEAR(std::abs(td) / std::abs(tc), 1.0, 0.01) << f;
  }
  EXPECT_NEAR(a.crossover_hz(kD), a.crossover_hz(kC), 0.005);
  EXPECT_NEAR(a.phase_margin_deg(kD), a.phase_margin_deg(kC), 0.5);
}

TEST(LoopAnalysis, DigitalLoopCarriesTheSamplingDelayAtHighFrequency) {
  const LoopAnalysis a(default_tuned_control().axes[kX], 8.0, kRate);
  // ZOH (half a sample) + computation delay (one sample) = 1.5 samples of
  // lag: 67.5 deg at 250 Hz (1/8 of the loop rate).
  EXPECT_NEAR(phase_deg(a.open_loop(250.0, kC) / a.open_loop(250.0, kD)), 67.5, 3.0);
}

TEST(LoopAnalysis, PureGainLoopCrossesWhereTheAnalyticMassSpringDoes) {
  AxisGains g;
  g.kp = 8.0 * std::pow(2.0 * std::numbers::pi, 2);  // |kp/(m w^2)| = 1 at 1 Hz
  const LoopAnalysis a(g, 8.0, kRate);
  EXPECT_NEAR(a.crossover_hz(kC), 1.0, 1e-6);
  // P alone on a double integrator has zero margin; the digital delay makes it unstable.
  EXPECT_GT(a.spectral_radius(), 1.0);
}

TEST(LoopAnalysis, ContinuousTransmissibilityIsEq28) {
  const AxisGains g = default_tuned_control().axes[kX];
  const LoopAnalysis a(g, 8.0, kRate);
  for (double f : {0.3, 1.0, 7.0, 40.0}) {
    const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f);
    const double n = 2.0 * std::numbers::pi * g.d_filter_hz, wn = 2.0 * std::numbers::pi * g.wa_center_hz;
    const auto c = g.kp + g.ki / s + g.kd * s * n / (s + n);
    const auto wa = 2.0 * g.wa_xi * wn * s / (s * s + 2.0 * g.wa_xi * wn * s + wn * wn);
    const auto eq28 = c / (c + s * s * (8.0 + wa * g.ka * std::exp(-s / kRate)));
    EXPECT_NEAR(std::abs(a.transmissibility(f, kC) - eq28), 0.0, 1e-12 * std::abs(eq28) + 1e-15);
  }
}

TEST(LoopAnalysis, WithoutAccelCompensationTransmissibilityIsTheComplementarySensitivity) {
  AxisGains g = default_tuned_control().axes[kX];
  g.ka = 0.0;
  const LoopAnalysis a(g, 8.0, kRate);
  for (double f : {0.1, 1.0, 10.0, 100.0})
    EXPECT_NEAR(std::abs(a.transmissibility(f, kD) - a.complementary_sensitivity(f, kD)), 0.0, 1e-12);
}

TEST(LoopAnalysis, TunedLoopsMeetThePaperFiguresOnEveryAxis) {
  const ControlConfig c = default_tuned_control();
  for (int i = 0; i < kDof; ++i) {
    const LoopAnalysis a(c.axes[static_cast<std::size_t>(i)], axis_inertia(i), c.loop_rate_hz);
    SCOPED_TRACE(i);
    EXPECT_GT(a.crossover_hz(kD), 0.5);
    EXPECT_LT(a.crossover_hz(kD), 0.7);
    EXPECT_GE(a.phase_margin_deg(kD), 30.0);
    EXPECT_GT(a.closed_loop_cutoff_hz(kD), 0.8);
    EXPECT_LT(a.closed_loop_cutoff_hz(kD), 1.3);
    EXPECT_LE(a.transmissibility_slope_db_per_decade(1.0, 10.0, kD), -35.0);
    EXPECT_LE(a.transmissibility_slope_db_per_decade(10.0, 100.0, kD), -35.0);
    EXPECT_LT(a.spectral_radius(), 1.0);
  }
}

TEST(LoopAnalysis, AccelCompensationDeepensIsolationInItsBandAndStaysStable) {
  const AxisGains with = default_tuned_control().axes[kX];
  AxisGains without = with;
  without.ka = 0.0;
  const LoopAnalysis a(with, 8.0, kRate), b(without, 8.0, kRate);
  for (double f : {5.0, 10.0, 20.0, 50.0})
    EXPECT_LT(20 * std::log10(std::abs(a.transmissibility(f, kD)) / std::abs(b.transmissibility(f, kD))), -1.5) << f;
  EXPECT_LT(a.spectral_radius(), 1.0);
}

TEST(LoopAnalysis, CableStiffnessIsTransmittedAtLowFrequency) {
  AxisGains g = default_tuned_control().axes[kX];
  const LoopAnalysis stiff(g, 8.0, kRate, 500.0), free(g, 8.0, kRate);
  EXPECT_GT(std::abs(stiff.transmissibility(5.0, kD)), 2.0 * std::abs(free.transmissibility(5.0, kD)));
  EXPECT_NEAR(std::abs(stiff.plant(0.05, kD)) / std::abs(stiff.plant(0.05, kC)), 1.0, 1e-3);
}

TEST(LoopAnalysis, RejectsAccelGainNotBelowTheMass) {
  AxisGains g = default_tuned_control().axes[kX];
  g.ka = 8.0;
  EXPECT_THROW(LoopAnalysis(g, 8.0, kRate), std::invalid_argument);
  EXPECT_THROW(LoopAnalysis(default_tuned_control().axes[kX], -1.0, kRate), std::invalid_argument);
}

TEST(TuneAxis, PlacesTheDigitalCrossoverAndMeetsTheMargin) {
  TuningTarget t;
  t.crossover_hz = 0.8;
  const AxisGains g = tune_axis(t, 3.0, kRate);
  const LoopAnalysis a(g, 3.0, kRate);
  EXPECT_NEAR(a.crossover_hz(kD), 0.8, 1e-3);
  EXPECT_GE(a.phase_margin_deg(kD), t.min_phase_margin_deg);
}

TEST(TuneAxis, ShippedDefaultsAreTheTunerOutput) {
  const AxisGains tuned = tune_axis(TuningTarget{}, 8.0, kRate);
  const AxisGains shipped = default_tuned_control().axes[kX];
  EXPECT_NEAR(shipped.kp / tuned.kp, 1.0, 1e-3);
  EXPECT_NEAR(shipped.ki / tuned.ki, 1.0, 1e-3);
  EXPECT_NEAR(shipped.kd / tuned.kd, 1.0, 1e-3);
  EXPECT_NEAR(shipped.d_filter_hz / tuned.d_filter_hz, 1.0, 1e-3);
  EXPECT_DOUBLE_EQ(shipped.ka, tuned.ka);
}
