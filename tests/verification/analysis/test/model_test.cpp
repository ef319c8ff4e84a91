#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "mvip/core/platform_config_loader.hpp"
#include "mvip/verification/model.hpp"

namespace mvip::verification {
namespace {

// summarise_bode on the model's own curve must give what core::LoopAnalysis
// says: the campaign's definitions are the design analysis's definitions.
TEST(Model, BodeSummaryOfTheShippedModelAgreesWithLoopAnalysis) {
  const auto platform = core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  const core::LoopAnalysis loop(platform.control.axes[0], core::flown_axis_plant(platform, 0),
                                platform.control.loop_rate_hz);
  const auto s = summarise_bode(model_transmissibility(platform, 0, log_grid(0.05, 100.0, 400)));
  std::cout << "shipped x model: cut-off " << s.cutoff_hz << " Hz, peak " << s.peak_db << " dB at " << s.peak_hz
            << " Hz, 0 dB at " << s.unity_crossing_hz << " Hz, slopes " << s.slope_1_10_db_per_dec << " / " << s.slope_10_100_db_per_dec << " dB/dec\n";
  // LoopAnalysis's cut-off is the -3 dB point of the complementary sensitivity
  // L / (1 + L) (paper Fig. 10b); read through summarise_bode it is the same number.
  std::vector<TonePoint> t;
  for (double f : log_grid(0.05, 100.0, 400)) t.push_back({f, std::abs(loop.complementary_sensitivity(f, core::LoopModel::kDigital)), 0, 1});
  EXPECT_NEAR(summarise_bode(t).cutoff_hz / loop.closed_loop_cutoff_hz(core::LoopModel::kDigital), 1.0, 0.002);
  // The transmissibility (eq. 28) differs from it by the acceleration
  // feedback, which acts far above the cut-off: the same -3 dB point here.
  EXPECT_NEAR(s.cutoff_hz, loop.transmissibility_cutoff_hz(core::LoopModel::kDigital), 0.005);
  EXPECT_NEAR(s.slope_1_10_db_per_dec,
              loop.transmissibility_slope_db_per_decade(1.0, 10.0, core::LoopModel::kDigital), 1.0);
  EXPECT_NEAR(s.slope_10_100_db_per_dec,
              loop.transmissibility_slope_db_per_decade(10.0, 100.0, core::LoopModel::kDigital), 1.0);
}

TEST(Model, LogGridAndBadInput) {
  const auto f = log_grid(0.1, 100.0, 4);
  ASSERT_EQ(f.size(), 4U);
  EXPECT_NEAR(f[1], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(f[3], 100.0);
  EXPECT_THROW(log_grid(1.0, 1.0, 4), std::invalid_argument);
  const core::PlatformConfig platform;
  EXPECT_THROW(model_transmissibility(platform, 6, {1.0}), std::invalid_argument);
  EXPECT_THROW(model_transmissibility(platform, 0, {1500.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
