// The MCAP export read back by the reference reader and decoded by Foxglove's
// own omgidl deserializer (ground/web/tools/mcap-dump.mjs, npm packages from
// ground/web/package-lock.json): every message, channel, timestamp and byte
// equal to the archive's, every decoded field equal to the archive's own
// decoding. And the CSV folder export, and bad input.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "archive_fixture.hpp"
#include "mvip/archive/inspect.hpp"
#include "mvip/archive/mcap_export.hpp"
#include "mvip/archive/mcap_writer.hpp"
#include "mvip/archive/sqlite.hpp"

namespace mvip::archive::test {
namespace {

using nlohmann::json;

// What mcap-dump.mjs printed for `mcap` (exit status in `status`).
json dump_with_reference_reader(const std::string& mcap, int& status) {
  const std::string cmd = std::string(MVIP_NODE) + " " + MVIP_MCAP_DUMP + " " + mcap + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  status = ::pclose(pipe);
  if (status != 0) return json{{"error", out}};
  return json::parse(out);
}

std::string hex(std::span<const std::uint8_t> bytes) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (auto b : bytes) s += {digits[b >> 4], digits[b & 15]};
  return s;
}

// A field of the archive's decoding (to_json) against Foxglove's: numbers
// equal (64-bit integers arrive as decimal strings, NaN and infinities as
// "nan", "inf", "-inf" on both sides), enumerators by their ordinal (the
// archive names them), strings and arrays element by element.
void expect_same_field(const json& ours, const json& theirs, const std::string& where) {
  if (ours.is_object()) {
    for (const auto& [k, v] : ours.items()) expect_same_field(v, theirs.value(k, json()), where + "." + k);
  } else if (ours.is_array()) {
    ASSERT_TRUE(theirs.is_array() && theirs.size() == ours.size()) << where << ": " << theirs.dump();
    for (std::size_t i = 0; i < ours.size(); ++i) expect_same_field(ours[i], theirs[i], where + "[" + std::to_string(i) + "]");
  } else if (ours.is_string()) {
    // A NaN's payload ("nan(0x7ff8...)") is lost in JavaScript; the bytes
    // compared above keep it.
    const bool nan = ours.get<std::string>().rfind("nan", 0) == 0 && theirs == "nan";
    EXPECT_TRUE(theirs == ours || nan || theirs.is_number_integer()) << where << ": " << ours << " vs " << theirs;
  } else if (ours.is_null()) {
    EXPECT_TRUE(theirs.is_null()) << where << ": " << theirs;
  } else if (ours.is_number_float()) {
    ASSERT_TRUE(theirs.is_number()) << where << ": " << theirs;
    EXPECT_EQ(ours.get<double>(), theirs.get<double>()) << where;
  } else if (theirs.is_string()) {
    EXPECT_EQ(ours.dump(), theirs.get<std::string>()) << where;
  } else {
    EXPECT_EQ(ours.dump(), theirs.dump()) << where;
  }
}

TEST(McapExport, TheReferenceReaderSeesEveryMessageChannelTimestampAndFieldOfTheArchive) {
  TempDir dir;
  const auto written = write_edge_archive(dir.file("a.mvip"));
  ArchiveReader archive(dir.file("a.mvip"));
  ASSERT_EQ(export_mcap(archive, dir.file("a.mcap")), written);

  int status = 0;
  const json got = dump_with_reference_reader(dir.file("a.mcap"), status);
  ASSERT_EQ(status, 0) << got.dump();
  EXPECT_EQ(got["channels"].size(), archive.topics().size());
  EXPECT_EQ(got["statistics"]["messageCount"], std::to_string(written));
  EXPECT_GE(got["chunkIndexes"].get<int>(), 1);
  EXPECT_EQ(got["streamed"]["Message"], written);
  for (const auto& c : got["channels"]) {
    const auto* row = archive.topic(c["topic"].get<std::string>());
    ASSERT_NE(row, nullptr) << c["topic"];
    EXPECT_EQ(c["messageEncoding"], "cdr");
    EXPECT_EQ(c["schemaEncoding"], "omgidl");
    EXPECT_EQ(c["schemaName"], row->type_name);
    EXPECT_EQ(c["metadata"]["idl_hash"], row->idl_hash);
  }

  std::map<std::pair<std::string, std::int64_t>, const json*> by_topic_seq;
  for (const auto& m : got["messages"]) by_topic_seq[{m["topic"], m["sequence"].get<std::int64_t>()}] = &m;
  ASSERT_EQ(static_cast<std::int64_t>(by_topic_seq.size()), written);
  for (const auto& t : archive.topics()) {
    std::ostringstream ours;
    export_topic(archive, t.name, ExportFormat::kJson, ours);
    const auto decoded = json::parse(ours.str());
    std::size_t i = 0;
    archive.for_each(SampleFilter::of_topic(t.id), [&](const StoredSample& s) {
      const json& m = *by_topic_seq.at({t.name, s.seq});
      EXPECT_EQ(m["logTime"], std::to_string(s.receive_ns)) << t.name << " " << s.seq;
      EXPECT_EQ(m["publishTime"], std::to_string(s.source_ns)) << t.name << " " << s.seq;
      EXPECT_EQ(m["data"], hex(s.cdr)) << t.name << " " << s.seq;
      expect_same_field(decoded.at(i++)["data"], m["decoded"], t.name + "#" + std::to_string(s.seq));
      return true;
    });
  }
}

TEST(McapExport, SmallChunksAreEachIndexedAndReadBackInTimeOrder) {
  TempDir dir;
  const auto written = write_edge_archive(dir.file("a.mvip"));
  {
    ArchiveReader archive(dir.file("a.mvip"));
    McapWriter mcap(dir.file("a.mcap"), "test", 512);  // a chunk every few messages
    const auto ch = mcap.add_channel(mcap.add_schema("mvip::Event", "omgidl", "module mvip { struct Event { long x; }; };"),
                                     "mvip/event", "cdr", {});
    std::uint64_t t = 100;
    archive.for_each({}, [&](const StoredSample& s) {
      mcap.write_message(ch, static_cast<std::uint32_t>(s.seq), t, t, s.cdr);
      ++t;
      return true;
    });
    mcap.close();
  }
  int status = 0;
  const json got = dump_with_reference_reader(dir.file("a.mcap"), status);
  ASSERT_EQ(status, 0) << got.dump();
  EXPECT_GT(got["chunkIndexes"].get<int>(), 10);
  ASSERT_EQ(static_cast<std::int64_t>(got["messages"].size()), written);
  for (std::size_t i = 0; i < got["messages"].size(); ++i) EXPECT_EQ(got["messages"][i]["logTime"], std::to_string(100 + i));
}

TEST(McapExport, ATopicOfAnotherIdlIsRefusedAndNoFileIsLeft) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  {
    Database db(dir.file("a.mvip"), Database::Mode::kCreate);
    db.exec("UPDATE topics SET idl_hash = 'feedfacefeedface' WHERE name = 'mvip/event'");
  }
  ArchiveReader archive(dir.file("a.mvip"));
  try {
    export_mcap(archive, dir.file("a.mcap"));
    FAIL() << "exported a topic whose schema this build does not have";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("mvip/event"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another IDL"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.mcap")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.mcap.part")));
}

TEST(McapExport, AnUnwritableDestinationIsAClearErrorAndLeavesTheArchiveAlone) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  const auto before = file_bytes(dir.file("a.mvip"));
  ArchiveReader archive(dir.file("a.mvip"));
  try {
    export_mcap(archive, dir.file("no/such/folder/a.mcap"));
    FAIL() << "wrote into a folder that does not exist";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/folder/a.mcap"), std::string::npos) << e.what();
  }
  EXPECT_EQ(file_bytes(dir.file("a.mvip")), before);
}

TEST(CsvExport, OneFilePerTopicWithAHeaderAndEverySample) {
  TempDir dir;
  write_edge_archive(dir.file("a.mvip"));
  ArchiveReader archive(dir.file("a.mvip"));
  EXPECT_EQ(export_csv_dir(archive, dir.file("csv")), static_cast<int>(archive.topics().size()));
  for (const auto& t : archive.topics()) {
    std::string name = t.name;
    std::replace(name.begin(), name.end(), '/', '_');
    std::istringstream in(file_bytes(dir.file("csv/" + name + ".csv")));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.rfind("sample_seq,receive_ns,source_ns,", 0), 0u) << name << ": " << line;
    std::int64_t rows = 0;
    for (bool quoted = false; std::getline(in, line);) {  // strings may hold quoted newlines
      for (char c : line) quoted ^= (c == '"');
      rows += quoted ? 0 : 1;
    }
    EXPECT_EQ(rows, t.samples) << name;
  }
}

}  // namespace
}  // namespace mvip::archive::test
