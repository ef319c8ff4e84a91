// Item 7 of issue 14: while the platform ISOLATEs, three outsiders try LOCK
// (a participant with no certificate, one with a certificate of another CA,
// one with a valid identity that has no grant to write ModeCommand). None is
// executed: health acknowledges none of their commands and the platform
// stays in ISOLATE; the authorised console still commands. On the Fast DDS
// system and on the mixed one (flight on Cyclone, console on Fast DDS, as
// deployment/mixed-stack.yaml).
#include <gtest/gtest.h>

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
  c.issued_ns = 0;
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

INSTANTIATE_TEST_SUITE_P(Systems, Outsiders,
                         ::testing::Values(SystemCase{"fast", 67, "fast", "fast"},
                                           SystemCase{"mixed_stack", 68, "cyclone", "fast"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvip::security_test
