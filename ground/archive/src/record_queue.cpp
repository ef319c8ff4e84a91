#include "mvip/archive/record_queue.hpp"

namespace mvip::archive {

bool RecordQueue::push(Record&& record) {
  {
    std::lock_guard lock(mutex_);
    if (closed_ || waiting_.size() >= capacity_) {
      ++overflowed_;
      return false;
    }
    waiting_.push_back(std::move(record));
  }
  ready_.notify_one();
  return true;
}

bool RecordQueue::pop_all(std::vector<Record>& out, std::chrono::milliseconds timeout) {
  out.clear();
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [&] { return !waiting_.empty() || closed_; });
  out.swap(waiting_);
  return !(closed_ && out.empty());
}

void RecordQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::uint64_t RecordQueue::overflowed() const {
  std::lock_guard lock(mutex_);
  return overflowed_;
}

}  // namespace mvip::archive
