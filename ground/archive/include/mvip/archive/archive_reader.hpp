// Opens an archive read-only after checking that the file is one: a missing
// file, a file that is not SQLite, a truncated SQLite file, an SQLite
// database of another application and an archive of a newer schema each give
// an ArchiveError naming the file and the problem. Nothing is ever written.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mvip/archive/sqlite.hpp"

namespace mvip::archive {

struct TopicRow {
  std::int64_t id = 0;
  std::string name, type_name, idl_hash, qos_profile, stack;
  std::int64_t samples = 0;
};

struct StoredSample {
  std::int64_t id = 0;
  std::int64_t topic_id = 0;
  std::int64_t receive_ns = 0;
  std::int64_t source_ns = 0;
  std::int64_t seq = 0;
  std::span<const std::uint8_t> cdr;  // valid during the callback only
};

// Which samples to visit. Times are seconds from the archive's first sample.
struct SampleFilter {
  std::vector<std::int64_t> topic_ids;  // empty: all
  std::optional<double> from_s, to_s;
  enum class Order { kByTopicThenSeq, kByReceiveTime } order = Order::kByTopicThenSeq;

  static SampleFilter of_topic(std::int64_t id) {
    SampleFilter f;
    f.topic_ids = {id};
    return f;
  }
};

class ArchiveReader {
 public:
  explicit ArchiveReader(const std::string& path);

  const std::string& path() const { return db_.path(); }
  const std::map<std::string, std::string>& meta() const { return meta_; }
  const std::vector<TopicRow>& topics() const { return topics_; }
  const TopicRow* topic(std::string_view name) const;
  const TopicRow* topic(std::int64_t id) const;
  std::optional<std::int64_t> first_receive_ns();

  // Visits matching samples in order; the callback returns false to stop.
  void for_each(const SampleFilter& filter, const std::function<bool(const StoredSample&)>& visit);
  // PRAGMA integrity_check: "ok" or SQLite's first complaint.
  std::string integrity_check();

 private:
  Database db_;
  std::map<std::string, std::string> meta_;
  std::vector<TopicRow> topics_;
};

// Checks the file before SQLite sees it (exists, SQLite header, size
// consistent with the header); throws ArchiveError naming the problem.
void check_archive_file(const std::string& path);

}  // namespace mvip::archive
