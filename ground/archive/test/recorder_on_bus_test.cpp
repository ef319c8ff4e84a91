// The Recorder on a real (confined, loopback) bus inside the test process:
// what a writer sends ends up in the archive, counted, decodable, closed.
#include <atomic>

#include "archive_fixture.hpp"
#include "mvip/archive/archive_reader.hpp"
#include "mvip/archive/inspect.hpp"
#include "mvip/archive/recorder.hpp"
#include "mvip/runtime/test_participant.hpp"

namespace mvip::archive::test {
namespace {

class RecorderOnBus : public ::testing::TestWithParam<const char*> {};

TEST_P(RecorderOnBus, RecordsEveryCommandWithItsDecodedColumnsAndClosesCleanly) {
  TempDir dir;
  const auto path = dir.file("r.mvip");
  auto participant = runtime::make_test_participant("recorder_test", 17, GetParam());
  std::atomic<std::uint64_t> committed{0};
  {
    ArchiveWriter writer(path, {"test", GetParam(), 17});
    RecorderOptions options;
    options.on_commit = [&](std::uint64_t n) { committed = n; };
    Recorder recorder(*participant, select_topics("mode_command,event"), writer, options);
    auto commands = participant->create_writer(bus::topics::kModeCommand);
    ASSERT_TRUE(commands->wait_for_readers(1, std::chrono::seconds(5)));
    for (std::uint64_t id = 1; id <= 50; ++id) {
      msg::ModeCommand c;
      c.command_id = id;
      c.requested_mode = msg::Mode::kIsolate;
      c.issuer = "test";
      commands->write(c);
    }
    ASSERT_TRUE(bus::detail::poll_until([&] { return committed >= 50; }, std::chrono::seconds(5)));
    const auto stats = recorder.stop();
    EXPECT_EQ(stats.recorded, 50u);
    EXPECT_EQ(stats.dropped(), 0u);
  }
  ArchiveReader reader(path);
  EXPECT_EQ(reader.meta().at("closed_cleanly"), "true");
  ASSERT_NE(reader.topic("mvip/mode_command"), nullptr);
  EXPECT_EQ(reader.topic("mvip/mode_command")->samples, 50);
  EXPECT_EQ(reader.topic("mvip/event")->samples, 0);  // subscribed, silent: listed with no samples
  const auto report = verify(reader);
  EXPECT_TRUE(report.problems.empty());
  std::int64_t expected_seq = 0;
  reader.for_each(SampleFilter::of_topic(reader.topic("mvip/mode_command")->id), [&](const StoredSample& s) {
    EXPECT_EQ(s.seq, ++expected_seq);
    EXPECT_EQ(bus::cdr::deserialize<msg::ModeCommand>(s.cdr).command_id, static_cast<std::uint64_t>(s.seq));
    return true;
  });
  EXPECT_EQ(expected_seq, 50);
}

INSTANTIATE_TEST_SUITE_P(Stacks, RecorderOnBus, ::testing::Values("fast", "cyclone"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace mvip::archive::test
