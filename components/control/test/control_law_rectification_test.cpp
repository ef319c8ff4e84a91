#include <gtest/gtest.h>

#include <cmath>

#include "law_fixture.hpp"

namespace mvip::control {
namespace {

using msg::Mode;
using test::estimate;
using test::mode_state;
using test::tuned_platform;

msg::CalibrationResult result(const core::Mat6& r, bool converged = true) {
  msg::CalibrationResult c;
  c.run_id = 42;
  c.converged = converged;
  c.rectification = r;
  return c;
}

core::Mat6 plausible_rectification() {
  core::Mat6 r = core::Mat6::Identity() * 1.05;
  r(0, 1) = 0.02;
  r(4, 3) = -0.03;
  return r;
}

TEST(ControlLawRectification, AConvergedWellConditionedResultIsAppliedToTheOutput) {
  ControlLaw law(tuned_platform());
  const auto r = plausible_rectification();
  const auto outcome = law.apply_calibration(result(r));
  ASSERT_TRUE(outcome.applied) << outcome.reason;
  EXPECT_EQ(law.controller().rectification(), r);
  // R_rt applies last: the command is R_rt times the loops' forces.
  law.set_mode_state(mode_state(Mode::kLevitate));
  msg::WrenchCommand out;
  core::Vec6 pose = core::Vec6::Constant(2e-4);
  for (std::uint64_t k = 0; k < 20; ++k) law.step(estimate(k, pose), 5, out);
  EXPECT_TRUE(out.wrench.isApprox(r * law.controller().loop_forces(), 1e-12));
}

struct BadCase {
  const char* name;
  msg::CalibrationResult result;
  const char* reason_contains;
};

TEST(ControlLawRectification, BadResultsAreIgnoredWithTheReasonAndKeepTheCurrentRectification) {
  core::Mat6 nan = plausible_rectification();
  nan(2, 3) = std::nan("");
  core::Mat6 ill = core::Mat6::Identity();
  ill(5, 5) = 1e-4;  // condition 1e4
  core::Mat6 singular = core::Mat6::Identity();
  singular.row(3).setZero();
  const BadCase cases[] = {
      {"not converged", result(plausible_rectification(), false), "not converged"},
      {"NaN", result(nan), "not finite"},
      {"ill-conditioned", result(ill), "condition number"},
      {"singular", result(singular), "condition number"},
  };
  ControlLaw law(tuned_platform());
  const auto good = plausible_rectification();
  ASSERT_TRUE(law.apply_calibration(result(good)).applied);
  for (const auto& c : cases) {
    const auto outcome = law.apply_calibration(c.result);
    EXPECT_FALSE(outcome.applied) << c.name;
    EXPECT_NE(outcome.reason.find(c.reason_contains), std::string::npos) << c.name << ": " << outcome.reason;
    EXPECT_NE(outcome.reason.find("run 42"), std::string::npos) << outcome.reason;
    EXPECT_EQ(law.controller().rectification(), good) << c.name;
  }
  EXPECT_EQ(law.counters().rectifications_refused, 4u);
}

TEST(ControlLawTelemetry, IsDecimatedTo50HzFrom2kHzEstimates) {
  ControlLaw law(tuned_platform());
  law.set_mode_state(mode_state(Mode::kLevitate));
  msg::WrenchCommand out;
  msg::PlatformTelemetry t;
  std::vector<std::uint64_t> stamps;
  for (std::uint64_t k = 0; k < 2000; ++k) {  // one second
    law.step(estimate(k), 1000 + k, out);
    if (law.take_telemetry({}, t)) {
      stamps.push_back(k);
      EXPECT_EQ(t.seq, stamps.size());
    }
  }
  ASSERT_EQ(stamps.size(), 50u);
  for (std::size_t i = 0; i < stamps.size(); ++i) EXPECT_EQ(stamps[i], 40 * i);  // every 20 ms
}

TEST(ControlLawTelemetry, KeepsTheMeanRateUnderJitterAndResyncsAfterAGap) {
  ControlLaw law(tuned_platform());
  msg::WrenchCommand out;
  msg::PlatformTelemetry t;
  int count = 0;
  std::uint64_t k = 0;
  for (; k < 4000; ++k) {  // 2 s with +/-0.2 ms jitter on the stamps
    auto e = estimate(k);
    e.stamp_ns += (k % 3 == 0) ? 200'000 : 0;
    law.step(e, 5, out);
    count += law.take_telemetry({}, t) ? 1 : 0;
  }
  EXPECT_NEAR(count, 100, 1);
  auto late = estimate(k++);
  late.stamp_ns += 5'000'000'000ull;  // 5 s of silence: one sample, not a burst of 250
  law.step(late, 5, out);
  EXPECT_TRUE(law.take_telemetry({}, t));
  auto next = estimate(k);
  next.stamp_ns = late.stamp_ns + test::kPeriodNs;
  law.step(next, 5, out);
  EXPECT_FALSE(law.take_telemetry({}, t));
}

TEST(ControlLawTelemetry, CarriesStateWrenchCurrentsPowerAndLoopStatistics) {
  ControlLaw law(tuned_platform(true));
  auto ms = mode_state(Mode::kIsolate);
  ms.coil_health_mask = 0xFD;
  law.set_mode_state(ms);
  msg::CoilCurrents currents;
  currents.current << 1.0, -0.5, 0.0, 2.0, 0.0, 0.0, -1.0, 0.25;
  law.set_coil_currents(currents);
  auto e = estimate(3, core::Vec6::Constant(1e-5));
  e.velocity = core::Vec6::Constant(-2e-5);
  e.floater_accel << 0.1, 0.2, 9.81;
  e.stator_accel << 0.0, 0.0, 9.80;
  msg::WrenchCommand out;
  law.step(e, 77, out);
  msg::LoopStatistics loop;
  loop.cycles = 9;
  msg::PlatformTelemetry t;
  ASSERT_TRUE(law.take_telemetry(loop, t));
  EXPECT_EQ(t.mode, Mode::kIsolate);
  EXPECT_EQ(t.stamp_ns, 77u);
  EXPECT_EQ(t.pose, e.pose);
  EXPECT_EQ(t.velocity, e.velocity);
  EXPECT_EQ(t.floater_accel, e.floater_accel);
  EXPECT_EQ(t.stator_accel, e.stator_accel);
  EXPECT_EQ(t.wrench, out.wrench);
  EXPECT_EQ(t.current, currents.current);
  EXPECT_DOUBLE_EQ(t.power_w, (1.0 + 0.25 + 4.0 + 1.0 + 0.0625) * 6.85 / 4.0);
  EXPECT_EQ(t.coil_health_mask, 0xFD);
  EXPECT_EQ(t.loop, loop);
}

}  // namespace
}  // namespace mvip::control
