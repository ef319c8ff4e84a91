#include "mvip/core/loop_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <numbers>
#include <string>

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
  // Without the sampled accelerometer's inner loop, the digital loop lags the
  // continuous one by the ZOH's half sample plus the output delay: at 250 Hz
  // (1/8 of the loop rate) 22.5 deg as flown, 67.5 deg with one sample of
  // delay (the design model).
  AxisGains g = default_tuned_control().axes[kX];
  g.ka = 0.0;
  const LoopAnalysis design(g, 8.0, kRate);
  const LoopAnalysis flown(g, AxisPlant{8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, true}, kRate);
  EXPECT_NEAR(phase_deg(design.open_loop(250.0, kC) / design.open_loop(250.0, kD)), 67.5, 3.0);
  EXPECT_NEAR(phase_deg(flown.open_loop(250.0, kC) / flown.open_loop(250.0, kD)), 22.5, 3.0);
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

TEST(LoopAnalysis, CompensatedCableIsNotTransmitted) {
  const AxisGains g = default_tuned_control().axes[kX];
  const LoopAnalysis free(g, AxisPlant{8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, true}, kRate);
  const LoopAnalysis compensated(g, AxisPlant{8.0, 500.0, 0.0, 500.0, 0.0, 0.0, 0, true}, kRate);
  const LoopAnalysis spring(g, AxisPlant{8.0, 500.0, 0.0, 0.0, 0.0, 0.0, 0, true}, kRate);
  for (double f : {0.2, 1.0, 5.0, 20.0}) {
    const double t = std::abs(free.transmissibility(f, kD));
    // The compensation, held from t_k, leaves only the spring's change over a hold.
    EXPECT_NEAR(std::abs(compensated.transmissibility(f, kD)) / t, 1.0, 0.01) << f;
    EXPECT_GT(std::abs(std::abs(spring.transmissibility(f, kD)) / t - 1.0), 0.05) << f;
  }
  EXPECT_NEAR(compensated.closed_loop_cutoff_hz(kD), free.closed_loop_cutoff_hz(kD), 1e-3);
}

TEST(LoopAnalysis, DampingCompensatedFromTheFilteredVelocityLeaksAboveItsCorner) {
  // The damper is cancelled on a velocity estimate low-passed at 100 Hz: below
  // the corner it cancels; towards it the estimate's lag leaves a residual
  // that couples the base in. A light one partly cancels what the hold leaves
  // of the spring's compensation; a heavy one dominates and isolation at
  // 100 Hz is lost.
  const AxisGains g = default_tuned_control().axes[kX];
  auto with_damping = [&](double c) {
    return LoopAnalysis(g, AxisPlant{8.0, 20.0, c, 20.0, c, 100.0, 0, true}, kRate);
  };
  const LoopAnalysis none = with_damping(0.0), light = with_damping(0.5), heavy = with_damping(2.0);
  EXPECT_NEAR(std::abs(heavy.transmissibility(1.0, kD)) / std::abs(none.transmissibility(1.0, kD)), 1.0, 0.01);
  const double t0 = std::abs(none.transmissibility(100.0, kD)), t1 = std::abs(light.transmissibility(100.0, kD)),
               t2 = std::abs(heavy.transmissibility(100.0, kD));
  EXPECT_GT(t2, 2.0 * t0);
  EXPECT_GT(t2, 2.0 * t1);
  EXPECT_GT(heavy.transmissibility_slope_db_per_decade(10.0, 100.0, kD),
            none.transmissibility_slope_db_per_decade(10.0, 100.0, kD) + 5.0);
  EXPECT_LT(heavy.spectral_radius(), 1.0);
  // The estimate itself, against sensing's recursion run on a sampled sine:
  // v += alpha ((y[k] - y[k-1]) / T - v), alpha = T / (tau + T).
  EXPECT_NEAR(std::abs(heavy.velocity_estimate(0.1)), 1.0, 1e-3);
  const double ts = 1.0 / kRate, tau = 1.0 / (2.0 * std::numbers::pi * 100.0), alpha = ts / (tau + ts);
  const double w = 2.0 * std::numbers::pi * 100.0;
  double v = 0.0, peak = 0.0;
  for (int k = 1; k < 4000; ++k) {
    v += alpha * ((std::sin(w * k * ts) - std::sin(w * (k - 1) * ts)) / ts - v);
    if (k > 2000) peak = std::max(peak, std::abs(v));
  }
  EXPECT_NEAR(std::abs(heavy.velocity_estimate(100.0)), peak / w, 0.01);
}

