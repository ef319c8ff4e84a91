// CommandGate, rule by rule (docs/operations.md, "Command intake"): the
// freshness window's edges, per-issuer increasing ids, a replay after a
// junk flood, the per-issuer rate, the bounded issuer table.
#include <gtest/gtest.h>

#include "mvip/health/command_gate.hpp"

namespace mvip::health {
namespace {

using Verdict = CommandGate::Verdict;
using Cause = CommandGate::Cause;

constexpr std::uint64_t kS = 1'000'000'000ULL;
constexpr std::uint64_t kNow = 1000 * kS;  // the manager's clock in these tests

msg::ModeCommand command(std::uint64_t id, std::uint64_t issued_ns = kNow, const std::string& issuer = "console") {
  msg::ModeCommand c;
  c.command_id = id;
  c.requested_mode = msg::Mode::kLevitate;
  c.issuer = issuer;
  c.issued_ns = issued_ns;
  return c;
}

TEST(CommandGateFreshness, TheWindowsEdgesAreInsideOneNanosecondPastThemOutside) {
  CommandGate gate;
  const auto& cfg = gate.config();
  std::uint64_t id = 1;
  EXPECT_EQ(gate.screen(command(id++, kNow - cfg.past_ns), kNow).verdict, Verdict::kPass);
  EXPECT_EQ(gate.screen(command(id++, kNow + cfg.future_ns), kNow).verdict, Verdict::kPass);
  const auto old = gate.screen(command(id++, kNow - cfg.past_ns - 1), kNow);
  EXPECT_EQ(old.verdict, Verdict::kReject);
  EXPECT_EQ(old.cause, Cause::kStale);
  EXPECT_NE(old.reason.find("10.000 s before the mode manager's clock"), std::string::npos) << old.reason;
  const auto ahead = gate.screen(command(id++, kNow + cfg.future_ns + 1), kNow);
  EXPECT_EQ(ahead.cause, Cause::kStale);
  EXPECT_NE(ahead.reason.find("after the mode manager's clock"), std::string::npos) << ahead.reason;
}

TEST(CommandGateFreshness, IssuedZeroIsStaleOnceTheClockIsPastTheWindow) {
  CommandGate gate;
  EXPECT_EQ(gate.screen(command(1, 0), kNow).cause, Cause::kStale);
  EXPECT_EQ(gate.screen(command(2, UINT64_MAX), kNow).cause, Cause::kStale);  // no overflow either way
}

TEST(CommandGateIds, EachIssuersIdsMustIncrease) {
  CommandGate gate;
  ASSERT_EQ(gate.screen(command(10), kNow).verdict, Verdict::kPass);
  const auto repeat = gate.screen(command(10), kNow);
  EXPECT_EQ(repeat.verdict, Verdict::kDuplicate);
  EXPECT_EQ(repeat.cause, Cause::kRepeat);
  const auto older = gate.screen(command(9), kNow);
  EXPECT_EQ(older.verdict, Verdict::kDuplicate);
  EXPECT_EQ(older.cause, Cause::kOlderId);
  EXPECT_NE(older.reason.find("not above its last id 10"), std::string::npos) << older.reason;
  EXPECT_EQ(gate.screen(command(11), kNow).verdict, Verdict::kPass);
  // Another issuer's ids are its own: the same number passes there.
  EXPECT_EQ(gate.screen(command(10, kNow, "web"), kNow).verdict, Verdict::kPass);
}

TEST(CommandGateIds, IdZeroAndNoIssuerAreRejected) {
  CommandGate gate;
  EXPECT_EQ(gate.screen(command(0), kNow).cause, Cause::kReservedId);
  EXPECT_EQ(gate.screen(command(1, kNow, ""), kNow).cause, Cause::kNoIssuer);
}

// The hole of the old 256-id window: junk no longer flushes a remembered id,
// whether it comes from other issuers (at any rate) or from the same one.
TEST(CommandGateIds, AReplayAfterAJunkFloodIsStillADuplicate) {
  CommandGate gate;
  ASSERT_EQ(gate.screen(command(500), kNow).verdict, Verdict::kPass);
  std::uint64_t t = kNow;
  for (std::uint64_t i = 1; i <= 100'000; ++i) {
    t += 1000;  // 100,000 junk commands within 0.1 s
    gate.screen(command(1'000'000 + i, t, "junk" + std::to_string(i % 50)), t);
    gate.screen(command(i % 500, t, "console"), t);  // the same issuer's old ids, replayed
  }
  EXPECT_LE(gate.issuers(), gate.config().max_issuers);
  EXPECT_EQ(gate.screen(command(500), t).verdict, Verdict::kDuplicate);
  EXPECT_EQ(gate.screen(command(501), t).verdict, Verdict::kPass);
}

TEST(CommandGateIds, AnIssuerSilentPastTheWindowIsForgottenAndItsOldCommandsAreStale) {
  CommandGate gate;
  ASSERT_EQ(gate.screen(command(500), kNow).verdict, Verdict::kPass);
  const std::uint64_t later = kNow + 12 * kS;  // past the 10 s + 1 s window
  const auto replay = gate.screen(command(500), later);
  EXPECT_EQ(replay.verdict, Verdict::kReject);
  EXPECT_EQ(replay.cause, Cause::kStale);  // forgotten, but the replay is stale
  EXPECT_EQ(gate.screen(command(400, later), later).verdict, Verdict::kPass);  // a fresh start
}

TEST(CommandGateRate, ABurstPassesThenTheRateThenEverySecondRefills) {
  CommandGate gate;  // 20 a burst, 10 a second
  std::uint64_t id = 1;
  for (int i = 0; i < 20; ++i) ASSERT_EQ(gate.screen(command(id++), kNow).verdict, Verdict::kPass) << i;
  const auto over = gate.screen(command(id++), kNow);
  EXPECT_EQ(over.verdict, Verdict::kReject);
  EXPECT_EQ(over.cause, Cause::kRateLimited);
  EXPECT_NE(over.reason.find("rate limit: issuer 'console' may send 10 commands a second"), std::string::npos)
      << over.reason;
  // The rate-limited id is the issuer's last: it cannot come back later.
  EXPECT_EQ(gate.screen(command(id - 1, kNow + kS), kNow + kS).verdict, Verdict::kDuplicate);
  // One second refills ten.
  const std::uint64_t t = kNow + kS;
  for (int i = 0; i < 10; ++i) ASSERT_EQ(gate.screen(command(id++, t), t).verdict, Verdict::kPass) << i;
  EXPECT_EQ(gate.screen(command(id++, t), t).cause, Cause::kRateLimited);
  // Another issuer has its own bucket.
  EXPECT_EQ(gate.screen(command(1, t, "web"), t).verdict, Verdict::kPass);
}

TEST(CommandGateIssuers, TheTableIsBoundedAndNewIssuersAreRejectedWhenFull) {
  CommandGateConfig cfg;
  cfg.max_issuers = 3;
  CommandGate gate(cfg);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(gate.screen(command(1, kNow, "i" + std::to_string(i)), kNow).verdict, Verdict::kPass);
  const auto full = gate.screen(command(1, kNow, "i3"), kNow);
  EXPECT_EQ(full.cause, Cause::kTooManyIssuers);
  EXPECT_EQ(gate.screen(command(2, kNow, "i0"), kNow).verdict, Verdict::kPass);  // a known one still passes
  const std::uint64_t later = kNow + 12 * kS;  // everyone silent past the window: room again
  EXPECT_EQ(gate.screen(command(1, later, "i3"), later).verdict, Verdict::kPass);
  EXPECT_EQ(gate.issuers(), 1u);
}

TEST(CommandGateConfigCheck, BadConfigurationThrowsNamingTheField) {
  CommandGateConfig c;
  c.rate_per_s = 0.0;
  EXPECT_THROW(CommandGate{c}, std::invalid_argument);
  c = {};
  c.burst = 0.5;
  EXPECT_THROW(CommandGate{c}, std::invalid_argument);
  c = {};
  c.max_issuers = 0;
  EXPECT_THROW(CommandGate{c}, std::invalid_argument);
}

}  // namespace
}  // namespace mvip::health
