#include "mvip/archive/replayer.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <thread>

#include "mvip/archive/typed_topics.hpp"
#include "mvip/bus/cdr.hpp"
#include "mvip/runtime/shutdown.hpp"

namespace mvip::archive {

ReplaySchedule::ReplaySchedule(std::int64_t first_receive_ns, std::optional<double> rate)
    : first_(first_receive_ns), rate_(rate) {
  if (rate_ && !(*rate_ > 0)) throw ArchiveError("replay rate must be > 0 (or max)");
}

std::chrono::nanoseconds ReplaySchedule::due(std::int64_t receive_ns) const {
  if (!rate_) return std::chrono::nanoseconds(0);
  return std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(receive_ns - first_) / *rate_)) +
         slipped_;
}

void ReplaySchedule::sent_late(std::chrono::nanoseconds late) {
  if (!rate_ || late <= kMaxLag) return;
  slipped_ += late;
  ++slips_;
}

TimingSummary summarize(std::vector<std::int64_t> errors_ns) {
  if (errors_ns.empty()) return {};
  std::sort(errors_ns.begin(), errors_ns.end());
  const auto at = [&](double q) {
    const auto rank = static_cast<std::size_t>(q * static_cast<double>(errors_ns.size() - 1) + 0.5);
    return static_cast<double>(errors_ns[rank]) / 1e3;
  };
  return {at(0.5), at(0.99), static_cast<double>(errors_ns.back()) / 1e3};
}

namespace {

class Publisher {
 public:
  virtual ~Publisher() = default;
  virtual void publish(std::span<const std::uint8_t> cdr) = 0;
  virtual bool wait_for_reader(std::chrono::milliseconds timeout) const = 0;
};

template <class T>
class TypedPublisher final : public Publisher {
 public:
  TypedPublisher(bus::Participant& p, const bus::Topic<T>& topic) : writer_(p.create_writer(topic)) {}
  void publish(std::span<const std::uint8_t> cdr) override {
    bus::cdr::deserialize_into(cdr, scratch_);
    writer_->write(scratch_);
  }
  bool wait_for_reader(std::chrono::milliseconds timeout) const override { return writer_->wait_for_readers(1, timeout); }

 private:
  std::unique_ptr<bus::Writer<T>> writer_;
  T scratch_;  // reused: no allocation per sample once strings have grown
};

std::map<std::int64_t, std::unique_ptr<Publisher>> make_publishers(ArchiveReader& archive, bus::Participant& participant,
                                                                   const ReplayOptions& options) {
  std::map<std::int64_t, std::unique_ptr<Publisher>> publishers;
  for (const auto& row : archive.topics()) {
    if (!options.topics.empty() && std::find(options.topics.begin(), options.topics.end(), row.name) == options.topics.end())
      continue;
    if (idl_hash_of(row.type_name) != row.idl_hash) {
      throw ArchiveError("archive " + archive.path() + ": " + row.name + " was recorded with another IDL than this build's");
    }
    with_topic(row.name, [&](const auto& topic) {
      publishers[row.id] = std::make_unique<TypedPublisher<message_of<decltype(topic)>>>(participant, topic);
    });
  }
  for (const auto& name : options.topics) {
    if (!archive.topic(name)) throw ArchiveError("archive " + archive.path() + ": has no topic '" + name + "'");
  }
  return publishers;
}

}  // namespace

ReplayReport replay(ArchiveReader& archive, bus::Participant& participant, const ReplayOptions& options) {
  ReplayReport report;
  auto publishers = make_publishers(archive, participant, options);
  if (publishers.empty()) return report;  // an archive without topics: nothing to send
  const auto wait_until = std::chrono::steady_clock::now() + options.reader_wait;
  for (const auto& [id, publisher] : publishers) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(wait_until - std::chrono::steady_clock::now());
    if (!publisher->wait_for_reader(std::max(left, std::chrono::milliseconds(0)))) {
      report.topics_without_readers.push_back(archive.topic(id)->name);
    }
  }
  if (options.start_gate) {
    options.start_gate();
  } else {
    std::this_thread::sleep_for(options.settle);
  }

  SampleFilter filter;
  filter.from_s = options.from_s;
  filter.to_s = options.to_s;
  filter.order = SampleFilter::Order::kByReceiveTime;
  for (const auto& [id, publisher] : publishers) filter.topic_ids.push_back(id);
  std::vector<std::int64_t> errors;
  const auto started = std::chrono::steady_clock::now();
  for (int loop = 0; loop < options.loops && !runtime::shutdown_requested(); ++loop) {
    std::optional<ReplaySchedule> schedule;
    std::chrono::steady_clock::time_point loop_start;
    archive.for_each(filter, [&](const StoredSample& s) {
      if (!schedule) {
        schedule.emplace(s.receive_ns, options.rate);
        loop_start = std::chrono::steady_clock::now();
      }
      const auto due = loop_start + schedule->due(s.receive_ns);
      if (options.rate) std::this_thread::sleep_until(due);
      const auto late = std::chrono::steady_clock::now() - due;
      errors.push_back(late.count());
      schedule->sent_late(late);
      publishers.at(s.topic_id)->publish(s.cdr);
      ++report.sent;
      return !runtime::shutdown_requested();
    });
    if (schedule) {
      report.slips += schedule->slips();
      report.slipped_ms += std::chrono::duration<double, std::milli>(schedule->slipped()).count();
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::this_thread::sleep_for(options.linger);
  // At --rate max every sample is "due" at the start, so the error is not a timing figure.
  if (options.rate) report.timing = summarize(std::move(errors));
  return report;
}

}  // namespace mvip::archive
