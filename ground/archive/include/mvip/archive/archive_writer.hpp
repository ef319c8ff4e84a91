// Creates an archive file and appends samples in batched transactions (WAL):
// a commit every `batch_size` samples or `commit_interval`, whichever comes
// first, so a process killed at any moment leaves a readable archive holding
// everything up to its last commit.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "mvip/archive/record.hpp"
#include "mvip/archive/sqlite.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::archive {

struct WriterOptions {
  std::string writer_tool = "mvip-record";
  std::string stack;  // bus::to_string(Stack): "fast" / "cyclone"
  std::uint32_t domain = 0;
  std::size_t batch_size = 2000;
  std::chrono::milliseconds commit_interval{200};
};

class ArchiveWriter {
 public:
  // Refuses (ArchiveError) to touch a file that exists already.
  ArchiveWriter(const std::string& path, WriterOptions options);
  ~ArchiveWriter();  // commits; does not mark the archive closed cleanly

  // The topics table id of `topic`, adding the row on first use.
  std::int64_t topic_id(const bus::TopicSpec& topic);
  void append(const Record& record);
  void commit();
  std::uint64_t committed_samples() const { return committed_; }
  // Commits, records the end state in meta (closed cleanly, drops) and folds
  // the WAL back into the file, so the closed archive is one self-contained file.
  void close(std::uint64_t dropped_samples);
  // After a write failure: rolls back the open batch and writes nothing
  // more, not even from the destructor; the committed samples stay.
  void abandon() noexcept;

 private:
  void begin_if_needed();
  void set_meta(const std::string& key, const std::string& value);

  Database db_;
  WriterOptions options_;
  Statement insert_;
  std::map<std::string, std::int64_t, std::less<>> topic_ids_;
  bool in_transaction_ = false;
  std::size_t pending_ = 0;
  std::uint64_t committed_ = 0;
  std::chrono::steady_clock::time_point batch_started_;
  bool closed_ = false;
};

// Meta values as text: "2026-12-14T22:57:33Z".
std::string utc_now_text();

}  // namespace mvip::archive
