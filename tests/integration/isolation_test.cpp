// Isolation over the distributed loop: with the stator shaken at the worst
// case of section 2.2 (0.1 g at 3 Hz, eq. 2) the floater's acceleration at
// 3 Hz is attenuated by at least 20 dB in ISOLATE, and the floater stays
// inside its stroke. The shake starts at 12 s of platform time, after the
// floater has lifted off and settled (a settled floater is ISOLATE's
// precondition).
#include <gtest/gtest.h>

#include <cmath>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

constexpr double kOnsetS = 12.0;

TEST(Isolation, AttenuatesTheWorstCaseShakeByAtLeast20dB) {
  FlightSystemSpec spec;
  spec.domain = 33;
  spec.plant_args = {"--excitation", "worst-case:x@" + std::to_string(kOnsetS)};
  RunningSystem s(spec);
  ASSERT_TRUE(ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  const auto state = s.probe.collect_estimates(1, 10s);
  ASSERT_FALSE(state.empty());
  ASSERT_LT(static_cast<double>(state.back().sensor_seq) / kLoopRateHz, kOnsetS)
      << "settling took longer than the shake's onset: the test measures nothing";

  wait_platform_time(s.probe, kOnsetS + 2.0, 120s);  // past the onset transient
  const auto estimates = s.probe.collect_estimates(8000, 120s);  // 4 s: twelve periods of 3 Hz
  ASSERT_EQ(estimates.size(), 8000u) << s.system.logs();
  const double t = acceleration_transmissibility(estimates, 0, 3.0, kLoopRateHz);
  const double db = 20.0 * std::log10(t);
  const double stroke_used = max_abs_pose_translation(estimates);
  std::printf("  0.1 g at 3 Hz along x: floater/stator acceleration %.4f (%.1f dB); peak relative "
              "displacement %.2f mm of the 5 mm stroke\n", t, db, stroke_used * 1e3);
  EXPECT_LE(db, -20.0);
  EXPECT_LT(stroke_used, 4.5e-3);
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kIsolate);
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 0ms)) << "the floater touched an end stop";
}

}  // namespace
}  // namespace mvip::integration
