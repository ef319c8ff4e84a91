// SupervisorWatch: no ModeState for the silence bound after the first one ->
// EMERGENCY_LOCKED once; the next ModeState ends the silence.
#include "mvip/control/supervisor_watch.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace mvip::control {
namespace {

constexpr std::uint64_t kMs = 1'000'000;

msg::ModeState isolating() {
  msg::ModeState s;
  s.seq = 7;
  s.mode = msg::Mode::kIsolate;
  s.coil_health_mask = 0xFB;
  s.active_command_id = 42;
  return s;
}

TEST(SupervisorWatch, LocksOnceWhenTheModeManagerFallsSilent) {
  SupervisorWatch watch({1000.0});
  watch.heard(isolating(), 5000 * kMs);
  EXPECT_FALSE(watch.check(5999 * kMs)) << "inside the bound";
  const auto locked = watch.check(6000 * kMs);
  ASSERT_TRUE(locked);
  EXPECT_EQ(locked->mode, msg::Mode::kEmergencyLocked);
  EXPECT_EQ(locked->coil_health_mask, 0xFB) << "the coil mask is kept";
  EXPECT_EQ(locked->active_command_id, 0u) << "no command executes any more";
  EXPECT_TRUE(watch.silent());
  EXPECT_FALSE(watch.check(9000 * kMs)) << "once per silence";
}

TEST(SupervisorWatch, ANewModeStateEndsTheSilenceAndRearmsTheWatch) {
  SupervisorWatch watch({1000.0});
  watch.heard(isolating(), 0);
  ASSERT_TRUE(watch.check(1000 * kMs));
  watch.heard(isolating(), 1500 * kMs);
  EXPECT_FALSE(watch.silent());
  EXPECT_FALSE(watch.check(2400 * kMs));
  EXPECT_TRUE(watch.check(2500 * kMs));
}

TEST(SupervisorWatch, StaysQuietBeforeTheFirstModeStateAndOnAClockStepBack) {
  SupervisorWatch watch({1000.0});
  EXPECT_FALSE(watch.check(1'000'000 * kMs)) << "no supervisor yet: control is locked anyway";
  watch.heard(isolating(), 5000 * kMs);
  EXPECT_FALSE(watch.check(1000 * kMs));
  EXPECT_FALSE(watch.silent());
}

TEST(SupervisorWatch, RefusesABoundThatIsNotAPositiveNumberOfMilliseconds) {
  EXPECT_THROW(SupervisorWatch({0.0}), std::invalid_argument);
  EXPECT_THROW(SupervisorWatch({std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
  try {
    SupervisorWatch({-5.0});
    FAIL() << "accepted -5 ms";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("silence_ms"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::control
