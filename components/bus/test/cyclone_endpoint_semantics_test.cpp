// Behaviour of Cyclone endpoints beyond plain delivery: bound violations,
// disposal, transient-local history for late joiners, listener callbacks,
// status counters, and two participants sharing one domain in a process.
#include <atomic>
#include <iostream>
#include <map>
#include <thread>

#include "bus_test_support.hpp"

namespace mvip::bus::bustest {
namespace {

template <class Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const BusError& e) {
    return e.what();
  }
  return "";
}

TEST(CycloneWriter, OverBoundStringThrowsNamingTheField) {
  auto p = create_participant(cyclone_config("cyclone_bounds"));
  auto writer = p->create_writer(topics::kCommandAck);
  msg::CommandAck ack;
  ack.reason.assign(msg::kReasonMax + 1, 'x');
  const std::string what = error_of([&] { writer->write(ack); });
  EXPECT_NE(what.find("CommandAck.reason"), std::string::npos) << what;
  ack.reason.assign(msg::kReasonMax, 'x');  // exactly at the bound is fine
  EXPECT_NO_THROW(writer->write(ack));
}

TEST(CycloneWriter, OverBoundSequenceThrowsNamingTheField) {
  auto p = create_participant(cyclone_config("cyclone_bounds"));
  auto writer = p->create_writer(topics::kCalibrationResult);
  msg::CalibrationResult c;
  c.residual_history.assign(msg::kResidualHistoryMax + 1, 0.5);
  const std::string what = error_of([&] { writer->write(c); });
  EXPECT_NE(what.find("CalibrationResult.residual_history"), std::string::npos) << what;
}

TEST(CycloneWriter, DisposeOfKeylessTypeThrows) {
  auto p = create_participant(cyclone_config("cyclone_dispose"));
  auto writer = p->create_writer(topics::kModeState);
  const std::string what = error_of([&] { writer->dispose(msg::ModeState{}); });
  EXPECT_NE(what.find("no key"), std::string::npos) << what;
}

TEST(CycloneReader, DisposedInstanceIsSeenAsDisposedWithItsKey) {
  auto p = create_participant(cyclone_config("cyclone_dispose"));
  auto reader = p->create_reader(topics::kHealthStatus);
  auto writer = p->create_writer(topics::kHealthStatus);
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));
  msg::HealthStatus h;
  h.component_name = "estimator";
  h.heartbeat = 7;
  writer->write(h);
  ASSERT_EQ(take_at_least(*reader, 1).size(), 1u);
  writer->dispose(h);
  const auto got = take_at_least(*reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].info.disposed);
  EXPECT_FALSE(got[0].info.valid_data);
  EXPECT_EQ(got[0].data.component_name, "estimator");
}

// command_status keeps the last 8 samples per instance: a late joiner gets
// every stage of every command, in order.
TEST(CycloneReader, LateJoinerGetsEveryStageOfEveryCommand) {
  auto p = create_participant(cyclone_config("cyclone_late_joiner"));
  auto writer = p->create_writer(topics::kCommandAck);
  for (std::uint64_t id = 1; id <= 3; ++id) {
    for (auto stage : {msg::AckStage::kAccepted, msg::AckStage::kExecuting, msg::AckStage::kCompleted}) {
      msg::CommandAck ack;
      ack.command_id = id;
      ack.ack_slot = msg::ack_slot_of(id);  // the key, as health sets it
      ack.stage = id == 2 && stage == msg::AckStage::kCompleted ? msg::AckStage::kFailed : stage;
      writer->write(ack);
    }
  }
  auto reader = p->create_reader(topics::kCommandAck);  // joins after all writes
  auto got = take_at_least(*reader, 9);
  std::this_thread::sleep_for(100ms);  // anything beyond the nine stages would show up here
  reader->take(got);
  ASSERT_EQ(got.size(), 9u);
  std::map<std::uint64_t, std::vector<msg::AckStage>> stages;
  for (const auto& s : got) stages[s.data.command_id].push_back(s.data.stage);
  using S = msg::AckStage;
  EXPECT_EQ(stages.at(1), (std::vector{S::kAccepted, S::kExecuting, S::kCompleted}));
  EXPECT_EQ(stages.at(2), (std::vector{S::kAccepted, S::kExecuting, S::kFailed}));
  EXPECT_EQ(stages.at(3), (std::vector{S::kAccepted, S::kExecuting, S::kCompleted}));
}

