// Writer<T> and Reader<T> over the Cyclone C API, one template each,
// instantiated for every message type in cyclone_endpoints.cpp.
#pragma once

#include <atomic>
#include <mutex>

#include "cyclone_participant.hpp"
#include "mvip/bus/detail/listener_callback.hpp"
#include "cyclone_wire.hpp"

namespace mvip::bus::cyclone {

// A topic handle of the right type, owned by the endpoint that uses it.
// The descriptor's type name must equal the catalogue's, which is also what
// Fast DDS registers, or the two stacks never match.
inline dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* desc, const TopicSpec& spec,
                                 const dds_qos_t* qos) {
  if (spec.type_name != desc->m_typename) {
    throw BusError("topic " + std::string(spec.name) + ": type '" + std::string(spec.type_name) +
                   "' does not match the Cyclone type '" + desc->m_typename + "'");
  }
  return check(dds_create_topic(participant, desc, std::string(spec.name).c_str(), qos, nullptr),
               "dds_create_topic", spec.name);
}

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

template <class Domain, class Wire>
class CycloneWriter final : public Writer<Domain> {
 public:
  CycloneWriter(dds_entity_t participant, dds_entity_t publisher, const TopicSpec& spec) : spec_(spec) {
    const Qos qos(make_qos(qos_for(spec.profile)));
    topic_ = create_topic(participant, WireOf<Domain>::descriptor(), spec, qos.get());
    writer_ = dds_create_writer(publisher, topic_, qos.get(), nullptr);
    if (writer_ < 0) dds_delete(topic_);
    check(writer_, "dds_create_writer", spec.name);
  }
  ~CycloneWriter() override {
    dds_delete(writer_);
    dds_delete(topic_);
  }

  void write(const Domain& sample) override {
    wire::check_bounds(sample);
    Wire w{};
    to_wire(sample, w);  // sequences borrow `sample`'s storage for this call only
    check(dds_write(writer_, &w), "dds_write", spec_.name);
  }

  void dispose(const Domain& key) override {
    if (WireOf<Domain>::descriptor()->m_nkeys == 0) {
      throw BusError("dispose on " + std::string(spec_.name) + ": type " + std::string(spec_.type_name) + " has no key");
    }
    wire::check_bounds(key);
    Wire w{};
    to_wire(key, w);
    check(dds_dispose(writer_, &w), "dds_dispose", spec_.name);
  }

  int matched_readers() const override {
    dds_publication_matched_status_t st{};
    check(dds_get_publication_matched_status(writer_, &st), "dds_get_publication_matched_status");
    return static_cast<int>(st.current_count);
  }

 private:
  TopicSpec spec_;
  dds_entity_t topic_ = 0;
  dds_entity_t writer_ = 0;
};

template <class Domain, class Wire>
class CycloneReader final : public Reader<Domain> {
 public:
  CycloneReader(dds_entity_t participant, dds_entity_t subscriber, const TopicSpec& spec)
      : name_("topic " + std::string(spec.name)), callback_(name_) {
    const Qos qos(make_qos(qos_for(spec.profile)));
    topic_ = create_topic(participant, WireOf<Domain>::descriptor(), spec, qos.get());
    reader_ = dds_create_reader(subscriber, topic_, qos.get(), nullptr);
    if (reader_ < 0) dds_delete(topic_);
    check(reader_, "dds_create_reader", spec.name);
    // The read condition is true while any sample is in the reader cache,
    // whatever its state, so wait() returns as long as take() has work.
    waitset_ = check(dds_create_waitset(participant), "dds_create_waitset", spec.name);
    condition_ = check(dds_create_readcondition(reader_, DDS_ANY_STATE), "dds_create_readcondition", spec.name);
    check(dds_waitset_attach(waitset_, condition_, 0), "dds_waitset_attach", spec.name);
  }
  ~CycloneReader() override {
    callback_.clear();  // waits for a running callback; none starts after it
    dds_delete(waitset_);
    dds_delete(reader_);
    dds_delete(topic_);
  }

