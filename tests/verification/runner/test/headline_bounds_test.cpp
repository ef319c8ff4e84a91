// The campaign's verdict: every headline with a bound is checked, a missing
// or non-finite headline fails, a headline without a bound is only listed.
#include "results_report.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mvip::verification {
namespace {

const char* kBounds = "bounds:\n  x_cutoff_hz: {min: 0.3, max: 1.5}\n  position_noise_um: {max: 1.0}\n";

TEST(HeadlineBounds, PassOnlyWhenEveryBoundedHeadlineIsMeasuredAndWithin) {
  const Bounds b = Bounds::parse(kBounds, "test");
  EXPECT_TRUE(check_headlines(b, {{"x_cutoff_hz", 0.9}, {"position_noise_um", 0.2}, {"extra", 5.0}}).all_pass);
  const BoundVerdict high = check_headlines(b, {{"x_cutoff_hz", 1.6}, {"position_noise_um", 0.2}});
  EXPECT_FALSE(high.all_pass);
  const BoundVerdict lost = check_headlines(b, {{"x_cutoff_hz", NAN}, {"position_noise_um", 0.2}});
  EXPECT_FALSE(lost.all_pass) << "a failed run must not pass";
  const BoundVerdict missing = check_headlines(b, {{"x_cutoff_hz", 0.9}});
  EXPECT_FALSE(missing.all_pass);
  EXPECT_NE(missing.lines.back().find("position_noise_um: not measured"), std::string::npos) << missing.lines.back();
}

TEST(HeadlineBounds, TheShippedBoundsFileLoadsAndBoundsTheCiHeadlines) {
  const Bounds b = Bounds::load(MVIP_VERIFY_BOUNDS);
  for (const char* name : {"x_slope_1_10_db_per_dec", "x_cutoff_hz", "contour_tracking_error_um", "position_noise_um",
                           "rotation_noise_urad", "worst_case_attenuation_db", "worst_case_peak_displacement_mm"}) {
    EXPECT_TRUE(b.has(name)) << name;
  }
}

}  // namespace
}  // namespace mvip::verification