TEST(CycloneReader, OnDataAvailableCallbackFiresAndTakeWorksInside) {
  auto p = create_participant(cyclone_config("cyclone_listener"));
  auto reader = p->create_reader(topics::kModeCommand);
  auto writer = p->create_writer(topics::kModeCommand);
  std::atomic<int> taken{0};
  std::atomic<bool> on_writing_thread{false};
  const auto writing_thread = std::this_thread::get_id();
  reader->on_data_available([&] {
    on_writing_thread = std::this_thread::get_id() == writing_thread;
    std::vector<msg::ModeCommand> out;
    taken += static_cast<int>(reader->take_data(out));
  });
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));
  for (std::uint64_t id = 1; id <= 5; ++id) writer->write(msg::ModeCommand{id, msg::Mode::kLevitate, "test", 0, 1.0});
  EXPECT_TRUE(detail::poll_until([&] { return taken.load() == 5; }, 5000ms)) << taken.load();
  // Recorded for docs/interop.md: in-process delivery runs the listener inside dds_write().
  std::cout << "listener ran on the writing thread: " << (on_writing_thread ? "yes" : "no") << '\n';
}

TEST(CycloneReader, WaitTimesOutWithoutDataAndTakeReturnsNothing) {
  auto p = create_participant(cyclone_config("cyclone_wait"));
  auto reader = p->create_reader(topics::kEvent);
  EXPECT_FALSE(reader->wait(20ms));
  std::vector<Sample<msg::Event>> out;
  EXPECT_EQ(reader->take(out), 0u);
}

TEST(CycloneReader, TakeHonoursMaxAndKeepsTheRest) {
  auto p = create_participant(cyclone_config("cyclone_take_max"));
  auto reader = p->create_reader(topics::kEvent);  // keep-last 64
  auto writer = p->create_writer(topics::kEvent);
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));
  for (std::uint64_t i = 0; i < 50; ++i) writer->write(msg::Event{i, 0, msg::Severity::kInfo, "s", 0, "t"});
  ASSERT_TRUE(detail::poll_until([&] { return reader->wait(1ms); }, 5000ms));
  std::this_thread::sleep_for(50ms);
  std::vector<Sample<msg::Event>> out;
  EXPECT_EQ(reader->take(out, 40), 40u);  // more than one internal batch
  const auto rest = take_at_least(*reader, 10);
  ASSERT_EQ(rest.size(), 10u);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].data.seq, i);
  EXPECT_EQ(rest.back().data.seq, 49u);
}

TEST(CycloneReader, StatusCountsMatchedAndAliveWriters) {
  auto p = create_participant(cyclone_config("cyclone_status"));
  auto reader = p->create_reader(topics::kSensorFrame);
  EXPECT_EQ(reader->status().matched_writers, 0);
  auto writer = p->create_writer(topics::kSensorFrame);
  ASSERT_TRUE(reader->wait_for_writers(1, 5s));
  writer->write(msg::SensorFrame{});
  ASSERT_EQ(take_at_least(*reader, 1).size(), 1u);
  const ReaderStatus s = reader->status();
  EXPECT_EQ(s.matched_writers, 1);
  EXPECT_EQ(s.alive_writers, 1);
  EXPECT_EQ(s.samples_rejected, 0u);
  writer.reset();
  EXPECT_TRUE(detail::poll_until([&] { return reader->status().matched_writers == 0; }, 5000ms));
}

TEST(CycloneParticipant, TwoParticipantsOnOneDomainTalkToEachOther) {
  auto a = create_participant(cyclone_config("cyclone_a"));
  auto b = create_participant(cyclone_config("cyclone_b"));
  auto writer = a->create_writer(topics::kModeState);
  auto reader = b->create_reader(topics::kModeState);
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));
  writer->write(msg::ModeState{5, 6, msg::Mode::kIsolate, 0xff, 7});
  const auto got = take_at_least(*reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].data.active_command_id, 7u);
  a.reset();  // the domain stays up for b, and a new participant can join it again
  auto c = create_participant(cyclone_config("cyclone_c"));
  EXPECT_EQ(c->stack(), Stack::kCyclone);
}

TEST(CycloneParticipant, PartitionsSeparateEndpoints) {
  ParticipantConfig other = cyclone_config("cyclone_other_partition");
  other.partitions = {other.partitions.front() + "_other"};
  auto a = create_participant(cyclone_config("cyclone_partition"));
  auto b = create_participant(other);
  auto reader = b->create_reader(topics::kModeState);
  auto writer = a->create_writer(topics::kModeState);
  auto same = a->create_reader(topics::kModeState);
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));  // `same` only
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(writer->matched_readers(), 1);
  EXPECT_EQ(reader->status().matched_writers, 0);
}

}  // namespace
}  // namespace mvip::bus::bustest
