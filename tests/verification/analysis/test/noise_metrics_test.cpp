#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

TEST(NoiseMetrics, WhiteNoiseGivesItsRmsAboutTheMean) {
  std::mt19937 rng(3);
  std::normal_distribution<double> pose(0.0, 1e-6), accel(0.0, 2e-4);
  const auto rec = test::make_record(10.0, [&](FrameRecord& f, double) {
    for (auto& p : f.pose) p = 5e-4 + pose(rng);
    for (auto& a : f.floater_accel) a = 9.81 + accel(rng);  // a 1 g offset does not count
  });
  const auto n = noise_metrics(rec);
  for (double r : n.pose_rms) EXPECT_NEAR(r / 1e-6, 1.0, 0.02);
  for (double r : n.accel_rms) EXPECT_NEAR(r / 2e-4, 1.0, 0.02);
  // Peak-to-peak of 20000 Gaussian samples: between 7 and 10 sigma.
  for (double pp : n.accel_peak_to_peak) {
    EXPECT_GT(pp, 7 * 2e-4);
    EXPECT_LT(pp, 10 * 2e-4);
  }
}

TEST(NoiseMetrics, SpectralPeakReadsASinesAmplitudeAndFrequency) {
  // 55 Hz mains-like line (paper Fig. 12) of 15 ug on 4 ug white noise; 8.192 s puts 55 Hz near a bin.
  std::mt19937 rng(5);
  std::normal_distribution<double> white(0.0, 4e-6 * 9.81);
  const double amplitude = 15e-6 * 9.81;
  const double on_bin_hz = 25 * test::kRate / 16384;  // 3.05 Hz, exactly bin 25
  const auto rec = test::make_record(16384.0 / test::kRate, [&](FrameRecord& f, double t) {
    f.floater_accel[1] = amplitude * std::sin(2 * M_PI * 55.0 * t) + white(rng);
    f.floater_accel[0] = 1e-3 * std::sin(2 * M_PI * on_bin_hz * t);
  });
  const auto n = noise_metrics(rec);
  EXPECT_NEAR(n.largest_peak_hz[1], 55.0, 0.2);
  EXPECT_NEAR(n.largest_spectral_peak[1] / amplitude, 1.0, 0.16);  // Hann scalloping is at most -1.42 dB
  EXPECT_NEAR(n.accel_peak_to_peak[0], 2e-3, 1e-5);
  // On a bin of the 8.192 s record the amplitude correction is exact.
  EXPECT_NEAR(n.largest_spectral_peak[0] / 1e-3, 1.0, 1e-6);
  EXPECT_NEAR(n.largest_peak_hz[0], on_bin_hz, 1e-9);
  const auto spectrum = acceleration_spectrum(rec, 1);
  EXPECT_NEAR(spectrum.back().first, test::kRate / 2, 1e-9);
  EXPECT_GT(spectrum.front().first, 0.0);  // no DC bin
}

TEST(NoiseMetrics, RefusesBadInputNamingTheProblem) {
  EXPECT_THROW(noise_metrics(RunRecord{}), std::invalid_argument);
  auto rec = test::make_record(1.0, [](FrameRecord&, double) {});
  EXPECT_THROW(acceleration_spectrum(rec, 3), std::invalid_argument);
  rec.frames[10].floater_accel[2] = std::nan("");
  try {
    noise_metrics(rec);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frame 10"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::verification
