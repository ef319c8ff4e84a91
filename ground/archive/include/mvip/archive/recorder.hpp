// Subscribes to topics and writes every sample into an archive: each
// reader's data callback takes, encodes (XCDR1) and queues; one writer thread
// appends the queue to the archive in batched transactions. When the archive
// cannot be written (disk full, file system gone read-only, I/O error) the
// writer thread stops writing, says so (on_failure) and stop() throws the
// ArchiveError: what was committed before stays as it was, readable.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mvip/archive/archive_writer.hpp"
#include "mvip/archive/record_queue.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::archive {

struct RecorderStats {
  std::uint64_t recorded = 0;        // committed to the archive
  std::uint64_t queue_overflow = 0;  // dropped because the writer fell behind
  std::uint64_t samples_lost = 0;    // reported lost by the DDS readers
  std::uint64_t dropped() const { return queue_overflow + samples_lost; }
};

struct RecorderOptions {
  std::size_t queue_capacity = 200'000;
  // Called on the writer thread after each commit with the committed total.
  std::function<void(std::uint64_t)> on_commit;
  // Called once on the writer thread when writing the archive failed (the
  // error names the file); the recording is over, stop() will throw it.
  std::function<void(const std::string&)> on_failure;
};

class Recorder {
 public:
  class Tap;  // one topic's reader
  Recorder(bus::Participant& participant, const std::vector<bus::TopicSpec>& topics, ArchiveWriter& archive,
           RecorderOptions options = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  int matched_writers() const;
  // Deletes the readers, writes what is queued, commits and marks the
  // archive closed cleanly with the drop count. Idempotent. After a write
  // failure it throws that ArchiveError instead, touching the file no more.
  RecorderStats stop();

 private:
  void write_loop();
  void write_batches();

  ArchiveWriter& archive_;
  RecorderOptions options_;
  RecordQueue queue_;
  std::vector<std::unique_ptr<Tap>> taps_;
  std::thread writer_;
  std::atomic<std::uint64_t> committed_{0};
  std::optional<std::string> failure_;  // written by the writer thread before it ends, read after join()
  std::optional<RecorderStats> stopped_;
};

}  // namespace mvip::archive