TEST(LoopAnalysis, OutputDelayCostsPhaseAndEventuallyStability) {
  AxisGains g = default_tuned_control().axes[kX];
  AxisPlant p{8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, true};
  const double margin0 = LoopAnalysis(g, p, kRate).phase_margin_deg(kD);
  p.output_delay_samples = 1;
  const LoopAnalysis one(g, p, kRate);
  // One sample at the 0.6 Hz crossover: 360 * 0.6 / 2000 = 0.108 deg.
  EXPECT_NEAR(margin0 - one.phase_margin_deg(kD), 0.108, 0.02);
  EXPECT_LT(one.spectral_radius(), 1.0);
  // A PID crossing near 60 Hz with ~40 deg of lead loses it to 16 samples of
  // delay (16 x 0.5 ms at 60 Hz = 173 deg): unstable.
  AxisGains fast;
  fast.kp = 8.0 * std::pow(2.0 * std::numbers::pi * 50.0, 2);
  fast.kd = fast.kp / (2.0 * std::numbers::pi * 50.0);
  fast.d_filter_hz = 500.0;
  fast.ki = fast.kp * 2.0 * std::numbers::pi * 2.0;
  fast.integrator_limit = 5.0;
  AxisPlant quick{8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, true};
  EXPECT_LT(LoopAnalysis(fast, quick, kRate).spectral_radius(), 1.0);
  quick.output_delay_samples = 16;
  EXPECT_GT(LoopAnalysis(fast, quick, kRate).spectral_radius(), 1.0);
}

TEST(LoopAnalysis, TransmissibilityCutoffIsTheFallPastThePeak) {
  const LoopAnalysis a(default_tuned_control().axes[kX], AxisPlant{8.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, true}, kRate);
  const double peak = a.transmissibility_peak_hz(kD), cutoff = a.transmissibility_cutoff_hz(kD);
  EXPECT_GT(std::abs(a.transmissibility(peak, kD)), std::abs(a.transmissibility(peak * 1.05, kD)));
  EXPECT_GT(std::abs(a.transmissibility(peak, kD)), std::abs(a.transmissibility(peak / 1.05, kD)));
  EXPECT_GT(cutoff, peak);
  EXPECT_NEAR(std::abs(a.transmissibility(cutoff, kD)), 1.0 / std::sqrt(2.0), 1e-6);
}

TEST(LoopAnalysis, FlownAxisPlantIsTheCableAndItsLinearisation) {
  PlatformConfig p;
  p.cable.stiffness << 20, 21, 22, 0.2, 0.3, 0.4;
  p.cable.damping << 0.5, 0.6, 0.7, 0.01, 0.02, 0.03;
  for (int i = 0; i < kDof; ++i) {
    const AxisPlant a = flown_axis_plant(p, i, 100.0);
    SCOPED_TRACE(i);
    EXPECT_DOUBLE_EQ(a.inertia, axis_inertia(i));
    EXPECT_DOUBLE_EQ(a.cable_stiffness, p.cable.stiffness(i));
    EXPECT_DOUBLE_EQ(a.compensated_stiffness, p.cable.stiffness(i));
    EXPECT_DOUBLE_EQ(a.cable_damping, p.cable.damping(i));
    EXPECT_DOUBLE_EQ(a.compensated_damping, p.cable.damping(i));
    EXPECT_EQ(a.output_delay_samples, 0);
    EXPECT_EQ(a.accel_measured, i < 3);
  }
  EXPECT_THROW(flown_axis_plant(p, 6, 100.0), std::invalid_argument);
  EXPECT_THROW(flown_axis_plant(p, 0, 0.0), std::invalid_argument);
}

TEST(LoopAnalysis, RejectsABadAxisPlant) {
  const AxisGains g = default_tuned_control().axes[kX];
  auto rejects = [&](AxisPlant p, const char* field) {
    try {
      LoopAnalysis(g, p, kRate);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const AxisPlant ok{8.0, 20.0, 0.5, 20.0, 0.5, 100.0, 0, true};
  AxisPlant p = ok;
  p.cable_damping = -1.0;
  rejects(p, "cable_damping");
  p = ok;
  p.velocity_cutoff_hz = 0.0;
  rejects(p, "velocity_cutoff_hz");
  p = ok;
  p.output_delay_samples = -1;
  rejects(p, "output_delay_samples");
  p = ok;
  p.compensated_stiffness = NAN;
  rejects(p, "compensated_stiffness");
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
