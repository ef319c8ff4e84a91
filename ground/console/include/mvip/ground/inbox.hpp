// A reader whose samples are taken on the middleware's thread, the moment
// they arrive, into a queue the console drains at its own pace. Taking in the
// data-available callback matters on keep-last 1 topics (command_status,
// health): a sample left in the reader is replaced by the next one of its
// instance (docs/interop.md, test-design findings). The callback is the only
// taker after construction: a second, polling taker against Fast DDS's
// reader lock hung once in the interop suite.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "mvip/bus/participant.hpp"

namespace mvip::ground {

template <class T>
class Inbox {
 public:
  Inbox(bus::Participant& participant, const bus::Topic<T>& topic) : reader_(participant.create_reader(topic)) {
    reader_->on_data_available([this] { take_arrivals(); });
    // Samples that arrived before the callback was installed (transient-local
    // history can land within microseconds of creation) raise no second
    // notification: take them once here. The backend serialises takes.
    take_arrivals();
  }
  // The callback first, waiting for one that runs (it reads reader_, which
  // reset() nulls before the reader's destructor waits), then the reader.
  ~Inbox() {
    reader_->on_data_available({});
    reader_.reset();
  }
  Inbox(const Inbox&) = delete;
  Inbox& operator=(const Inbox&) = delete;

  // Everything that arrived since the last drain, oldest first (invalid
  // samples included: they tell of disposals and lost writers).
  std::vector<bus::Sample<T>> drain() {
    std::lock_guard lock(mutex_);
    return std::exchange(queue_, {});
  }

  // Blocks until something is queued or `timeout` passes; true if queued.
  bool wait(std::chrono::nanoseconds timeout) {
    std::unique_lock lock(mutex_);
    return arrived_.wait_for(lock, timeout, [this] { return !queue_.empty(); });
  }

  int matched_writers() const { return reader_->status().matched_writers; }
  bool wait_for_writers(int count, std::chrono::milliseconds timeout) const {
    return reader_->wait_for_writers(count, timeout);
  }

 private:
  void take_arrivals() {
    std::vector<bus::Sample<T>> fresh;
    reader_->take(fresh);
    if (fresh.empty()) return;
    {
      std::lock_guard lock(mutex_);
      for (auto& s : fresh) queue_.push_back(std::move(s));
    }
    arrived_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<bus::Sample<T>> queue_;
  std::unique_ptr<bus::Reader<T>> reader_;  // last member: destroyed first
};

}  // namespace mvip::ground
