// ToneFit recovers the amplitude and phase of a known tone through noise,
// an offset and a second tone, and refuses what it cannot determine.
#include "mvip/core/tone_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mvip::core {
namespace {

TEST(ToneFit, RecoversAmplitudeAndPhaseThroughNoiseOffsetAndAnotherTone) {
  ToneFit fit(3.0);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < 4000; ++i) {  // 2 s at 2 kHz: six whole periods
    const double t = i / 2000.0;
    fit.add(t, 0.2 * std::sin(2 * M_PI * 3.0 * t + 0.4) + 1.5 + 0.3 * std::sin(2 * M_PI * 11.0 * t) + noise(rng));
  }
  EXPECT_NEAR(fit.amplitude(), 0.2, 0.005);
  EXPECT_NEAR(fit.phase_rad(), 0.4, 0.03);
  EXPECT_EQ(fit.samples(), 4000u);
}

TEST(ToneFit, RefusesBadFrequencyAndNonFiniteSamplesKeepingItsState) {
  EXPECT_THROW(ToneFit(0.0), std::invalid_argument);
  EXPECT_THROW(ToneFit(NAN), std::invalid_argument);
  ToneFit fit(1.0);
  for (int i = 0; i < 100; ++i) fit.add(i * 0.01, std::sin(2 * M_PI * i * 0.01));
  EXPECT_THROW(fit.add(1.0, INFINITY), std::invalid_argument);
  EXPECT_EQ(fit.samples(), 100u);
  EXPECT_NEAR(fit.amplitude(), 1.0, 1e-9);
}

TEST(ToneFit, RefusesToAnswerFromTooFewOrInPhaseSamples) {
  ToneFit fit(1.0);
  EXPECT_THROW(fit.amplitude(), std::runtime_error);
  fit.add(0.0, 1.0);
  fit.add(1.0, 1.0);  // the same phase, one period later
  fit.add(2.0, 1.0);
  EXPECT_THROW(fit.amplitude(), std::runtime_error);
}

}  // namespace
}  // namespace mvip::core
