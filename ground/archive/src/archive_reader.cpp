#include "mvip/archive/archive_reader.hpp"

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "mvip/archive/record.hpp"

namespace mvip::archive {

namespace {

std::uint32_t big_endian(const unsigned char* p, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

Database open_checked(const std::string& path) {
  check_archive_file(path);
  return Database(path, Database::Mode::kReadOnly);
}

}  // namespace

void check_archive_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ArchiveError("archive " + path + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw ArchiveError("archive " + path + ": not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  std::array<unsigned char, 100> header{};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ArchiveError("archive " + path + ": cannot be read");
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  if (std::memcmp(header.data(), "SQLite format 3", 16) != 0) {
    throw ArchiveError("archive " + path + ": not an SQLite database (no SQLite header), so not an MVIP archive");
  }
  if (size < header.size()) throw ArchiveError("archive " + path + ": truncated inside the SQLite header");
  std::uint64_t page_size = big_endian(&header[16], 2);
  if (page_size == 1) page_size = 65536;
  const std::uint64_t pages = big_endian(&header[28], 4);
  // With a WAL beside it the archive is the file and the WAL: a checkpoint
  // cut short (a full disk, a kill) leaves a header ahead of the file, and
  // SQLite reads the missing pages from the WAL.
  const auto wal_size = std::filesystem::file_size(path + "-wal", ec);
  const bool has_wal = !ec && wal_size > 0;
  if (page_size < 512 || size % page_size != 0 || (!has_wal && size < pages * page_size)) {
    throw ArchiveError("archive " + path + ": truncated: the SQLite header declares " + std::to_string(pages) +
                       " pages of " + std::to_string(page_size) + " bytes, the file holds " + std::to_string(size) +
                       " bytes");
  }
}

ArchiveReader::ArchiveReader(const std::string& path) : db_(open_checked(path)) {
  auto tables = db_.prepare("SELECT name FROM sqlite_master WHERE type='table' AND name IN ('meta','topics','samples')");
  int found = 0;
  try {
    while (tables.step()) ++found;
  } catch (const ArchiveError& e) {
    throw ArchiveError("archive " + path + ": corrupt SQLite database: " + e.what());
  }
  if (found != 3) {
    throw ArchiveError("archive " + path + ": an SQLite database but not an MVIP archive (no meta/topics/samples tables)");
  }
  for (auto s = db_.prepare("SELECT key, value FROM meta"); s.step();) meta_[s.text(0)] = s.text(1);
  const auto version = meta_.find("schema_version");
  if (version == meta_.end()) throw ArchiveError("archive " + path + ": not an MVIP archive (no schema_version in meta)");
  if (version->second != std::to_string(kSchemaVersion)) {
    throw ArchiveError("archive " + path + ": schema version " + version->second + " is not the version " +
                       std::to_string(kSchemaVersion) + " this tool reads");
  }
  auto s = db_.prepare(
      "SELECT t.id, t.name, t.type_name, t.idl_hash, t.qos_profile, t.stack,"
      " (SELECT COUNT(*) FROM samples WHERE topic_id = t.id) FROM topics t ORDER BY t.name");
  while (s.step()) topics_.push_back({s.int64(0), s.text(1), s.text(2), s.text(3), s.text(4), s.text(5), s.int64(6)});
}

const TopicRow* ArchiveReader::topic(std::string_view name) const {
  for (const auto& t : topics_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}
const TopicRow* ArchiveReader::topic(std::int64_t id) const {
  for (const auto& t : topics_) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

std::optional<std::int64_t> ArchiveReader::first_receive_ns() {
  auto s = db_.prepare("SELECT MIN(receive_ns) FROM samples");
  if (!s.step() || s.is_null(0)) return std::nullopt;
  return s.int64(0);
}

void ArchiveReader::for_each(const SampleFilter& filter, const std::function<bool(const StoredSample&)>& visit) {
  std::string sql = "SELECT id, topic_id, receive_ns, source_ns, seq, cdr FROM samples WHERE 1";
  if (!filter.topic_ids.empty()) {
    sql += " AND topic_id IN (";
    for (std::size_t i = 0; i < filter.topic_ids.size(); ++i) sql += (i ? "," : "") + std::to_string(filter.topic_ids[i]);
    sql += ")";
  }
  const auto first = (filter.from_s || filter.to_s) ? first_receive_ns() : std::nullopt;
  if (first && filter.from_s) sql += " AND receive_ns >= " + std::to_string(*first + static_cast<std::int64_t>(*filter.from_s * 1e9));
  if (first && filter.to_s) sql += " AND receive_ns <= " + std::to_string(*first + static_cast<std::int64_t>(*filter.to_s * 1e9));
  sql += filter.order == SampleFilter::Order::kByTopicThenSeq ? " ORDER BY topic_id, seq, id" : " ORDER BY receive_ns, id";
  auto s = db_.prepare(sql);
  while (s.step()) {
    if (!visit({s.int64(0), s.int64(1), s.int64(2), s.int64(3), s.int64(4), s.blob(5)})) return;
  }
}

std::string ArchiveReader::integrity_check() {
  auto s = db_.prepare("PRAGMA integrity_check");
  return s.step() ? s.text(0) : "no answer";
}

}  // namespace mvip::archive
