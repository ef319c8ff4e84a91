// The Fast DDS participant: confinement check, entity lifetime, topics and
// the one QoS translation.
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/qos/TopicQos.hpp>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>

#include "fast_core.hpp"
#include "mvip/bus/detail/backends.hpp"
#include "mvip/bus/security.hpp"
#include "mvip/bus/shm_files.hpp"

namespace mvip::bus::fast {

namespace {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

eprosima::fastrtps::Duration_t duration_or_infinite(std::chrono::nanoseconds ns) {
  if (ns.count() <= 0) return eprosima::fastrtps::c_TimeInfinite;
  const auto count = ns.count();
  return {static_cast<std::int32_t>(count / 1'000'000'000), static_cast<std::uint32_t>(count % 1'000'000'000)};
}

template <class EntityQos>
void set_partitions(const ParticipantConfig& config, EntityQos& qos) {
  for (const auto& p : config.partitions) qos.partition().push_back(p.c_str());
}

}  // namespace

template <class EndpointQos>
void apply_qos(const QosSpec& spec, bool data_sharing, EndpointQos& qos) {
  qos.reliability().kind = spec.reliability == Reliability::kReliable ? dds::RELIABLE_RELIABILITY_QOS
                                                                       : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = spec.durability == Durability::kTransientLocal ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                         : dds::VOLATILE_DURABILITY_QOS;
  const bool keep_all = spec.history == History::kKeepAll;
  qos.history().kind = keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = spec.depth;
  qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = duration_or_infinite(spec.liveliness_lease);
  // Fast DDS insists the assertion period is shorter than the lease.
  qos.liveliness().announcement_period = duration_or_infinite(spec.liveliness_lease * 2 / 5);
  // 0 means unlimited in Fast DDS as in QosSpec; the defaults (10 instances,
  // 5000 samples) would make the 11th instance's write fail.
  qos.resource_limits().max_instances = spec.max_instances;
  qos.resource_limits().max_samples = spec.max_samples;
  qos.resource_limits().max_samples_per_instance = keep_all ? spec.max_samples : spec.depth;
  if (spec.max_samples > 0 && qos.resource_limits().allocated_samples > spec.max_samples) {
    qos.resource_limits().allocated_samples = spec.max_samples;
  }
  // AUTO falls back to the transport for keyed or unbounded types (ON would
  // refuse keyed types); OFF sends every sample through the transports of
  // the profile (docs/performance.md measures both).
  if (data_sharing) {
    qos.data_sharing().automatic();
  } else {
    qos.data_sharing().off();
  }
}
template void apply_qos(const QosSpec&, bool, dds::DataWriterQos&);
template void apply_qos(const QosSpec&, bool, dds::DataReaderQos&);

bool data_sharing_from_environment() {
  const char* v = std::getenv("MVIP_FASTDDS_DATA_SHARING");
  const std::string value = v == nullptr ? "" : v;
  if (value.empty() || value == "auto") return true;
  if (value == "off") return false;
  throw BusError("MVIP_FASTDDS_DATA_SHARING='" + value + "': valid values are auto, off");
}

FastCore::FastCore(const ParticipantConfig& c, const dds::DomainParticipantQos& confined) : config(c) {
  dds::DomainParticipantQos qos = confined;
  qos.name(config.name);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  participant = factory->create_participant(config.domain_id, qos);
  if (participant == nullptr) {
    throw BusError("Fast DDS refused to create participant '" + config.name + "' on domain " +
                   std::to_string(config.domain_id));
  }
  dds::PublisherQos pub_qos;
  dds::SubscriberQos sub_qos;
  set_partitions(config, pub_qos);
  set_partitions(config, sub_qos);
  publisher = participant->create_publisher(pub_qos);
  subscriber = participant->create_subscriber(sub_qos);
  if (publisher == nullptr || subscriber == nullptr) {
    participant->delete_contained_entities();
    factory->delete_participant(participant);
    throw BusError("Fast DDS refused the publisher/subscriber of participant '" + config.name + "'");
  }
  std::array<std::uint8_t, 12> prefix{};
  const auto& guid_prefix = participant->guid().guidPrefix;
  std::copy(std::begin(guid_prefix.value), std::end(guid_prefix.value), prefix.begin());
  shm_prefix = shm::guid_prefix_text(prefix);
  shm::register_own(shm_prefix);
}

// Fast DDS removes the data-sharing segments of the endpoints it deletes
// (measured); release_own sweeps whatever is left of the prefix and stops
// watching it for the other exit paths (shm_files.hpp).
FastCore::~FastCore() {
  participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  shm::release_own(shm_prefix);
}

dds::Topic* FastCore::topic(const TopicSpec& spec, dds::TypeSupport type) {
  const std::string name(spec.name);
  if (type.get_type_name() != spec.type_name) {
    throw BusError("topic " + name + ": generated Fast DDS type is named '" + type.get_type_name() +
                   "' but the catalogue says '" + std::string(spec.type_name) + "'");
  }
  std::lock_guard lock(mutex);
  if (auto* existing = participant->lookup_topicdescription(name)) {
    return static_cast<dds::Topic*>(existing);  // only this class creates topics, all of them Topic
  }
  if (participant->find_type(type.get_type_name()).empty() &&
      type.register_type(participant) != ReturnCode::RETCODE_OK) {
    throw BusError("topic " + name + ": Fast DDS refused to register type " + type.get_type_name());
  }
  auto* topic = participant->create_topic(name, type.get_type_name(), dds::TopicQos());
  if (topic == nullptr) throw BusError("topic " + name + ": Fast DDS refused to create it");
  return topic;
}

}  // namespace mvip::bus::fast

namespace mvip::bus::detail {

std::unique_ptr<Participant> create_fastdds_participant(const ParticipantConfig& config) {
  auto qos = fast::confined_participant_qos(config);
  if (config.security) {
    for (auto& [name, value] : fastdds_security_properties(checked_security_files(config))) {
      qos.properties().properties().emplace_back(name, value);
    }
  }
  return std::make_unique<fast::FastParticipant>(std::make_shared<fast::FastCore>(config, qos));
}

}  // namespace mvip::bus::detail
