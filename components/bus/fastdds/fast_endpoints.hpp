// One writer and one reader template for every message type. Domain is the
// msg:: type, Wire the fastddsgen class, PubSub its PubSubType. Include after
// the generated headers and fast_wire.hpp.
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <atomic>
#include <map>
#include <string>

#include "fast_core.hpp"
#include "fast_type_support.hpp"
#include "mvip/bus/detail/listener_callback.hpp"

namespace mvip::bus::fast {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

inline std::string endpoint_name(const TopicSpec& spec) {
  return "topic " + std::string(spec.name) + " (" + to_string(spec.profile) + ")";
}

template <class Domain, class Wire, class PubSub>
class FastWriter final : public Writer<Domain> {
 public:
  FastWriter(std::shared_ptr<FastCore> core, const TopicSpec& spec) : core_(std::move(core)), name_(endpoint_name(spec)) {
    dds::Topic* topic = core_->topic(spec, dds::TypeSupport(new CheckedPubSub<PubSub>()));
    dds::DataWriterQos qos;  // not the publisher's default: no XML default profile leaks in
    apply_qos(qos_for(spec.profile), core_->data_sharing, qos);
    std::lock_guard lock(core_->mutex);
    writer_ = core_->publisher->create_datawriter(topic, qos);
    if (writer_ == nullptr) throw BusError(name_ + ": Fast DDS refused to create the writer");
  }
  ~FastWriter() override {
    std::lock_guard lock(core_->mutex);
    core_->publisher->delete_datawriter(writer_);
  }
  FastWriter(const FastWriter&) = delete;
  FastWriter& operator=(const FastWriter&) = delete;

  void write(const Domain& sample) override {
    wire::check_bounds(sample);
    std::lock_guard lock(mutex_);  // wire_ is reused so a steady writer does not allocate
    wire::to_wire(sample, wire_);
    if (!writer_->write(&wire_)) throw BusError(name_ + ": Fast DDS refused the sample (history full?)");
  }

  void dispose(const Domain& key) override {
    if (!Wire::isKeyDefined()) throw BusError(name_ + ": dispose() needs a keyed type");
    wire::check_bounds(key);
    std::lock_guard lock(mutex_);
    wire::to_wire(key, wire_);
    if (writer_->dispose(&wire_, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown) != ReturnCode::RETCODE_OK) {
      throw BusError(name_ + ": Fast DDS refused to dispose the instance (never written?)");
    }
  }

  int matched_readers() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  std::shared_ptr<FastCore> core_;
  std::string name_;
  dds::DataWriter* writer_ = nullptr;
  std::mutex mutex_;
  Wire wire_;
};

// on_data_available callbacks run on a Fast DDS thread (measured): for a
// writer of the same Participant, the writing thread itself, inside write()
// and with that writer's lock held (so a callback must not write to that
// writer); for any other participant, even one in this process, a Fast DDS
// receive thread after write() returned.
template <class Domain, class Wire, class PubSub>
class FastReader final : public Reader<Domain>, private dds::DataReaderListener {
 public:
  FastReader(std::shared_ptr<FastCore> core, const TopicSpec& spec)
      : core_(std::move(core)), name_(endpoint_name(spec)), callback_(name_) {
    dds::Topic* topic = core_->topic(spec, dds::TypeSupport(new CheckedPubSub<PubSub>()));
    dds::DataReaderQos qos;  // not the subscriber's default (see FastWriter)
    apply_qos(qos_for(spec.profile), core_->data_sharing, qos);
    std::lock_guard lock(core_->mutex);
    reader_ = core_->subscriber->create_datareader(topic, qos, this, dds::StatusMask::data_available());
    if (reader_ == nullptr) throw BusError(name_ + ": Fast DDS refused to create the reader");
  }
  ~FastReader() override {
    reader_->set_listener(nullptr);
    callback_.clear();  // waits for a running callback
    std::lock_guard lock(core_->mutex);
    core_->subscriber->delete_datareader(reader_);
  }
  FastReader(const FastReader&) = delete;
  FastReader& operator=(const FastReader&) = delete;

  std::size_t take(std::vector<Sample<Domain>>& out, std::size_t max) override {
    std::lock_guard lock(mutex_);
    std::size_t n = 0;
    dds::SampleInfo info;
    while (n < max && reader_->take_next_sample(&wire_, &info) == ReturnCode::RETCODE_OK) {
      Sample<Domain> sample;
      sample.info = translate(info);
      if (!convert(info, sample.data)) continue;
      out.push_back(std::move(sample));
      ++n;
    }
    return n;
  }

  bool wait(std::chrono::nanoseconds timeout) override {
    if (reader_->get_unread_count() > 0) return true;
    return reader_->wait_for_unread_message(to_duration(timeout));
  }

  void on_data_available(std::function<void()> callback) override { callback_.set(std::move(callback)); }

  ReaderStatus status() const override {
    ReaderStatus s;
    dds::SubscriptionMatchedStatus matched;
    dds::LivelinessChangedStatus liveliness;
    dds::SampleLostStatus lost;
    reader_->get_subscription_matched_status(matched);
    reader_->get_liveliness_changed_status(liveliness);
    reader_->get_sample_lost_status(lost);
    s.matched_writers = matched.current_count;
    s.alive_writers = liveliness.alive_count;
    s.samples_lost = static_cast<std::uint64_t>(lost.total_count);
    s.samples_rejected = rejected_.load();
    return s;
  }

 private:
  void on_data_available(dds::DataReader*) override { callback_.invoke(); }

  static SampleInfo translate(const dds::SampleInfo& info) {
    SampleInfo s;
    s.valid_data = info.valid_data;
    s.disposed = info.instance_state == dds::NOT_ALIVE_DISPOSED_INSTANCE_STATE;
    s.no_writers = info.instance_state == dds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE;
    s.source_timestamp_ns = static_cast<std::uint64_t>(info.source_timestamp.to_ns());
    return s;
  }

  // Fast DDS 2.9 carries no key in an instance-state change and cannot look
  // one up (get_key_value is unsupported), so the reader remembers the key
  // of every live instance it has seen.
  bool convert(const dds::SampleInfo& info, Domain& data) {
    if (!info.valid_data) {
      auto it = keys_.find(info.instance_handle);
      if (it == keys_.end()) return true;  // an instance never seen alive: key unknown
      data = it->second;
      if (info.instance_state == dds::NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) keys_.erase(it);
      return true;
    }
    try {
      wire::from_received(wire_, data);
    } catch (const wire::MalformedSample& e) {
      rejected_.fetch_add(1);
      detail::note_rejected_sample(name_, e.what());
      return false;
    }
    if (Wire::isKeyDefined()) keys_[info.instance_handle] = data;
    return true;
  }

  static eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds ns) {
    const auto count = std::max<std::int64_t>(ns.count(), 0);
    return {static_cast<std::int32_t>(count / 1'000'000'000), static_cast<std::uint32_t>(count % 1'000'000'000)};
  }

  std::shared_ptr<FastCore> core_;
  std::string name_;
  dds::DataReader* reader_ = nullptr;
  std::mutex mutex_;  // guards wire_ and keys_
  Wire wire_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, Domain> keys_;
  std::atomic<std::uint64_t> rejected_{0};
  detail::ListenerCallback callback_;
};

}  // namespace mvip::bus::fast
