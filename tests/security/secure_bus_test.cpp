// DDS Security on the wire, in one process: the console's ModeCommand
// reaches health (and its ack comes back) when both hold identities of one
// CA; a role without the grant cannot even create the writer; a participant
// without security never matches a secured one. Fast-Fast and both mixed
// pairs; Cyclone DDS 0.10 takes one identity per domain and process, so the
// Cyclone-Cyclone pair is the flight system of the outsider test (separate
// processes), and here the clear refusal of a second identity.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mvip/bus/security.hpp"
#include "security_test_support.hpp"

namespace mvip::security_test {
namespace {

using namespace std::chrono_literals;
using bus::Role;
using bus::Stack;

constexpr std::uint32_t kFirstDomain = 61;

pki::PkiSpec spec() {
  std::vector<std::uint32_t> domains;
  for (std::uint32_t d = kFirstDomain; d < kFirstDomain + 8; ++d) domains.push_back(d);
  return {{{"console", {Role::kGround}, domains},
           {"health", {Role::kHealth}, domains},
           {"recorder", {Role::kRecorder}, domains}},
          30};
}

const PkiFolder& folder() {
  static const PkiFolder f("secure-bus", spec());
  return f;
}

struct Pair {
  Stack console;
  Stack health;
  std::uint32_t domain;
};

class SecureBus : public ::testing::TestWithParam<Pair> {};

TEST_P(SecureBus, CommandAndAckCrossWithIdentitiesOfOneCa) {
  const auto p = GetParam();
  auto console = bus::create_participant(secured_config(folder().path(), "console", p.console, p.domain));
  auto health = bus::create_participant(secured_config(folder().path(), "health", p.health, p.domain));
  auto commands = health->create_reader(bus::topics::kModeCommand);
  auto acks_out = health->create_writer(bus::topics::kCommandAck);
  auto writer = console->create_writer(bus::topics::kModeCommand);
  auto acks_in = console->create_reader(bus::topics::kCommandAck);
  // Both ends of both topics: a writer sees the reader before the reader has
  // the writer's keys and match (Fast DDS writer, Cyclone reader above all),
  // and a volatile sample written in between is lost for good.
  ASSERT_TRUE(writer->wait_for_readers(1, 15s)) << "the secure handshake did not complete";
  ASSERT_TRUE(commands->wait_for_writers(1, 15s)) << "health never matched the console's writer";
  ASSERT_TRUE(acks_out->wait_for_readers(1, 15s));
  ASSERT_TRUE(acks_in->wait_for_writers(1, 15s)) << "the console never matched health's ack writer";
  msg::ModeCommand cmd;
  cmd.command_id = 7;
  cmd.requested_mode = msg::Mode::kIsolate;
  cmd.issuer = "console";
  writer->write(cmd);
  std::vector<msg::ModeCommand> got;
  for (auto until = std::chrono::steady_clock::now() + 5s; got.empty() && std::chrono::steady_clock::now() < until;) {
    if (commands->wait(100ms)) commands->take_data(got);
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got.front(), cmd);
  msg::CommandAck ack;
  ack.command_id = 7;
  acks_out->write(ack);
  std::vector<msg::CommandAck> acks;
  for (auto until = std::chrono::steady_clock::now() + 5s; acks.empty() && std::chrono::steady_clock::now() < until;) {
    if (acks_in->wait(100ms)) acks_in->take_data(acks);
  }
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks.front().command_id, 7u);
}

TEST_P(SecureBus, ARoleWithoutTheGrantCannotCreateTheWriter) {
  const auto p = GetParam();
  auto recorder = bus::create_participant(secured_config(folder().path(), "recorder", p.console, p.domain));
  EXPECT_THROW(recorder->create_writer(bus::topics::kModeCommand), bus::BusError);
  EXPECT_NO_THROW(recorder->create_reader(bus::topics::kModeCommand)) << "the recorder reads everything";
}

TEST_P(SecureBus, AnUnsecuredParticipantNeverMatches) {
  const auto p = GetParam();
  auto health = bus::create_participant(secured_config(folder().path(), "health", p.health, p.domain));
  auto commands = health->create_reader(bus::topics::kModeCommand);
  auto plain_config = secured_config(folder().path(), "console", p.console, p.domain);
  plain_config.security = false;
  auto plain = bus::create_participant(plain_config);
  auto writer = plain->create_writer(bus::topics::kModeCommand);
  // Discovery of a secured participant needs authentication: the plain one
  // must not see the reader within the time a secure pair matches in.
  EXPECT_FALSE(writer->wait_for_readers(1, 4s));
  msg::ModeCommand cmd;
  cmd.command_id = 8;
  writer->write(cmd);
  std::this_thread::sleep_for(500ms);
  std::vector<msg::ModeCommand> got;
  commands->take_data(got);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(commands->status().matched_writers, 0);
}

TEST(SecureBusCyclone, ASecondIdentityInOneProcessAndDomainIsRefusedClearly) {
  const std::uint32_t domain = kFirstDomain + 1;
  auto health = bus::create_participant(secured_config(folder().path(), "health", Stack::kCyclone, domain));
  try {
    bus::create_participant(secured_config(folder().path(), "console", Stack::kCyclone, domain));
    ADD_FAILURE() << "a second identity joined the Cyclone domain of this process";
  } catch (const bus::SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a process of its own"), std::string::npos) << e.what();
  }
  auto plain_config = secured_config(folder().path(), "console", Stack::kCyclone, domain);
  plain_config.security = false;
  EXPECT_THROW(bus::create_participant(plain_config), bus::SecurityError);
  // The same identity again is fine (e.g. a tool's second participant).
  EXPECT_NO_THROW(bus::create_participant(secured_config(folder().path(), "health", Stack::kCyclone, domain)));
}

INSTANTIATE_TEST_SUITE_P(
    StackPairs, SecureBus,
    ::testing::Values(Pair{Stack::kFastDds, Stack::kFastDds, kFirstDomain},
                      Pair{Stack::kFastDds, Stack::kCyclone, kFirstDomain + 2},  // mixed-stack.yaml: ground Fast, flight Cyclone
                      Pair{Stack::kCyclone, Stack::kFastDds, kFirstDomain + 3}),
    [](const auto& info) {
      return std::string("console_") + bus::to_string(info.param.console) + "_health_" + bus::to_string(info.param.health);
    });

}  // namespace
}  // namespace mvip::security_test
