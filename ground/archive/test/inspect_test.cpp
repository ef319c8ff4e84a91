// verify, diff and export over archives written without DDS.
#include <nlohmann/json.hpp>
#include <sstream>

#include "archive_fixture.hpp"
#include "mvip/archive/inspect.hpp"

namespace mvip::archive::test {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  return all;
}

TEST(Verify, SoundArchiveHasNoProblemsAndCountsEverySample) {
  TempDir dir;
  const auto written = write_edge_archive(dir.file("a.mvip"));
  ArchiveReader reader(dir.file("a.mvip"));
  const auto report = verify(reader);
  EXPECT_TRUE(report.problems.empty()) << joined(report.problems);
  EXPECT_EQ(report.samples, written);
}

TEST(Verify, CorruptCdrIsAProblemNamingTopicAndField) {
  TempDir dir;
  {
    ArchiveWriter writer(dir.file("a.mvip"), {});
    auto r = record_of(writer.topic_id(bus::topics::kModeState.spec), 1, msg::ModeState{});
    r.cdr[20] = 9;  // mode: no such enumerator
    writer.append(r);
    writer.close(0);
  }
  ArchiveReader reader(dir.file("a.mvip"));
  const auto problems = joined(verify(reader).problems);
  EXPECT_NE(problems.find("mvip/mode_state"), std::string::npos) << problems;
  EXPECT_NE(problems.find("in field mode"), std::string::npos) << problems;
}

TEST(Diff, SameContentIsIdenticalTopicByTopic) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  write_edge_archive(dir.file("b.mvip"));
  ArchiveReader a(dir.file("a.mvip")), b(dir.file("b.mvip"));
  const auto report = diff(a, b);
  EXPECT_TRUE(report.identical()) << joined(report.differences);
  EXPECT_EQ(report.identical_topics.size(), bus::topics::kAll.size());
}

TEST(Diff, NamesTheFirstDifferingFieldOfTheFirstDifferingSample) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  write_edge_archive(dir.file("b.mvip"), [](std::string_view topic, std::int64_t index, auto& sample) {
    if constexpr (requires { sample.reason; }) {
      if (topic == "mvip/command_ack" && index == 5) sample.reason = "changed";
    }
  });
  ArchiveReader a(dir.file("a.mvip")), b(dir.file("b.mvip"));
  const auto report = diff(a, b);
  ASSERT_EQ(report.differences.size(), 1u) << joined(report.differences);
  EXPECT_NE(report.differences[0].find("mvip/command_ack: sample #6"), std::string::npos) << report.differences[0];
  EXPECT_NE(report.differences[0].find("field CommandAck.reason"), std::string::npos) << report.differences[0];
  EXPECT_NE(report.differences[0].find("B \"changed\""), std::string::npos) << report.differences[0];
}

TEST(Diff, NanPayloadDifferenceIsFoundThoughNanEqualsNothing) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  write_edge_archive(dir.file("b.mvip"), [](std::string_view topic, std::int64_t index, auto& sample) {
    if constexpr (requires { sample.power_w; }) {
      if (topic == "mvip/platform_telemetry" && index == 0) sample.power_w = std::bit_cast<double>(0x7ff8000000000124ULL);
    }
  });
  ArchiveReader a(dir.file("a.mvip")), b(dir.file("b.mvip"));
  const auto report = diff(a, b);
  ASSERT_EQ(report.differences.size(), 1u) << joined(report.differences);
  EXPECT_NE(report.differences[0].find("PlatformTelemetry.power_w"), std::string::npos) << report.differences[0];
}

TEST(Diff, MissingSamplesAreCounted) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  {
    ArchiveWriter writer(dir.file("b.mvip"), {});
    writer.append(record_of(writer.topic_id(bus::topics::kEvent.spec), 1, interop::script_for<msg::Event>(interop::Case::kValues)[0].sample));
    writer.close(0);
  }
  ArchiveReader a(dir.file("a.mvip")), b(dir.file("b.mvip"));
  const auto all = joined(diff(a, b).differences);
  EXPECT_NE(all.find("mvip/event: 16 samples in A, 1 in B"), std::string::npos) << all;
  EXPECT_NE(all.find("mvip/sensor_frame: 16 samples in A, 0 in B"), std::string::npos) << all;
}

TEST(Export, CsvHasOneColumnPerFieldElementAndOneRowPerSample) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  ArchiveReader reader(dir.file("a.mvip"));
  std::ostringstream out;
  export_topic(reader, "mvip/platform_telemetry", ExportFormat::kCsv, out);
  std::istringstream lines(out.str());
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("sample_seq,receive_ns,source_ns,seq,stamp_ns,mode,pose[0],", 0), 0u) << header;
  EXPECT_NE(header.find(",loop.latency_max_us"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, interop::kValueSamples);
}

TEST(Export, JsonIsAnArrayOfSamplesWithNamedFields) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  ArchiveReader reader(dir.file("a.mvip"));
  std::ostringstream out;
  export_topic(reader, "health_status", ExportFormat::kJson, out);
  const auto j = nlohmann::json::parse(out.str());
  ASSERT_EQ(j.size(), static_cast<std::size_t>(interop::kValueSamples));
  EXPECT_EQ(j[0]["seq"], 1);
  EXPECT_TRUE(j[0]["data"]["loop"].contains("cycles"));
  EXPECT_TRUE(j[0]["data"]["fault_codes"].is_array());
  EXPECT_THROW(parse_export_format("xml"), ArchiveError);
  EXPECT_THROW(export_topic(reader, "mvip/nope", ExportFormat::kCsv, out), ArchiveError);
}

}  // namespace
}  // namespace mvip::archive::test
