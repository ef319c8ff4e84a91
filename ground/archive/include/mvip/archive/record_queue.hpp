// The hand-off between the DDS receive threads and the archive writer
// thread: bounded, so a writer that cannot keep up drops (and counts)
// samples instead of growing without limit or stalling the middleware.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include "mvip/archive/record.hpp"

namespace mvip::archive {

class RecordQueue {
 public:
  explicit RecordQueue(std::size_t capacity) : capacity_(capacity) {}

  // false (and one more overflow) when full or closed.
  bool push(Record&& record);
  // Swaps everything waiting into `out`, waiting up to `timeout` for the
  // first record. false once closed and empty: the consumer is done.
  bool pop_all(std::vector<Record>& out, std::chrono::milliseconds timeout);
  void close();
  std::uint64_t overflowed() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<Record> waiting_;
  std::size_t capacity_;
  std::uint64_t overflowed_ = 0;
  bool closed_ = false;
};

}  // namespace mvip::archive
