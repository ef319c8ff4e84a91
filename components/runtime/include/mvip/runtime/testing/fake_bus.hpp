// An in-memory bus::Participant for tests of the loop thread: every topic is
// a channel of fixed-capacity lock-free rings (one per reader), so writing
// and taking neither allocate nor lock once the endpoints exist, and what
// the probes count on the loop thread is the component's own doing, not the
// fake's. Limits (enough for one node and its test driver): one writing
// thread per topic, at most kReaders readers per topic, kDepth samples
// queued per reader (further samples are dropped, like keep-last would).
// on_data_available callbacks run on the writing thread inside write(), as
// with a writer of the same participant in Fast DDS or Cyclone.
#pragma once

#include <sched.h>

#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/spsc_ring.hpp"

namespace mvip::runtime::testing {

template <class T>
struct FakeChannel {
  static constexpr int kReaders = 4;
  static constexpr std::size_t kDepth = 64;
  struct Queue {
    SpscRing<bus::Sample<T>, kDepth> ring;
    std::atomic<bool> open{false};
    std::function<void()> callback;  // set before the first write it must see
    std::atomic<bool> has_callback{false};
  };
  std::array<Queue, kReaders> queues;
  std::atomic<int> readers{0};
  std::atomic<int> writers{0};
};

template <class T>
class FakeWriter final : public bus::Writer<T> {
 public:
  explicit FakeWriter(std::shared_ptr<FakeChannel<T>> channel) : channel_(std::move(channel)) { ++channel_->writers; }
  ~FakeWriter() override { --channel_->writers; }
  void write(const T& sample) override {
    const int n = channel_->readers.load(std::memory_order_acquire);
    for (int i = 0; i < n; ++i) {
      auto& q = channel_->queues[static_cast<std::size_t>(i)];
      if (!q.open.load(std::memory_order_acquire)) continue;
      q.ring.push(bus::Sample<T>{sample, {}});
      if (q.has_callback.load(std::memory_order_acquire)) q.callback();
    }
  }
  void dispose(const T&) override {}
  int matched_readers() const override {
    int open = 0;
    const int n = channel_->readers.load(std::memory_order_acquire);
    for (int i = 0; i < n; ++i) open += channel_->queues[static_cast<std::size_t>(i)].open.load() ? 1 : 0;
    return open;
  }

 private:
  std::shared_ptr<FakeChannel<T>> channel_;
};

template <class T>
class FakeReader final : public bus::Reader<T> {
 public:
  explicit FakeReader(std::shared_ptr<FakeChannel<T>> channel) : channel_(std::move(channel)) {
    const int index = channel_->readers.load();
    if (index >= FakeChannel<T>::kReaders) throw bus::BusError("fake bus: too many readers of one topic");
    queue_ = &channel_->queues[static_cast<std::size_t>(index)];
    queue_->open.store(true);
    channel_->readers.store(index + 1, std::memory_order_release);
  }
  ~FakeReader() override {
    queue_->has_callback.store(false);
    queue_->open.store(false);
  }
  std::size_t take(std::vector<bus::Sample<T>>& out, std::size_t max) override {
    std::size_t n = 0;
    while (n < max && queue_->ring.pop(scratch_)) {
      out.push_back(scratch_);
      ++n;
    }
    return n;
  }
  // Spins (yielding) rather than blocks: a condition variable would take the
  // very lock the probes count.
  bool wait(std::chrono::nanoseconds timeout) override {
    const std::uint64_t until = monotonic_ns() + static_cast<std::uint64_t>(timeout.count());
    while (queue_->ring.empty()) {
      if (monotonic_ns() >= until) return false;
      ::sched_yield();
    }
    return true;
  }
  void on_data_available(std::function<void()> callback) override {
    queue_->has_callback.store(false);
    queue_->callback = std::move(callback);
    queue_->has_callback.store(static_cast<bool>(queue_->callback), std::memory_order_release);
  }
  bus::ReaderStatus status() const override {
    bus::ReaderStatus s;
    s.matched_writers = channel_->writers.load();
    s.alive_writers = s.matched_writers;
    return s;
  }

 private:
  std::shared_ptr<FakeChannel<T>> channel_;
  typename FakeChannel<T>::Queue* queue_ = nullptr;
  bus::Sample<T> scratch_{};
};

class FakeParticipant final : public bus::Participant {
 public:
  bus::Stack stack() const override { return bus::Stack::kFastDds; }
  const bus::ParticipantConfig& config() const override { return config_; }

 protected:
#define MVIP_FAKE_ENDPOINT_FACTORIES(T, FIELDS)                                                          \
  std::unique_ptr<bus::Writer<msg::T>> make_writer(const bus::TopicSpec& s, bus::TypeTag<msg::T>) override { \
    return std::make_unique<FakeWriter<msg::T>>(channel<msg::T>(s));                                     \
  }                                                                                                      \
  std::unique_ptr<bus::Reader<msg::T>> make_reader(const bus::TopicSpec& s, bus::TypeTag<msg::T>) override { \
    return std::make_unique<FakeReader<msg::T>>(channel<msg::T>(s));                                     \
  }
  MVIP_MESSAGE_TYPES(MVIP_FAKE_ENDPOINT_FACTORIES)
#undef MVIP_FAKE_ENDPOINT_FACTORIES

 private:
  template <class T>
  std::shared_ptr<FakeChannel<T>> channel(const bus::TopicSpec& spec) {
    std::lock_guard lock(mutex_);
    auto& slot = channels_[std::string(spec.name)];
    if (!slot) slot = std::make_shared<FakeChannel<T>>();
    return std::static_pointer_cast<FakeChannel<T>>(slot);
  }

  bus::ParticipantConfig config_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<void>> channels_;
};

}  // namespace mvip::runtime::testing
