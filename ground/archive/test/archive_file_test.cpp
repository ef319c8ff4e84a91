// Writing and reopening archives, and refusing files that are not archives
// without changing them.
#include <sqlite3.h>

#include <fstream>

#include "archive_fixture.hpp"
#include "mvip/archive/archive_reader.hpp"

namespace mvip::archive::test {
namespace {

std::string open_error(const std::string& path) {
  try {
    ArchiveReader reader(path);
  } catch (const ArchiveError& e) {
    return e.what();
  }
  return "opened";
}

TEST(ArchiveFile, WrittenArchiveReopensWithMetaTopicsAndEverySample) {
  TempDir dir;
  const auto path = dir.file("a.mvip");
  const auto written = write_edge_archive(path);
  ArchiveReader reader(path);
  EXPECT_EQ(reader.meta().at("schema_version"), "1");
  EXPECT_EQ(reader.meta().at("closed_cleanly"), "true");
  EXPECT_EQ(reader.meta().at("stack"), "fast");
  ASSERT_EQ(reader.topics().size(), bus::topics::kAll.size());
  std::int64_t total = 0;
  for (const auto& t : reader.topics()) {
    total += t.samples;
    EXPECT_EQ(t.idl_hash, idl_hash_of(t.type_name)) << t.name;
    EXPECT_EQ(t.idl_hash.size(), 64u) << t.name;
  }
  EXPECT_EQ(total, written);
  // The closed archive is one file: the WAL was folded back in.
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
}

TEST(ArchiveFile, DecodedColumnsAreQueryableWithPlainSql) {
  TempDir dir;
  const auto path = dir.file("a.mvip");
  write_edge_archive(path);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT COUNT(*) FROM samples JOIN topics ON topics.id = topic_id "
                               "WHERE topics.name = 'mvip/command_ack' AND stage IS NOT NULL AND command_id IS NOT NULL",
                               -1, &s, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(s, 0), interop::kValueSamples);
  sqlite3_finalize(s);
  sqlite3_close(db);
}

TEST(ArchiveFile, ExistingOutputIsNeverOverwritten) {
  TempDir dir;
  const auto path = dir.file("a.mvip");
  write_edge_archive(path);
  const auto before = file_bytes(path);
  EXPECT_THROW(ArchiveWriter(path, {}), ArchiveError);
  EXPECT_EQ(file_bytes(path), before);
}

struct BadFile {
  const char* name;
  const char* expected_phrase;
};

class BadArchiveFile : public ::testing::TestWithParam<BadFile> {};

void make_bad_file(const std::string& kind, const std::string& path, const std::string& good) {
  if (kind == "missing") return;
  if (kind == "empty") std::ofstream(path, std::ios::binary);
  if (kind == "random") {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 8192; ++i) out.put(static_cast<char>((i * 7919 + 13) % 251));
  }
  if (kind == "truncated") {
    const auto bytes = file_bytes(good);
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2 + 100));
  }
  if (kind == "foreign") {
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE songs (title TEXT); INSERT INTO songs VALUES ('x');", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
}

TEST_P(BadArchiveFile, IsRefusedNamingFileAndProblemAndLeftUnchanged) {
  TempDir dir;
  const auto good = dir.file("good.mvip");
  write_edge_archive(good);
  const auto path = dir.file(std::string(GetParam().name) + ".mvip");
  make_bad_file(GetParam().name, path, good);
  const bool existed = std::filesystem::exists(path);
  const auto before = existed ? file_bytes(path) : "";
  const auto error = open_error(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find(GetParam().expected_phrase), std::string::npos) << error;
  EXPECT_EQ(std::filesystem::exists(path), existed);
  if (existed) {
    EXPECT_EQ(file_bytes(path), before);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, BadArchiveFile,
                         ::testing::Values(BadFile{"missing", "no such file"}, BadFile{"empty", "not an SQLite database"},
                                           BadFile{"random", "not an SQLite database"},
                                           BadFile{"truncated", "truncated"},
                                           BadFile{"foreign", "not an MVIP archive"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ArchiveFile, InterruptedWriterLeavesEveryCommittedSampleReadable) {
  TempDir dir;
  const auto path = dir.file("a.mvip");
  // Not closed: as after kill -9 the WAL still holds the commits.
  const auto written = write_edge_archive(path, [](std::string_view, std::int64_t, auto&) {}, false);
  ArchiveReader reader(path);
  EXPECT_EQ(reader.meta().at("closed_cleanly"), "false");
  std::int64_t total = 0;
  for (const auto& t : reader.topics()) total += t.samples;
  EXPECT_EQ(total, written);
}

}  // namespace
}  // namespace mvip::archive::test
