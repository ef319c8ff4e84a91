// Item 7 of issue 14: while the platform ISOLATEs, three outsiders try LOCK
// (a participant with no certificate, one with a certificate of another CA,
// one with a valid identity that has no grant to write ModeCommand). None is
// executed: health acknowledges none of their commands and the platform
// stays in ISOLATE; the authorised console still commands. On the Fast DDS
// system and on the mixed one (flight on Cyclone, console on Fast DDS, as
// deployment/mixed-stack.yaml).
//
// Issue 14 item 5, on the same systems: a holder of a valid console identity
// floods health with 100,000 junk commands (command_flood.hpp: out-of-range
// values, stale, over the rate, replays of the console's last command).
// Every one health answers is REJECTED with a reason, the counters in
// ModeState add up, the replays are never executed, the platform stays in
// ISOLATE, ModeState is still heard, and the authorised console then LOCKs.
#include <gtest/gtest.h>

#include "command_flood.hpp"
#include "mvip/ground/inbox.hpp"
#include "mvip/runtime/clock.hpp"
#include "security_test_support.hpp"
#include "system_test_support.hpp"

namespace mvip::security_test {
namespace {

using namespace std::chrono_literals;
using bus::Role;
using bus::Stack;
using integration::RunningSystem;

struct SystemCase {
  const char* name;
  std::uint32_t domain;
  const char* flight_stack;
  const char* console_stack;
};

msg::ModeCommand lock(std::uint64_t id) {
  msg::ModeCommand c;
  c.command_id = id;
  c.requested_mode = msg::Mode::kLocked;
  c.issuer = "it";  // the authorised client's issuer: only the identity tells them apart
  c.issued_ns = runtime::monotonic_ns();  // fresh: only the identity stops it
  return c;
}

// Writes LOCK a few times (ids from `first`) as the outsider would, and
// returns how many health readers its writer ever matched.
int try_lock(bus::Writer<msg::ModeCommand>& writer, std::uint64_t first) {
  int matched = 0;
  for (std::uint64_t i = 0; i < 5; ++i) {
    writer.write(lock(first + i));
    matched = std::max(matched, writer.matched_readers());
    std::this_thread::sleep_for(200ms);
  }
  return matched;
}

class Outsiders : public ::testing::TestWithParam<SystemCase> {};

TEST_P(Outsiders, CannotCommandAndTheConsoleStillCan) {
  const auto& c = GetParam();
  integration::FlightSystemSpec spec;
  spec.domain = c.domain;
  spec.default_stack = c.flight_stack;
  RunningSystem s(spec, c.console_stack);
  ASSERT_TRUE(integration::ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  auto acks = s.probe.participant().create_reader(bus::topics::kCommandAck);
  const Stack stack = bus::parse_stack(c.console_stack);

  // 1. No certificate at all.
  auto plain_config = secured_config(s.system.security_dir(), "outsider", stack, c.domain);
  plain_config.partitions.clear();
  plain_config.security = false;
  auto plain = bus::create_participant(plain_config);
  auto plain_writer = plain->create_writer(bus::topics::kModeCommand);
  // 2. A console identity from another CA (its own governance and permissions
  // let it write ModeCommand, but nobody on the bus trusts that CA).
  PkiFolder foreign("outsider-ca", pki::PkiSpec{{{"console", {Role::kGround}, {c.domain}}}, 30});
  auto foreign_config = secured_config(foreign.path(), "console", stack, c.domain);
  foreign_config.partitions.clear();
  auto foreign_console = bus::create_participant(foreign_config);
  auto foreign_writer = foreign_console->create_writer(bus::topics::kModeCommand);
  // 3. A valid identity of this system's CA without the grant: its own
  // access control refuses the writer.
  auto recorder_config = secured_config(s.system.security_dir(), "recorder", stack, c.domain);
  recorder_config.partitions.clear();
  auto recorder = bus::create_participant(recorder_config);
  EXPECT_THROW(recorder->create_writer(bus::topics::kModeCommand), bus::BusError);

  EXPECT_EQ(try_lock(*plain_writer, 900'001), 0) << "a participant without a certificate matched health";
  EXPECT_EQ(try_lock(*foreign_writer, 900'101), 0) << "a participant of another CA matched health";
  std::this_thread::sleep_for(1s);  // what arrived would have been acknowledged by now
  std::vector<msg::CommandAck> heard;
  acks->take_data(heard);
  for (const auto& a : heard) {
    const bool outsiders = a.command_id >= 900'000u && a.command_id < 901'000u;
    EXPECT_FALSE(outsiders) << "health acknowledged outsider command " << a.command_id;
  }
  ASSERT_TRUE(s.probe.mode_state());
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kIsolate) << s.system.logs();

  ASSERT_TRUE(s.completes(msg::Mode::kLocked)) << "the authorised console no longer commands";
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kLocked);
}

// Health's counters once they stop moving (its intake drains the flood at
// up to 256 commands per 10 ms step), bounded by `bound`.
msg::ModeState settled_counters(integration::PlatformProbe& probe, std::chrono::seconds bound) {
  const auto until = std::chrono::steady_clock::now() + bound;
  auto last = probe.mode_state().value_or(msg::ModeState{});
  int still = 0;
  while (std::chrono::steady_clock::now() < until && still < 3) {
    std::this_thread::sleep_for(1s);
    const auto now = probe.mode_state().value_or(msg::ModeState{});
    still = now.commands_received == last.commands_received ? still + 1 : 0;
    last = now;
  }
  return last;
}

constexpr std::uint64_t kFloodCommands = 100'000;

class Flood : public ::testing::TestWithParam<SystemCase> {};

TEST_P(Flood, LeavesTheModeAndTheConsolesCommandingIntact) {
  const auto& c = GetParam();
  integration::FlightSystemSpec spec;
  spec.domain = c.domain;
  spec.default_stack = c.flight_stack;
  RunningSystem s(spec, c.console_stack);
  std::optional<msg::ModeCommand> isolate;
  s.client.on_sent([&](const msg::ModeCommand& cmd) { isolate = cmd; });
  ASSERT_TRUE(integration::ready(s));
  ASSERT_TRUE(s.completes(msg::Mode::kLevitate));
  ASSERT_TRUE(s.completes(msg::Mode::kIsolate));
  ASSERT_TRUE(isolate.has_value());
  ground::Inbox<msg::CommandAck> acks(s.probe.participant(), bus::topics::kCommandAck);

  auto flooder_config = secured_config(s.system.security_dir(), "console", bus::parse_stack(c.console_stack), c.domain);
  flooder_config.partitions.clear();
  auto flooder = bus::create_participant(flooder_config);
  auto writer = flooder->create_writer(bus::topics::kModeCommand);
  ASSERT_TRUE(writer->wait_for_readers(1, 10s));
  // The writer sees health's reader a moment before that reader matches the
  // writer, and what is written in between is lost (docs/interop.md): a
  // command counted by health proves the path before the counters are read.
  // The replayed ISOLATE serves, a duplicate health drops.
  const auto heard = [&] { return s.probe.mode_state().value().commands_received; };
  const auto unmatched = heard();
  for (auto until = std::chrono::steady_clock::now() + 10s; heard() == unmatched && std::chrono::steady_clock::now() < until;) {
    writer->write(*isolate);
    std::this_thread::sleep_for(200ms);
  }
  ASSERT_GT(heard(), unmatched) << "health never counted a command of the flooder";
  const auto before = settled_counters(s.probe, 20s);  // no hello still on its way
  const auto sent = security_test::flood(*writer, kFloodCommands, &*isolate);
  const std::uint64_t flood_end_ns = runtime::monotonic_ns();
  std::printf("  flood: %llu written, %llu refused by the writer, %.1f s\n",
              static_cast<unsigned long long>(sent.written), static_cast<unsigned long long>(sent.refused),
              sent.seconds);
  ASSERT_GT(sent.written, kFloodCommands / 2) << "the flood did not get through";

  const auto after = settled_counters(s.probe, 120s);
  const auto delta = [&](std::uint64_t msg::ModeState::*f) { return after.*f - before.*f; };
  EXPECT_EQ(delta(&msg::ModeState::commands_received), sent.written) << s.system.logs();
  EXPECT_EQ(delta(&msg::ModeState::commands_accepted), 0u);
  EXPECT_EQ(delta(&msg::ModeState::commands_rejected) + delta(&msg::ModeState::commands_duplicate), sent.written);
  EXPECT_GT(delta(&msg::ModeState::commands_rate_limited), 0u);
  EXPECT_GT(delta(&msg::ModeState::commands_stale), 0u);
  EXPECT_GT(delta(&msg::ModeState::commands_duplicate), 0u);
  // The platform did not move, and ModeState is still heard after the flood.
  EXPECT_EQ(after.mode, msg::Mode::kIsolate) << s.system.logs();
  EXPECT_EQ(after.active_command_id, 0u);
  EXPECT_EQ(after.epoch, before.epoch) << "health restarted";
  EXPECT_GT(after.clock_ns, flood_end_ns) << "no ModeState heard since the flood";

  std::uint64_t junk_acks = 0, victim_rejections = 0, victim_accepts = 0;
  for (const auto& a : acks.drain()) {
    if (!a.info.valid_data) continue;
    if (a.data.command_id == isolate->command_id) {
      victim_rejections += a.data.stage == msg::AckStage::kRejected;
      victim_accepts += a.data.stage == msg::AckStage::kAccepted;
      continue;
    }
    if (!security_test::is_junk_id(a.data.command_id, kFloodCommands)) continue;
    ++junk_acks;
    EXPECT_EQ(a.data.stage, msg::AckStage::kRejected) << "junk command " << a.data.command_id;
    EXPECT_FALSE(a.data.reason.empty()) << "junk command " << a.data.command_id << " rejected without a reason";
  }
  EXPECT_GT(junk_acks, 0u) << "no ack of a junk command heard";
  // Replays of the ISOLATE command: dropped as duplicates (or, past the
  // freshness window, stale), never executed again.
  EXPECT_LE(victim_accepts, 1u) << "a replay of command " << isolate->command_id << " was accepted";
  std::printf("  %llu junk acks heard, %llu stale rejections of the replayed command\n",
              static_cast<unsigned long long>(junk_acks), static_cast<unsigned long long>(victim_rejections));

  ASSERT_TRUE(s.completes(msg::Mode::kLocked)) << "the authorised console no longer commands";
  EXPECT_EQ(s.probe.mode_state()->mode, msg::Mode::kLocked);
}

INSTANTIATE_TEST_SUITE_P(Systems, Flood,
                         ::testing::Values(SystemCase{"fast", 69, "fast", "fast"},
                                           SystemCase{"mixed_stack", 70, "cyclone", "fast"}),
                         [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(Systems, Outsiders,
                         ::testing::Values(SystemCase{"fast", 67, "fast", "fast"},
                                           SystemCase{"mixed_stack", 68, "cyclone", "fast"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvip::security_test
