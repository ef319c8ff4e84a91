// TelemetryLimits: each documented limit flags its row, at WARN then ALARM.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mvip/ground/telemetry_limits.hpp"

namespace mvip::ground {
namespace {

TelemetryLimits shipped_limits() { return TelemetryLimits(limits_for(core::PlatformConfig{})); }

TEST(TelemetryLimits, AQuietSampleHasNoFlags) {
  const auto a = shipped_limits().assess(msg::PlatformTelemetry{}, 0.02);
  EXPECT_TRUE(a.flags.empty());
  EXPECT_EQ(a.worst(), Level::kOk);
}

TEST(TelemetryLimits, TranslationWarnsAbove1mmAndAlarmsAt4mmOfThe5mmStroke) {
  const auto limits = shipped_limits();
  msg::PlatformTelemetry t;
  t.pose[0] = -1.2e-3;
  t.pose[1] = 4.1e-3;
  const auto a = limits.assess(t, 0.0);
  EXPECT_EQ(a.pose[0], Level::kWarn);
  EXPECT_EQ(a.pose[1], Level::kAlarm);
  EXPECT_EQ(a.pose[2], Level::kOk);
  ASSERT_EQ(a.flags.size(), 2u);
  EXPECT_EQ(a.flags[0].quantity, "x");
  EXPECT_EQ(a.flags[0].text, "|x| 1.200 mm > 1.000 mm");
  EXPECT_EQ(a.worst(), Level::kAlarm);
}

TEST(TelemetryLimits, VerticalBoundsFollowTheShorter4mmStroke) {
  msg::PlatformTelemetry t;
  t.pose[2] = 3.3e-3;  // > 80 % of 4 mm, < 4 mm
  EXPECT_EQ(shipped_limits().assess(t, 0.0).pose[2], Level::kAlarm);
  t.pose[2] = 0.9e-3;
  EXPECT_EQ(shipped_limits().assess(t, 0.0).pose[2], Level::kWarn);
}

TEST(TelemetryLimits, AnglesWarnAbove10mradAndAlarmAt40mrad) {
  msg::PlatformTelemetry t;
  t.pose[3] = 11e-3;
  t.pose[5] = -45e-3;
  const auto a = shipped_limits().assess(t, 0.0);
  EXPECT_EQ(a.pose[3], Level::kWarn);
  EXPECT_EQ(a.pose[4], Level::kOk);
  EXPECT_EQ(a.pose[5], Level::kAlarm);
}

TEST(TelemetryLimits, CurrentsWarnAbove80PercentAndAlarmAtThePlatformLimit) {
  core::PlatformConfig platform;
  platform.limits.current_limit_a = 3.0;
  const TelemetryLimits limits(limits_for(platform));
  msg::PlatformTelemetry t;
  t.current[0] = 2.3;   // 77 %
  t.current[2] = -2.5;  // 83 %
  t.current[7] = 3.0;   // saturated at the limit
  const auto a = limits.assess(t, 0.0);
  EXPECT_EQ(a.current[0], Level::kOk);
  EXPECT_EQ(a.current[2], Level::kWarn);
  EXPECT_EQ(a.current[7], Level::kAlarm);
  ASSERT_EQ(a.flags.size(), 2u);
  EXPECT_EQ(a.flags[0].quantity, "coil 3");
  EXPECT_EQ(a.flags[1].text, "|I8| 3.000 A = 100 % of 3.00 A");
}

TEST(TelemetryLimits, TheLastSecondsMissRateWarnsAboveTheTargetAndAlarmsAboveFdirsThreshold) {
  msg::PlatformTelemetry t;
  t.loop.deadline_misses = 5000;  // long ago: the cumulative count alone flags nothing
  t.loop.last_second_cycles = 2000;
  const auto limits = shipped_limits();
  EXPECT_EQ(limits.assess(t, 0.0).loop, Level::kOk);
  t.loop.last_second_misses = 1;  // 5e-4 > 1e-4
  auto a = limits.assess(t, 0.0);
  EXPECT_EQ(a.loop, Level::kWarn);
  ASSERT_EQ(a.flags.size(), 1u);
  EXPECT_EQ(a.flags[0].text, "1 of 2000 cycles late in the last second (0.0005 > 0.0001)");
  t.loop.last_second_misses = 20;  // exactly FDIR's 1 %: still a warning
  EXPECT_EQ(limits.assess(t, 0.0).loop, Level::kWarn);
  t.loop.last_second_misses = 21;
  EXPECT_EQ(limits.assess(t, 0.0).loop, Level::kAlarm);
}

TEST(TelemetryLimits, OldTelemetryIsStale) {
  msg::PlatformTelemetry t;
  const auto limits = shipped_limits();
  EXPECT_EQ(limits.assess(t, 0.4).stale, Level::kOk);
  EXPECT_EQ(limits.assess(t, 0.6).stale, Level::kAlarm);
}

TEST(TelemetryLimits, RefusesBoundsOutOfOrderNamingTheField) {
  auto bad = limits_for(core::PlatformConfig{});
  bad.angle_warn_rad = 0.05;  // above the 40 mrad alarm
  try {
    TelemetryLimits{bad};
    ADD_FAILURE() << "accepted warn > alarm";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("angle"), std::string::npos) << e.what();
  }
  auto stale = limits_for(core::PlatformConfig{});
  stale.stale_after_s = 0.0;
  EXPECT_THROW(TelemetryLimits{stale}, std::invalid_argument);
}

}  // namespace
}  // namespace mvip::ground
