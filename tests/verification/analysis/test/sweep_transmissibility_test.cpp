#include <gtest/gtest.h>

#include <stdexcept>

#include "mvip/verification/metrics.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

using test::SecondOrder;

const SecondOrder kPlant{0.6, 0.3};

class TransmissibilitySweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { record_ = new RunRecord(test::log_sweep(kPlant, 0.05, 200.0, 150.0)); }
  static void TearDownTestSuite() { delete record_; }
  static RunRecord* record_;
};
RunRecord* TransmissibilitySweep::record_ = nullptr;

TEST_F(TransmissibilitySweep, H1ReadsTheFiltersResponseOnALogGrid) {
  const auto points = transmissibility_sweep(*record_, 0, 0.1, 100.0, 31);
  ASSERT_EQ(points.size(), 31U);
  EXPECT_DOUBLE_EQ(points.front().frequency_hz, 0.1);
  EXPECT_NEAR(points.back().frequency_hz, 100.0, 1e-9);
  const test::Biquad truth(kPlant);
  for (const auto& p : points) {
    EXPECT_NEAR(20 * std::log10(p.magnitude / std::abs(truth.at(p.frequency_hz))), 0.0, 0.5) << p.frequency_hz;
    EXPECT_GT(p.coherence_or_snr, 0.9) << p.frequency_hz;
  }
}

TEST_F(TransmissibilitySweep, SummaryGivesTheKnownCutoffAndMinus40PerDecade) {
  const auto s = summarise_bode(transmissibility_sweep(*record_, 0, 0.1, 100.0, 61));
  EXPECT_NEAR(s.cutoff_hz / kPlant.cutoff_hz(), 1.0, 0.03);
  EXPECT_NEAR(s.slope_10_100_db_per_dec, -40.0, 1.0);
  // 1-10 Hz is not yet asymptotic (fn = 0.6 Hz): compare with the exact curve's fit.
  std::vector<TonePoint> exact;
  for (const auto& p : transmissibility_sweep(*record_, 0, 0.1, 100.0, 61)) {
    exact.push_back({p.frequency_hz, std::abs(kPlant.at(p.frequency_hz)), 0.0, 1.0});
  }
  EXPECT_NEAR(s.slope_1_10_db_per_dec, fit_slope_db_per_decade(exact, 1.0, 10.0), 0.5);
  EXPECT_LT(s.slope_1_10_db_per_dec, -40.0);
}

TEST_F(TransmissibilitySweep, RefusesBadInputNamingTheProblem) {
  EXPECT_THROW(transmissibility_sweep(RunRecord{}, 0, 0.1, 100.0, 10), std::invalid_argument);
  EXPECT_THROW(transmissibility_sweep(*record_, -1, 0.1, 100.0, 10), std::invalid_argument);
  EXPECT_THROW(transmissibility_sweep(*record_, 0, 10.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(transmissibility_sweep(*record_, 0, 1.0, 10.0, 1), std::invalid_argument);
  try {
    transmissibility_sweep(*record_, 0, 0.1, 1500.0, 10);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Nyquist"), std::string::npos) << e.what();
  }
  try {
    transmissibility_sweep(record_->window(0.0, 5.0), 0, 0.1, 100.0, 10);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("one Welch segment"), std::string::npos) << e.what();
  }
}

TEST_F(TransmissibilitySweep, MissingFramesAreInterpolatedNotFatal) {
  auto gappy = *record_;
  for (std::size_t at : {1000U, 90000U, 250000U}) gappy.frames.erase(gappy.frames.begin() + at, gappy.frames.begin() + at + 3);
  const auto with_gaps = transmissibility_sweep(gappy, 0, 0.1, 100.0, 13);
  const auto without = transmissibility_sweep(*record_, 0, 0.1, 100.0, 13);
  for (std::size_t i = 0; i < without.size(); ++i) {
    EXPECT_NEAR(20 * std::log10(with_gaps[i].magnitude / without[i].magnitude), 0.0, 0.1) << without[i].frequency_hz;
  }
}

}  // namespace
}  // namespace mvip::verification
