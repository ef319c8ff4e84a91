#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

using test::SecondOrder;

const SecondOrder kPlant{0.6, 0.3};

// Stator: a multi-tone; floater: each tone through kPlant, plus sensor noise.
RunRecord multi_tone(const std::vector<double>& freqs, double seconds, double noise) {
  std::mt19937 rng(7);
  std::normal_distribution<double> white(0.0, noise);
  return test::make_record(seconds, [&](FrameRecord& f, double t) {
    for (double hz : freqs) {
      const auto h = kPlant.at(hz);
      f.stator_accel[0] += 0.01 * std::sin(2 * M_PI * hz * t);
      f.floater_accel[0] += 0.01 * std::abs(h) * std::sin(2 * M_PI * hz * t + std::arg(h));
    }
    f.floater_accel[0] += white(rng);
  });
}

TEST(TransmissibilityTones, MultiToneOnTheRecordGridReadsEachTonesGainAndPhase) {
  const double seconds = 40.0;
  std::vector<double> freqs;
  for (double f : {0.2, 0.5, 0.8, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) freqs.push_back(snap_to_record_grid(f, seconds));
  const auto points = transmissibility_tones(multi_tone(freqs, seconds, 0.0), 0, freqs);
  ASSERT_EQ(points.size(), freqs.size());
  for (const auto& p : points) {
    const auto h = kPlant.at(p.frequency_hz);
    EXPECT_NEAR(p.magnitude / std::abs(h), 1.0, 1e-6) << p.frequency_hz;
    EXPECT_NEAR(p.phase_rad, std::arg(h), 1e-6) << p.frequency_hz;
  }
  const auto summary = summarise_bode(points);
  EXPECT_NEAR(summary.slope_10_100_db_per_dec, -40.0, 0.2);
}

TEST(TransmissibilityTones, SnrFallsWithSensorNoise) {
  // Other tones are not noise: only the added white noise sets the SNR, which is
  // amplitude / (sigma sqrt(2 / N)) for N = 20000 samples.
  const std::vector<double> freqs{snap_to_record_grid(0.5, 10.0), snap_to_record_grid(5.0, 10.0)};
  const double sigma = 1e-5;
  const auto points = transmissibility_tones(multi_tone(freqs, 10.0, sigma), 0, freqs);
  const double expected = 0.01 * std::abs(kPlant.at(freqs[1])) / (sigma * std::sqrt(2.0 / 20000));
  EXPECT_NEAR(points[1].coherence_or_snr / expected, 1.0, 0.1);
  const double noisier = transmissibility_tones(multi_tone(freqs, 10.0, 10 * sigma), 0, freqs)[1].coherence_or_snr;
  EXPECT_NEAR(noisier / expected, 0.1, 0.01);
}

TEST(TransmissibilityTones, SnapToRecordGridGivesWholeCycles) {
  EXPECT_DOUBLE_EQ(snap_to_record_grid(0.83, 10.0), 0.8);
  EXPECT_DOUBLE_EQ(snap_to_record_grid(0.01, 10.0), 0.1);  // never 0 Hz
  EXPECT_THROW(snap_to_record_grid(1.0, 0.0), std::invalid_argument);
}

TEST(TransmissibilityTones, RefusesBadInputNamingTheProblem) {
  const auto rec = multi_tone({1.0}, 2.0, 0.0);
  EXPECT_THROW(transmissibility_tones(RunRecord{}, 0, {1.0}), std::invalid_argument);
  EXPECT_THROW(transmissibility_tones(rec, 3, {1.0}), std::invalid_argument);
  EXPECT_THROW(transmissibility_tones(rec, 0, {}), std::invalid_argument);
  try {
    transmissibility_tones(rec, 0, {1000.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Nyquist"), std::string::npos) << e.what();
  }
  auto nan = rec;
  nan.frames[5].floater_accel[0] = std::nan("");
  try {
    transmissibility_tones(nan, 0, {1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite floater_accel sample at frame 5"), std::string::npos) << e.what();
  }
  try {
    transmissibility_tones(rec.window(100.0, 101.0), 0, {1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty record"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::verification
