// force_scale_error: the report's statement of how far the flight software's
// actuator model is from the plant's true field comes from the two models.
#include <gtest/gtest.h>

#include <cstdio>

#include "mvip/core/platform_config_loader.hpp"
#include "results_report.hpp"

namespace mvip::verification {
namespace {

TEST(ForceScaleError, IsTheCoilSpreadTheModelDoesNotKnow) {
  const auto p = core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
  const core::Vec3 e = force_scale_error(p);
  std::printf("shipped platform: commanded force comes out %+.2f %% x, %+.2f %% y, %+.2f %% z\n", 100 * e.x(), 100 * e.y(),
              100 * e.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(e(i)), 0.015) << i;  // each coil is within +-1.5 % of the fit at the centre
    EXPECT_GT(std::abs(e(i)), 1e-4) << i;   // and the spread is not zero
  }
  core::PlatformConfig stronger = p;
  stronger.truth.force_scale *= 1.1;  // the model keeps its 0.92: the plant is 10 % stronger than it believes
  const core::Vec3 s = force_scale_error(stronger);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(1.0 + s(i), 1.1 * (1.0 + e(i)), 1e-9) << i;
}

}  // namespace
}  // namespace mvip::verification
