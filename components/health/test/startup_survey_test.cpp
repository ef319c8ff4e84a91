// A starting mode manager learns the platform's real state before its first
// ModeState (startup_survey.hpp): what it waits for, how long, which mode it
// starts in for each state it finds, what event 110 says, and the mode
// manager entering that start (never a clamp ordered at an uncentred pose).
#include "mvip/health/startup_survey.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "mode_test_support.hpp"

namespace mvip::health {
namespace {

using msg::Mode;
using test::kMs;
using test::safety;

// Killed during ISOLATE and restarted: floating, control isolating, loop running.
StartupEvidence isolating() {
  StartupEvidence e;
  e.safety = safety(false, true, true);
  e.control_mode = Mode::kIsolate;
  e.loop_heard = true;
  e.offset_m = 3e-6;
  return e;
}

StartupEvidence clamped() {
  StartupEvidence e;
  e.safety = safety(true, false, false);
  e.control_mode = Mode::kLocked;
  e.loop_heard = true;
  return e;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StartupSurvey, WaitsForSafetyStateControlAndTheLoopThenDecidesOnce) {
  StartupSurvey survey(5.0, 1000 * kMs);
  StartupEvidence e = isolating();
  e.safety.reset();
  EXPECT_FALSE(survey.decide(e, 2000 * kMs)) << "no SafetyState yet";
  e = isolating();
  e.control_mode.reset();
  EXPECT_FALSE(survey.decide(e, 2000 * kMs)) << "control not heard yet";
  e = isolating();
  e.loop_heard = false;
  EXPECT_FALSE(survey.decide(e, 2000 * kMs)) << "loop not heard yet";
  EXPECT_FALSE(survey.decided());
  const auto finding = survey.decide(isolating(), 2010 * kMs);
  ASSERT_TRUE(finding);
  EXPECT_EQ(finding->mode, Mode::kLocking);
  EXPECT_TRUE(survey.decided());
  EXPECT_FALSE(survey.decide(isolating(), 2020 * kMs)) << "once";
}

TEST(StartupSurvey, AFloatingPlatformStartsLockingNeverClampedWhereItIs) {
  const auto f = choose_start(isolating());
  EXPECT_EQ(f.mode, Mode::kLocking);
  EXPECT_EQ(f.severity, msg::Severity::kWarning);
  EXPECT_TRUE(f.reason.empty());
  // Event 110 says what was found, and what follows from it.
  for (const char* part : {"clamps open", "coils on", "lifted off yes", "contact no", "control ISOLATE", "loop heard",
                           "|pos| 0.003 mm", "-> LOCKING"}) {
    EXPECT_TRUE(has(f.text, part)) << part << " not in: " << f.text;
  }
  EXPECT_LE(f.text.size(), msg::kEventTextMax);
}

TEST(StartupSurvey, AClampedPlatformStartsLocked) {
  const auto f = choose_start(clamped());
  EXPECT_EQ(f.mode, Mode::kLocked);
  EXPECT_EQ(f.severity, msg::Severity::kInfo);
  EXPECT_TRUE(has(f.text, "start: clamps engaged, coils off")) << f.text;
  EXPECT_TRUE(has(f.text, "-> LOCKED")) << f.text;
  // Locked by the plant's clamp driver while the manager was gone: said so.
  auto e = clamped();
  e.safety->supervisor_lost = true;
  e.control_mode = Mode::kLocking;
  const auto by_driver = choose_start(e);
  EXPECT_EQ(by_driver.mode, Mode::kLocked);
  EXPECT_TRUE(has(by_driver.text, "clamp driver unsupervised")) << by_driver.text;
}

TEST(StartupSurvey, AFaultOrAFloaterNothingCanCentreIsAnEmergencyLock) {
  auto faulty = isolating();
  faulty.fault = "floater near the stroke limit";
  auto f = choose_start(faulty);
  EXPECT_EQ(f.mode, Mode::kEmergencyLocked);
  EXPECT_EQ(f.severity, msg::Severity::kCritical);
  EXPECT_EQ(f.reason, "fault: floater near the stroke limit");
  auto clamped_faulty = clamped();
  clamped_faulty.fault = "healthy coils cannot produce all six wrench directions";
  EXPECT_EQ(choose_start(clamped_faulty).mode, Mode::kEmergencyLocked) << "a fault needs the operator's ack-fault";
  auto no_loop = isolating();
  no_loop.loop_heard = false;
  f = choose_start(no_loop);
  EXPECT_EQ(f.mode, Mode::kEmergencyLocked);
  EXPECT_EQ(f.reason, "no control loop heard");
  auto weak = isolating();
  weak.controllable = false;
  EXPECT_EQ(choose_start(weak).mode, Mode::kEmergencyLocked);
}

TEST(StartupSurvey, TheBoundDecidesOnWhatWasHeard) {
  StartupSurvey survey(5.0, 0);
  StartupEvidence only_loop;  // no SafetyState, no control: the plant silent
  only_loop.loop_heard = true;
  EXPECT_FALSE(survey.decide(only_loop, 4999 * kMs));
  const auto f = survey.decide(only_loop, 5000 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->mode, Mode::kLocking) << "clamps unknown: only a centred lock may close them";
  EXPECT_TRUE(has(f->text, "start after 5 s without all inputs: no SafetyState; control not heard")) << f->text;
  StartupSurvey clamped_late(5.0, 0);
  auto e = clamped();
  e.loop_heard = false;  // a slow discovery of the loop: the clamps are what matters
  const auto locked = clamped_late.decide(e, 6000 * kMs);
  ASSERT_TRUE(locked);
  EXPECT_EQ(locked->mode, Mode::kLocked);
  EXPECT_EQ(locked->severity, msg::Severity::kWarning) << "an incomplete survey is worth a warning";
  StartupSurvey nothing(5.0, 0);
  const auto silent = nothing.decide(StartupEvidence{}, 5000 * kMs);
  ASSERT_TRUE(silent);
  EXPECT_EQ(silent->mode, Mode::kEmergencyLocked) << "nothing heard at all";
}

TEST(StartupSurvey, RefusesABoundThatIsNotAPositiveTime) {
  EXPECT_THROW(StartupSurvey(0.0, 0), std::invalid_argument);
  EXPECT_THROW(StartupSurvey(std::numeric_limits<double>::quiet_NaN(), 0), std::invalid_argument);
  try {
    StartupSurvey(-1.0, 0);
    FAIL() << "accepted -1 s";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(has(e.what(), "wait_s")) << e.what();
  }
}

std::vector<msg::Event> events_with(ModeManager& m, std::uint32_t code) {
  std::vector<msg::Event> out;
  for (auto& e : m.take_events()) {
    if (e.code == code) out.push_back(e);
  }
  return out;
}

TEST(ModeManagerStart, LockingFromAFloatingStartEndsLockedOnlyWhenTheClampsSayClosed) {
  ModeManager m(test::settle_only(), 0);
  m.start_in(choose_start(isolating()), 10 * kMs);
  EXPECT_EQ(m.mode(), Mode::kLocking);
  EXPECT_TRUE(m.deadline_ns()) << "an uncommanded LOCKING is bounded";
  const auto found = events_with(m, kStartFindingEvent);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(has(found[0].text, "-> LOCKING")) << found[0].text;
  auto obs = test::floating(1e-3);  // 1 mm off centre: LOCKING holds, nothing is clamped here
  m.update(obs, 20 * kMs);
  EXPECT_EQ(m.mode(), Mode::kLocking);
  obs = test::floating();
  obs.clamped = true;  // the plant closed the clamps at the centre
  obs.lifted_off = false;
  m.update(obs, 3000 * kMs);
  EXPECT_EQ(m.mode(), Mode::kLocked);
}

TEST(ModeManagerStart, ClampedAndEmergencyStarts) {
  ModeManager locked(test::settle_only(), 0);
  locked.start_in(choose_start(clamped()), 10 * kMs);
  EXPECT_EQ(locked.mode(), Mode::kLocked);
  EXPECT_EQ(events_with(locked, kStartFindingEvent).size(), 1u);
  ModeManager emergency(test::settle_only(), 0);
  auto e = isolating();
  e.loop_heard = false;
  emergency.start_in(choose_start(e), 10 * kMs);
  EXPECT_EQ(emergency.mode(), Mode::kEmergencyLocked);
  const auto lock = emergency.take_events();
  bool said = false;
  for (const auto& ev : lock) said = said || (ev.code == 400 && has(ev.text, "at start: no control loop heard"));
  EXPECT_TRUE(said) << "event 400 names the start's reason";
  // Leaving it needs the operator, as after any emergency lock.
  const auto acks = emergency.handle(test::command(1, Mode::kLevitate), 20 * kMs);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, msg::AckStage::kRejected);
}

TEST(ModeManagerStart, RefusesAFloatingStartAndLeavesTheManagerLocked) {
  ModeManager m(test::settle_only(), 0);
  StartFinding f;
  f.mode = Mode::kIsolate;
  EXPECT_THROW(m.start_in(f, 10 * kMs), std::invalid_argument);
  EXPECT_EQ(m.mode(), Mode::kLocked);
}

}  // namespace
}  // namespace mvip::health