  std::size_t take(std::vector<Sample<Domain>>& out, std::size_t max) override {
    std::size_t taken = 0;
    while (taken < max) {
      const std::size_t batch = std::min<std::size_t>(kBatch, max - taken);
      const std::size_t n = take_batch(out, batch);
      taken += n;
      if (n < batch) break;
    }
    return taken;
  }

  bool wait(std::chrono::nanoseconds timeout) override {
    const dds_return_t n = dds_waitset_wait(waitset_, nullptr, 0, timeout.count());
    return check(n, "dds_waitset_wait") > 0;
  }

  // The callback runs on a Cyclone thread: for a remote writer the receive
  // thread ("recvUC" / "recv"), for a writer in this process the writing
  // thread inside its dds_write(). It must not block.
  void on_data_available(std::function<void()> callback) override {
    callback_.set(std::move(callback));
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneReader::data_available);
    const dds_return_t rc = dds_set_listener(reader_, listener);
    dds_delete_listener(listener);
    check(rc, "dds_set_listener");
  }

  ReaderStatus status() const override {
    ReaderStatus s;
    dds_subscription_matched_status_t matched{};
    dds_liveliness_changed_status_t liveliness{};
    dds_sample_lost_status_t lost{};
    dds_sample_rejected_status_t rejected{};
    check(dds_get_subscription_matched_status(reader_, &matched), "dds_get_subscription_matched_status");
    check(dds_get_liveliness_changed_status(reader_, &liveliness), "dds_get_liveliness_changed_status");
    check(dds_get_sample_lost_status(reader_, &lost), "dds_get_sample_lost_status");
    check(dds_get_sample_rejected_status(reader_, &rejected), "dds_get_sample_rejected_status");
    s.matched_writers = static_cast<int>(matched.current_count);
    s.alive_writers = static_cast<int>(liveliness.alive_count);
    s.samples_lost = lost.total_count;
    s.samples_rejected = rejected.total_count + malformed_.load();
    return s;
  }

 private:
  static constexpr std::size_t kBatch = 32;

  // Takes up to `batch` loaned samples and returns the loan even when a
  // conversion throws.
  std::size_t take_batch(std::vector<Sample<Domain>>& out, std::size_t batch) {
    void* samples[kBatch] = {nullptr};  // samples[0] == nullptr: Cyclone lends its buffers
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = check(dds_take(reader_, samples, infos, batch, static_cast<uint32_t>(batch)), "dds_take");
    struct Loan {
      dds_entity_t reader;
      void** samples;
      dds_return_t n;
      ~Loan() {
        if (n > 0) dds_return_loan(reader, samples, n);
      }
    } loan{reader_, samples, n};
    for (dds_return_t i = 0; i < n; ++i) convert(*static_cast<const Wire*>(samples[i]), infos[i], out);
    return static_cast<std::size_t>(n);
  }

  void convert(const Wire& w, const dds_sample_info_t& info, std::vector<Sample<Domain>>& out) {
    Sample<Domain> s;
    try {
      from_wire(w, s.data);  // invalid samples carry the key fields, the rest zero
    } catch (const wire::MalformedSample& e) {
      ++malformed_;
      detail::note_rejected_sample(name_, e.what());
      return;
    }
    s.info.valid_data = info.valid_data;
    s.info.disposed = info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED;
    s.info.no_writers = info.instance_state == DDS_IST_NOT_ALIVE_NO_WRITERS;
    s.info.source_timestamp_ns = info.source_timestamp > 0 ? static_cast<std::uint64_t>(info.source_timestamp) : 0;
    out.push_back(std::move(s));
  }

  static void data_available(dds_entity_t, void* arg) {
    static_cast<CycloneReader*>(arg)->callback_.invoke();
  }

  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
  dds_entity_t waitset_ = 0;
  dds_entity_t condition_ = 0;
  std::string name_;
  std::atomic<std::uint64_t> malformed_{0};
  detail::ListenerCallback callback_;
};

}  // namespace mvip::bus::cyclone
