// Instance behaviour and bound checks of the Fast DDS backend: what
// components rely on besides plain delivery.
#include <map>

#include "bus_test_support.hpp"
#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::bus {
namespace {

using namespace bustest;

msg::HealthStatus health(const std::string& component, std::uint64_t heartbeat) {
  msg::HealthStatus h;
  h.component_name = component;
  h.heartbeat = heartbeat;
  h.state = msg::ComponentState::kNominal;
  return h;
}

std::string write_error(Writer<msg::HealthStatus>& writer, const msg::HealthStatus& sample) {
  try {
    writer.write(sample);
  } catch (const BusError& e) {
    return e.what();
  }
  return "";
}

TEST(FastWriter, StringOverItsBoundThrowsNamingTheFieldAndWriterStaysUsable) {
  auto p = create_participant(fast_config("bounds"));
  auto reader = p->create_reader(topics::kHealthStatus);
  auto writer = p->create_writer(topics::kHealthStatus);
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));

  auto too_long_name = health(std::string(msg::kComponentNameMax + 1, 'n'), 1);
  EXPECT_NE(write_error(*writer, too_long_name).find("HealthStatus.component_name"), std::string::npos);
  EXPECT_THROW(writer->write(too_long_name), wire::UnrepresentableSample);
  auto too_long_detail = health("control", 2);
  too_long_detail.detail.assign(msg::kDetailMax + 1, 'x');
  EXPECT_NE(write_error(*writer, too_long_detail).find("HealthStatus.detail"), std::string::npos);
  auto too_many_codes = health("control", 3);
  too_many_codes.fault_codes.assign(msg::kFaultCodesMax + 1, 9u);
  EXPECT_NE(write_error(*writer, too_many_codes).find("HealthStatus.fault_codes"), std::string::npos);

  // Nothing of the refused samples went out; the next good one does.
  writer->write(health("control", 4));
  const auto got = take_at_least(*reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].data.heartbeat, 4u);
}

TEST(FastWriter, CommandIssuerOverBoundIsRefused) {
  auto p = create_participant(fast_config("bounds_cmd"));
  auto writer = p->create_writer(topics::kModeCommand);
  msg::ModeCommand c;
  c.issuer.assign(msg::kIssuerMax + 1, 'g');
  try {
    writer->write(c);
    FAIL() << "write() accepted an issuer over its bound";
  } catch (const BusError& e) {
    EXPECT_NE(std::string(e.what()).find("ModeCommand.issuer"), std::string::npos) << e.what();
  }
}

TEST(FastWriter, DisposedKeyedInstanceReachesReaderAsDisposed) {
  auto pub = create_participant(fast_config("dispose_pub"));
  auto sub = create_participant(fast_config("dispose_sub"));
  auto reader = sub->create_reader(topics::kHealthStatus);
  auto writer = pub->create_writer(topics::kHealthStatus);
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
  writer->write(health("estimator", 1));
  writer->write(health("control", 1));
  ASSERT_EQ(take_at_least(*reader, 2).size(), 2u);

  writer->dispose(health("control", 0));
  const auto got = take_at_least(*reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].info.valid_data);
  EXPECT_TRUE(got[0].info.disposed);
  EXPECT_EQ(got[0].data.component_name, "control");  // the key, not the other instance
}

TEST(FastWriter, DisposeOfKeylessTypeThrows) {
  auto p = create_participant(fast_config("dispose_keyless"));
  auto writer = p->create_writer(topics::kModeState);
  EXPECT_THROW(writer->dispose(msg::ModeState{}), BusError);
}

msg::CommandAck ack(std::uint64_t id, msg::AckStage stage) {
  msg::CommandAck a;
  a.command_id = id;
  a.ack_slot = msg::ack_slot_of(id);  // the key, as health sets it
  a.stage = stage;
  a.issuer = "ground";
  return a;
}

// command_status keeps the last 8 samples per instance (an ack slot): a late
// joiner gets every stage of every recent command (a command has at most four).
TEST(FastReader, TransientLocalLateJoinerGetsEveryStageOfEachCommand) {
  auto health_side = create_participant(fast_config("acks_pub"));
  auto writer = health_side->create_writer(topics::kCommandAck);
  writer->write(ack(1, msg::AckStage::kAccepted));
  writer->write(ack(1, msg::AckStage::kExecuting));
  writer->write(ack(1, msg::AckStage::kCompleted));
  writer->write(ack(2, msg::AckStage::kAccepted));
  writer->write(ack(2, msg::AckStage::kRejected));
  // More commands than Fast DDS's default instance limit (10).
  for (std::uint64_t id = 3; id <= 14; ++id) writer->write(ack(id, msg::AckStage::kExecuting));

  auto console = create_participant(fast_config("acks_late_console"));
  auto reader = console->create_reader(topics::kCommandAck);
  const auto got = take_at_least(*reader, 17);
  std::map<std::uint64_t, std::vector<msg::AckStage>> stages;
  for (const auto& s : got) stages[s.data.command_id].push_back(s.data.stage);
  ASSERT_EQ(stages.size(), 14u);
  EXPECT_EQ(stages[1], (std::vector{msg::AckStage::kAccepted, msg::AckStage::kExecuting, msg::AckStage::kCompleted}));
  EXPECT_EQ(stages[2], (std::vector{msg::AckStage::kAccepted, msg::AckStage::kRejected}));
  EXPECT_EQ(stages[14], std::vector{msg::AckStage::kExecuting});
  EXPECT_EQ(got.size(), 17u);
}

TEST(FastReader, CallbackRunsWhenDataArrives) {
  auto p = create_participant(fast_config("callback"));
  auto reader = p->create_reader(topics::kEvent);
  std::atomic<int> calls{0};
  reader->on_data_available([&] { calls.fetch_add(1); });
  auto writer = p->create_writer(topics::kEvent);
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
  writer->write(msg::Event{1, 2, msg::Severity::kWarning, "test", 3, "hello"});
  EXPECT_TRUE(detail::poll_until([&] { return calls.load() > 0; }, 5000ms));
  std::vector<msg::Event> events;
  EXPECT_EQ(reader->take_data(events), 1u);
  EXPECT_EQ(reader->status().samples_rejected, 0u);
}

}  // namespace
}  // namespace mvip::bus
