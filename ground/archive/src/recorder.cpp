#include "mvip/archive/recorder.hpp"

#include <chrono>
#include <mutex>

#include "mvip/archive/typed_topics.hpp"
#include "mvip/bus/cdr.hpp"

namespace mvip::archive {

namespace {
std::int64_t realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

class Recorder::Tap {
 public:
  virtual ~Tap() = default;
  virtual bus::ReaderStatus status() const = 0;
};

namespace {

template <class T>
class TypedTap final : public Recorder::Tap {
 public:
  TypedTap(bus::Participant& participant, const bus::Topic<T>& topic, std::int64_t topic_id, RecordQueue& queue)
      : topic_id_(topic_id), queue_(queue), reader_(participant.create_reader(topic)) {
    // Taking inside the callback keeps keep-last readers from replacing
    // untaken samples under load (docs/interop.md); it is the only taker.
    reader_->on_data_available([this] { drain(); });
  }
  // The callback goes first, while reader_ still points at the reader (reset()
  // nulls the pointer before the reader's destructor waits for a running
  // callback, which then read nullptr: seen as a segfault at the recorder's
  // exit); then the reader, while the mutex and scratch still exist.
  ~TypedTap() override {
    reader_->on_data_available({});
    reader_.reset();
  }
  bus::ReaderStatus status() const override { return reader_->status(); }

 private:
  void drain() {
    std::lock_guard lock(mutex_);
    scratch_.clear();
    reader_->take(scratch_);
    for (const auto& sample : scratch_) {
      if (!sample.info.valid_data) continue;  // disposals carry no data to replay
      Record r;
      r.topic_id = topic_id_;
      r.receive_ns = realtime_ns();
      r.source_ns = as_int64(sample.info.source_timestamp_ns);
      r.seq = ++seq_;
      bus::cdr::serialize_into(sample.data, r.cdr);
      r.columns = columns_of(sample.data);
      queue_.push(std::move(r));
    }
  }

  std::int64_t topic_id_;
  RecordQueue& queue_;
  std::unique_ptr<bus::Reader<T>> reader_;
  std::mutex mutex_;
  std::vector<bus::Sample<T>> scratch_;
  std::int64_t seq_ = 0;
};

}  // namespace

Recorder::Recorder(bus::Participant& participant, const std::vector<bus::TopicSpec>& topics, ArchiveWriter& archive,
                   RecorderOptions options)
    : archive_(archive), options_(std::move(options)), queue_(options_.queue_capacity) {
  for (const auto& spec : topics) {
    const auto id = archive_.topic_id(spec);
    with_topic(spec.name, [&](const auto& topic) {
      using T = message_of<decltype(topic)>;
      taps_.push_back(std::make_unique<TypedTap<T>>(participant, topic, id, queue_));
    });
  }
  archive_.commit();
  writer_ = std::thread([this] { write_loop(); });
}

Recorder::~Recorder() {
  try {
    stop();
  } catch (...) {  // already reported by an explicit stop(); never throw from a destructor
  }
}

int Recorder::matched_writers() const {
  int n = 0;
  for (const auto& tap : taps_) n += tap->status().matched_writers;
  return n;
}

// A failure ends the writing for good: the batch in hand is rolled back and
// nothing more is written, so the archive holds exactly what was committed
// (recording on once space came back would leave a silent gap). The queue
// is closed so the taps count the rest as overflow instead of queueing
// without a consumer.
void Recorder::write_loop() {
  try {
    write_batches();
  } catch (const std::exception& e) {
    archive_.abandon();
    failure_ = std::string(e.what()) + "; recording stopped, the archive holds the " +
               std::to_string(archive_.committed_samples()) + " samples committed before";
    queue_.close();
    if (options_.on_failure) options_.on_failure(*failure_);
  }
}

void Recorder::write_batches() {
  std::vector<Record> batch;
  while (queue_.pop_all(batch, std::chrono::milliseconds(100))) {
    for (const auto& r : batch) archive_.append(r);
    if (batch.empty()) archive_.commit();  // idle: make what we have durable
    if (archive_.committed_samples() != committed_) {
      committed_ = archive_.committed_samples();
      if (options_.on_commit) options_.on_commit(committed_);
    }
  }
}

RecorderStats Recorder::stop() {
  if (stopped_) return *stopped_;
  RecorderStats stats;
  for (const auto& tap : taps_) stats.samples_lost += tap->status().samples_lost;
  taps_.clear();  // no callback runs after this: the queue is complete
  queue_.close();
  if (writer_.joinable()) writer_.join();
  if (failure_) throw ArchiveError(*failure_);
  archive_.commit();
  stats.queue_overflow = queue_.overflowed();
  stats.recorded = archive_.committed_samples();
  archive_.close(stats.dropped());
  stopped_ = stats;
  return stats;
}

}  // namespace mvip::archive
