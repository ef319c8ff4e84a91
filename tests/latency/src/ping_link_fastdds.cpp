// The bare Fast DDS baseline: the vendor API directly (DomainParticipant,
// DataWriter, DataReader of the generated mvip::CoilCurrents), with the
// project's confinement (the checked "mvip_participant" profile) and the
// control_loop QoS policies, so it differs from the seam only by our layer.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "coil_currentsPubSubTypes.h"
#include "mvip/bus/detail/confinement.hpp"
#include "mvip/bus/participant.hpp"
#include "mvip/bus/qos.hpp"
#include "ping_link.hpp"

namespace mvip::latency {

namespace {

namespace dds = eprosima::fastdds::dds;

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds ns) {
  if (ns.count() <= 0) return eprosima::fastrtps::c_TimeInfinite;
  return {static_cast<std::int32_t>(ns.count() / 1'000'000'000), static_cast<std::uint32_t>(ns.count() % 1'000'000'000)};
}

// Data sharing as the seam sets it (MVIP_FASTDDS_DATA_SHARING), so that
// bare and seam differ only by our layer.
template <class EndpointQos>
void apply_control_loop_qos(EndpointQos& qos) {
  const bus::QosSpec spec = bus::qos_for(bus::QosProfile::kControlLoop);
  qos.reliability().kind = spec.reliability == bus::Reliability::kReliable ? dds::RELIABLE_RELIABILITY_QOS
                                                                           : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = spec.depth;
  if (bus::detail::fastdds_data_sharing()) {
    qos.data_sharing().automatic();
  } else {
    qos.data_sharing().off();
  }
}

class FastBareLink final : public PingLink {
 public:
  FastBareLink(const bus::ParticipantConfig& config, Role role) {
    dds::DomainParticipantQos qos = bus::detail::confined_fastdds_participant_qos(config);  // refuses unconfined
    qos.name(config.name);
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(config.domain_id, qos);
    if (participant_ == nullptr) throw bus::BusError("bare Fast DDS: participant refused");
    try {
      create_endpoints(role);
    } catch (...) {
      teardown();
      throw;
    }
  }
  ~FastBareLink() override { teardown(); }

  bool wait_for_peer(std::chrono::milliseconds timeout) override {
    return bus::detail::poll_until([this] {
      dds::PublicationMatchedStatus pub;
      dds::SubscriptionMatchedStatus sub;
      writer_->get_publication_matched_status(pub);
      reader_->get_subscription_matched_status(sub);
      return pub.current_count >= 1 && sub.current_count >= 1;
    }, timeout);
  }

  void send(const Ping& ping) override {
    sample_.seq(ping.seq);
    sample_.stamp_ns(ping.stamp_ns);
    if (!writer_->write(&sample_)) throw bus::BusError("bare Fast DDS: write refused");
  }

  std::optional<Ping> receive(std::chrono::nanoseconds timeout) override {
    if (auto ping = take_valid()) return ping;
    if (timeout.count() <= 0) return std::nullopt;  // to_duration would make 0 infinite
    if (!reader_->wait_for_unread_message(to_duration(timeout))) return std::nullopt;
    return take_valid();
  }

 private:
  void create_endpoints(Role role) {
    dds::TypeSupport type(new mvip::CoilCurrentsPubSubType());
    if (type.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw bus::BusError("bare Fast DDS: type registration refused");
    auto* ping = participant_->create_topic(kPingTopic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    auto* pong = participant_->create_topic(kPongTopic, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    auto* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    auto* subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (!ping || !pong || !publisher || !subscriber) throw bus::BusError("bare Fast DDS: topic or publisher refused");
    dds::DataWriterQos wqos;
    dds::DataReaderQos rqos;
    apply_control_loop_qos(wqos);
    apply_control_loop_qos(rqos);
    writer_ = publisher->create_datawriter(role == Role::kPinger ? ping : pong, wqos);
    reader_ = subscriber->create_datareader(role == Role::kPinger ? pong : ping, rqos);
    if (!writer_ || !reader_) throw bus::BusError("bare Fast DDS: writer or reader refused");
  }

  std::optional<Ping> take_valid() {
    dds::SampleInfo info;
    while (reader_->take_next_sample(&received_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return Ping{received_.seq(), received_.stamp_ns()};
    }
    return std::nullopt;
  }

  void teardown() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }

  dds::DomainParticipant* participant_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  mvip::CoilCurrents sample_;
  mvip::CoilCurrents received_;
};

}  // namespace

std::unique_ptr<PingLink> make_bare_fastdds_link(const bus::ParticipantConfig& config, Role role) {
  return std::make_unique<FastBareLink>(config, role);
}

}  // namespace mvip::latency
