// The mode manager (health) killed with SIGKILL during ISOLATE and started
// again, as the launcher restarts it. The restarted health publishes nothing
// before it has learnt the platform's state (startup_survey.hpp), says what
// it found in event 110 and starts from there: the platform goes to a lock at
// the centre, never clamped off centre, never touching a stop, and levitates
// again under the new manager.
//  - Restarted before the clamp driver's bound: it finds the floater lifted
//    off under control and brings it to the centre itself (LOCKING).
//  - Restarted after it: the plant's clamp driver has locked by itself at the
//    centre (events 520, 521), and health finds it clamped (LOCKED).
#include <gtest/gtest.h>

#include <csignal>

#include "system_test_support.hpp"

namespace mvip::integration {
namespace {

constexpr double kCaptureWindowM = 0.2e-3;  // the plant's clamp capture window (ClampCapture::position_m)

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Levitated, isolating, then health killed: what both cases start from.
void isolate_then_kill_health(RunningSystem& s) {
  ASSERT_TRUE(ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  auto& health = s.system.process("health");
  health.send_signal(SIGKILL);
  ASSERT_EQ(health.wait_for_exit(5s).value_or(-1), 128 + SIGKILL);
}

// Clamped where the estimates say: at the centre, within the capture window;
// the floater never touched a stop; everyone runs; LEVITATE works again.
void expect_locked_at_the_centre_and_flying_again(RunningSystem& s) {
  const auto estimates = s.probe.collect_estimates(400, 30s);
  ASSERT_EQ(estimates.size(), 400u) << s.system.logs();
  const double offset = max_abs_pose_translation(estimates);
  std::printf("  locked with |translation| %.1f um\n", offset * 1e6);
  EXPECT_LT(offset, kCaptureWindowM) << "clamped off centre";
  EXPECT_FALSE(s.probe.wait_for_event(510, "", 0ms)) << "the floater touched an end stop";
  EXPECT_EQ(s.system.not_running(), "") << s.system.logs();
  EXPECT_TRUE(s.completes(msg::Mode::kLevitate)) << "the restarted manager could not levitate the platform";
}

TEST(HealthRestart, RestartedOverAFloatingPlatformItBringsTheFloaterToACentredLock) {
  FlightSystemSpec spec;
  spec.domain = 41;
  spec.pacing = "realtime";  // the mode manager's absence must not pace the plant
  // Control and the clamp driver wait longer than the restart takes, so the
  // restarted manager finds the platform as it was: floating, isolating.
  spec.args["control"] = {"--supervisor-silence-ms", "30000"};
  spec.plant_args = {"--supervisor-silence-ms", "30000"};
  RunningSystem s(spec);
  isolate_then_kill_health(s);
  if (HasFatalFailure()) return;
  s.system.restart("health");
  const auto found = s.probe.wait_for_event(110, "-> LOCKING", 30s);
  ASSERT_TRUE(found) << s.system.logs();
  std::printf("  restarted health, event 110: %s\n", found->text.c_str());
  for (const char* part : {"clamps open", "coils on", "lifted off yes", "control ISOLATE", "loop heard"}) {
    EXPECT_TRUE(contains(found->text, part)) << part << " not in: " << found->text;
  }
  ASSERT_TRUE(s.probe.wait_for_mode(msg::Mode::kLocked, 30s)) << s.system.logs();
  EXPECT_FALSE(s.probe.wait_for_event(520, "", 0ms)) << "the clamp driver locked, not the restarted manager";
  expect_locked_at_the_centre_and_flying_again(s);
}

TEST(HealthRestart, RestartedAfterTheClampDriverLockedItFindsThePlatformClamped) {
  FlightSystemSpec spec;
  spec.domain = 42;
  spec.pacing = "realtime";
  RunningSystem s(spec);  // the 3 s default bounds of control and the clamp driver
  isolate_then_kill_health(s);
  if (HasFatalFailure()) return;
  const auto lost = s.probe.wait_for_event(520, "locking by itself", 15s);
  ASSERT_TRUE(lost) << s.system.logs();
  const auto clamped = s.probe.wait_for_event(521, "", 15s);
  ASSERT_TRUE(clamped) << s.system.logs();
  std::printf("  plant: %s; %s\n", lost->text.c_str(), clamped->text.c_str());
  s.system.restart("health");
  const auto found = s.probe.wait_for_event(110, "clamp driver unsupervised", 30s);
  ASSERT_TRUE(found) << s.system.logs();
  std::printf("  restarted health, event 110: %s\n", found->text.c_str());
  EXPECT_TRUE(contains(found->text, "clamps engaged, coils off")) << found->text;
  EXPECT_TRUE(contains(found->text, "-> LOCKED")) << found->text;
  ASSERT_TRUE(s.probe.wait_for_mode(msg::Mode::kLocked, 30s)) << s.system.logs();
  expect_locked_at_the_centre_and_flying_again(s);
}

}  // namespace
}  // namespace mvip::integration
