#include "cyclone_participant.hpp"

#include <map>
#include <mutex>

#include "cyclone_confinement.hpp"
#include "mvip/bus/detail/backends.hpp"
#include "mvip/bus/security.hpp"

namespace mvip::bus {

namespace cyclone {

namespace {

// Cyclone allows one domain object per id in a process; every participant
// on that id shares it. The first participant creates it from its (checked)
// configuration, the last one deletes it.
struct DomainUse {
  dds_entity_t handle = 0;
  std::string xml;
  int participants = 0;
  std::string identity;  // the first participant's certificate ("" without security)
};
std::mutex g_domains_mutex;
std::map<std::uint32_t, DomainUse> g_domains;

// Cyclone 0.10 applies the security of a domain's first participant in a
// process to the others (measured: a second participant with its own
// identity had its writers refused, one without security was refused): so
// one identity per domain and process, refused clearly otherwise.
void acquire_domain(std::uint32_t id, const std::string& xml, const std::string& identity) {
  std::lock_guard lock(g_domains_mutex);
  auto it = g_domains.find(id);
  if (it != g_domains.end()) {
    if (it->second.xml != xml) {
      throw BusError("Cyclone DDS domain " + std::to_string(id) +
                     " already exists in this process with a different configuration; one configuration per domain");
    }
    if (it->second.identity != identity) {
      throw SecurityError("Cyclone DDS domain " + std::to_string(id) + " already has a participant of identity '" +
                          it->second.identity + "' in this process; Cyclone DDS 0.10 gives every participant of a "
                          "domain in one process the first one's security, so '" + identity +
                          "' needs a process of its own");
    }
    ++it->second.participants;
    return;
  }
  const dds_entity_t domain = dds_create_domain(id, xml.c_str());
  if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) {
    // Created behind the bus's back (e.g. an implicit domain from CYCLONEDDS_URI): unchecked.
    throw ConfinementError("Cyclone DDS domain " + std::to_string(id) +
                           " was created outside the bus in this process; its configuration is unchecked");
  }
  check(domain, "dds_create_domain", std::to_string(id));
  g_domains[id] = DomainUse{domain, xml, 1, identity};
}

void release_domain(std::uint32_t id) {
  std::lock_guard lock(g_domains_mutex);
  auto it = g_domains.find(id);
  if (it == g_domains.end() || --it->second.participants > 0) return;
  dds_delete(it->second.handle);
  g_domains.erase(it);
}

using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;

QosPtr partition_qos(const std::vector<std::string>& partitions) {
  QosPtr qos(dds_create_qos(), &dds_delete_qos);
  if (partitions.empty()) return qos;
  std::vector<const char*> names;
  for (const auto& p : partitions) names.push_back(p.c_str());
  dds_qset_partition(qos.get(), static_cast<uint32_t>(names.size()), names.data());
  return qos;
}

}  // namespace

dds_return_t check(dds_return_t rc, std::string_view what, std::string_view subject) {
  if (rc >= 0) return rc;
  std::string message = "Cyclone DDS: " + std::string(what);
  if (!subject.empty()) message += "(" + std::string(subject) + ")";
  throw BusError(message + " failed: " + dds_strretcode(rc));
}

dds_qos_t* make_qos(const QosSpec& s) {
  dds_qos_t* q = dds_create_qos();
  const auto ns_or_infinite = [](std::chrono::nanoseconds d) { return d.count() > 0 ? d.count() : DDS_INFINITY; };
  const auto unlimited_if_zero = [](std::int32_t n) { return n > 0 ? n : DDS_LENGTH_UNLIMITED; };
  dds_qset_reliability(q, s.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q, s.durability == Durability::kTransientLocal ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  const auto history = s.history == History::kKeepAll ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST;
  dds_qset_history(q, history, s.depth);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, ns_or_infinite(s.liveliness_lease));
  const std::int32_t max_samples = unlimited_if_zero(s.max_samples);
  const std::int32_t max_instances = unlimited_if_zero(s.max_instances);
  dds_qset_resource_limits(q, max_samples, max_instances, DDS_LENGTH_UNLIMITED);
  // Cyclone sizes a writer's transient-local history from durability_service,
  // not from history: mirror history so a late joiner gets `depth` per instance.
  dds_qset_durability_service(q, 0, history, s.depth, max_samples, max_instances, DDS_LENGTH_UNLIMITED);
  return q;
}

CycloneParticipant::CycloneParticipant(const ParticipantConfig& config) : config_(config) {
  const CheckedConfig checked = load_confined_config(config.cyclone_uri, config.domain_id);
  // Security goes in the participant's QoS; Cyclone allows one identity per
  // domain and process (acquire_domain), co-located components share one
  // participant anyway.
  std::vector<std::pair<std::string, std::string>> security;
  std::string identity;
  if (config.security) {
    const SecurityFiles files = checked_security_files(config);
    identity = files.certificate;
    security = cyclone_security_properties(files);
  }
  if (checked.shared_memory) require_roudi(checked.source);
  acquire_domain(config.domain_id, checked.xml, identity);
  try {
    QosPtr qos(dds_create_qos(), &dds_delete_qos);
    if (!config.name.empty()) dds_qset_entity_name(qos.get(), config.name.c_str());
    for (const auto& [name, value] : security) dds_qset_prop(qos.get(), name.c_str(), value.c_str());
    participant_ = check(dds_create_participant(config.domain_id, qos.get(), nullptr), "dds_create_participant");
    const QosPtr parts = partition_qos(config.partitions);
    publisher_ = check(dds_create_publisher(participant_, parts.get(), nullptr), "dds_create_publisher");
    subscriber_ = check(dds_create_subscriber(participant_, parts.get(), nullptr), "dds_create_subscriber");
  } catch (...) {
    if (participant_ > 0) dds_delete(participant_);
    release_domain(config.domain_id);
    throw;
  }
}

CycloneParticipant::~CycloneParticipant() {
  // Deletes publisher, subscriber and any endpoint still alive (their own
  // later dds_delete then fails harmlessly on the stale handle).
  dds_delete(participant_);
  release_domain(config_.domain_id);
}

}  // namespace cyclone

namespace detail {
std::unique_ptr<Participant> create_cyclone_participant(const ParticipantConfig& config) {
  return std::make_unique<cyclone::CycloneParticipant>(config);
}
}  // namespace detail

}  // namespace mvip::bus
