// CommandIntake: the gate and the mode manager together, as health runs
// them. Every malformed command gets one REJECTED ack with a reason
// (including out-of-range enum values), duplicates an event and no ack,
// every outcome is counted, and a flood's log stays a few lines a second.
#include <gtest/gtest.h>

#include "mvip/health/command_intake.hpp"

namespace mvip::health {
namespace {

using msg::AckStage;
using msg::Mode;

constexpr std::uint64_t kS = 1'000'000'000ULL;
constexpr std::uint64_t kT0 = 100 * kS;

msg::ModeCommand command(std::uint64_t id, Mode requested, std::uint64_t issued_ns = kT0) {
  msg::ModeCommand c;
  c.command_id = id;
  c.requested_mode = requested;
  c.issuer = "console";
  c.issued_ns = issued_ns;
  return c;
}

struct Fixture {
  Fixture() { manager.update(PlatformObservation{}, kT0); }  // clamped, no fault, controllable
  ModeManager manager;
  CommandIntake intake;
};

void expect_rejected(const CommandIntake::Outcome& out, const std::string& why) {
  ASSERT_EQ(out.acks.size(), 1u);
  EXPECT_EQ(out.acks[0].stage, AckStage::kRejected);
  EXPECT_NE(out.acks[0].reason.find(why), std::string::npos) << out.acks[0].reason;
  EXPECT_FALSE(out.event.has_value());
}

TEST(CommandIntake, OutOfRangeEnumValuesAreAnsweredRejectedWithAReason) {
  Fixture f;
  expect_rejected(f.intake.handle(f.manager, command(1, static_cast<Mode>(9)), kT0), "unknown mode value 9");
  auto bad_kind = command(2, Mode::kLevitate);
  bad_kind.kind = static_cast<msg::CommandKind>(5);
  expect_rejected(f.intake.handle(f.manager, bad_kind, kT0), "unknown command kind value 5");
  EXPECT_EQ(f.manager.mode(), Mode::kLocked);
  EXPECT_EQ(f.intake.counters().rejected, 2u);
}

TEST(CommandIntake, AStaleCommandIsRejectedAndCounted) {
  Fixture f;
  const auto out = f.intake.handle(f.manager, command(1, Mode::kLevitate, kT0 - 11 * kS), kT0);
  expect_rejected(out, "stale: issued_ns");
  EXPECT_NE(out.acks[0].reason.find("mode LOCKED accepts: LEVITATE, LOCK"), std::string::npos) << out.acks[0].reason;
  EXPECT_EQ(f.intake.counters().stale, 1u);
  EXPECT_EQ(f.manager.mode(), Mode::kLocked);
}

TEST(CommandIntake, ADuplicateIdBecomesAnEventAndPublishesNoAck) {
  Fixture f;
  const auto first = f.intake.handle(f.manager, command(7, Mode::kLevitate), kT0);
  ASSERT_EQ(first.acks.size(), 2u);  // ACCEPTED, EXECUTING
  const auto state = f.manager.state();
  const auto dup = f.intake.handle(f.manager, command(7, Mode::kLocked), kT0 + 1);
  EXPECT_TRUE(dup.acks.empty());  // the acks of command 7 stand
  ASSERT_TRUE(dup.event.has_value());
  EXPECT_EQ(dup.event->code, kDuplicateCommandEvent);
  EXPECT_EQ(dup.event->severity, msg::Severity::kWarning);
  EXPECT_NE(dup.event->text.find("duplicate command id 7"), std::string::npos) << dup.event->text;
  EXPECT_EQ(f.manager.state(), state);  // the mode manager never saw it
  EXPECT_EQ(f.intake.counters().duplicate, 1u);
}

// What the multi-process flood test checks on the bus, here exactly: a
// flood of junk (out-of-range, stale, over the rate, replays) leaves the
// mode alone, every junk command is answered or counted, the legitimate
// command id stays remembered, and the log has a few lines a second.
TEST(CommandIntake, AJunkFloodLeavesTheModeAndIsCountedWithABoundedLog) {
  Fixture f;
  ASSERT_EQ(f.intake.handle(f.manager, command(1000, Mode::kLevitate), kT0).acks.back().stage, AckStage::kExecuting);
  const auto executing = f.manager.state();
  std::uint64_t t = kT0;
  std::uint64_t logged = 0, acks = 0, events = 0;
  for (std::uint64_t i = 1; i <= 100'000; ++i) {
    t += 10'000;  // 100,000 commands in one second
    msg::ModeCommand junk = command(2000 + i, static_cast<Mode>(6 + i % 3), t);
    junk.issuer = i % 2 ? "console" : "junk";
    if (i % 7 == 0) junk.issued_ns = 0;    // stale
    if (i % 11 == 0) junk.command_id = 5;  // a replay of an old id
    const auto out = f.intake.handle(f.manager, junk, t);
    for (const auto& a : out.acks) {
      ASSERT_EQ(a.stage, AckStage::kRejected) << "junk command " << a.command_id << " was not rejected";
      ASSERT_FALSE(a.reason.empty());
    }
    acks += out.acks.size();
    logged += out.log.has_value();
    events += out.event.has_value();
  }
  EXPECT_EQ(f.manager.state(), executing);
  const auto& c = f.intake.counters();
  EXPECT_EQ(c.received, 100'001u);
  EXPECT_EQ(c.accepted, 1u);
  EXPECT_EQ(c.rejected + c.duplicate + c.accepted, c.received);
  EXPECT_EQ(c.rejected, acks);
  EXPECT_GT(c.rate_limited, 70'000u);  // all fresh junk past the bursts (the rest is stale or a replay)
  EXPECT_GT(c.stale, 0u);
  EXPECT_GT(c.duplicate, 0u);
  EXPECT_LE(logged, 10u);  // 5 a second over one second (and the first window's)
  EXPECT_LE(events, logged);
  // The legitimate command's id was not flushed: its replay is a duplicate.
  const std::uint64_t duplicates = c.duplicate;
  const auto replay = f.intake.handle(f.manager, command(1000, Mode::kLevitate, t), t + 2 * kS);
  EXPECT_TRUE(replay.acks.empty());
  EXPECT_EQ(f.intake.counters().duplicate, duplicates + 1);
  EXPECT_EQ(f.manager.state(), executing);
}

TEST(CommandIntake, TheNextLoggedLineSaysHowManyWereLeftOut) {
  Fixture f;
  std::vector<std::string> lines;
  for (std::uint64_t i = 1; i <= 8; ++i) {
    auto out = f.intake.handle(f.manager, command(i, Mode::kIsolate), kT0);
    if (out.log) lines.push_back(*out.log);
  }
  ASSERT_EQ(lines.size(), 5u);
  const auto next = f.intake.handle(f.manager, command(9, Mode::kIsolate, kT0 + kS), kT0 + kS);
  ASSERT_TRUE(next.log.has_value());
  EXPECT_NE(next.log->find("(3 rejected or duplicate commands not logged before this one)"), std::string::npos)
      << *next.log;
}

TEST(CommandIntake, FillsModeStateCounters) {
  Fixture f;
  f.intake.handle(f.manager, command(1, Mode::kLevitate), kT0);
  f.intake.handle(f.manager, command(1, Mode::kLevitate), kT0);
  f.intake.handle(f.manager, command(2, Mode::kIsolate), kT0);
  msg::ModeState s;
  f.intake.fill(s);
  EXPECT_EQ(s.commands_received, 3u);
  EXPECT_EQ(s.commands_accepted, 1u);
  EXPECT_EQ(s.commands_rejected, 1u);
  EXPECT_EQ(s.commands_duplicate, 1u);
}

}  // namespace
}  // namespace mvip::health
