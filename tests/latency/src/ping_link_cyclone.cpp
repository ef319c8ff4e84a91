// The bare Cyclone DDS baseline: the dds_* C API directly on the generated
// mvip_CoilCurrents, in a domain created from the checked loopback XML (the
// same check the Cyclone backend makes), with the control_loop QoS policies.
#include <dds/dds.h>

#include <string>

#include "coil_currents.h"
#include "mvip/bus/detail/confinement.hpp"
#include "mvip/bus/participant.hpp"
#include "mvip/bus/qos.hpp"
#include "ping_link.hpp"

namespace mvip::latency {

namespace {

dds_entity_t checked(dds_entity_t e, const char* what) {
  if (e < 0) throw bus::BusError(std::string("bare Cyclone DDS: ") + what + " failed: " + dds_strretcode(e));
  return e;
}

dds_qos_t* control_loop_qos() {
  const bus::QosSpec spec = bus::qos_for(bus::QosProfile::kControlLoop);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, spec.reliability == bus::Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                          : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, spec.depth);
  return q;
}

class CycloneBareLink final : public PingLink {
 public:
  CycloneBareLink(const bus::ParticipantConfig& config, Role role) {
    const std::string xml = bus::detail::confined_cyclone_config(config);  // refuses unconfined
    domain_ = checked(dds_create_domain(config.domain_id, xml.c_str()), "dds_create_domain");
    try {
      create_entities(config.domain_id, role);
    } catch (...) {
      dds_delete(domain_);
      throw;
    }
  }
  ~CycloneBareLink() override { dds_delete(domain_); }  // deletes every entity in it

  bool wait_for_peer(std::chrono::milliseconds timeout) override {
    return bus::detail::poll_until([this] {
      dds_publication_matched_status_t pub{};
      dds_subscription_matched_status_t sub{};
      dds_get_publication_matched_status(writer_, &pub);
      dds_get_subscription_matched_status(reader_, &sub);
      return pub.current_count >= 1 && sub.current_count >= 1;
    }, timeout);
  }

  void send(const Ping& ping) override {
    sample_.seq = ping.seq;
    sample_.stamp_ns = ping.stamp_ns;
    checked(dds_write(writer_, &sample_), "dds_write");
  }

  std::optional<Ping> receive(std::chrono::nanoseconds timeout) override {
    if (auto ping = take_valid()) return ping;
    if (timeout.count() <= 0) return std::nullopt;
    if (checked(dds_waitset_wait(waitset_, nullptr, 0, timeout.count()), "dds_waitset_wait") <= 0) return std::nullopt;
    return take_valid();
  }

 private:
  void create_entities(std::uint32_t domain_id, Role role) {
    participant_ = checked(dds_create_participant(domain_id, nullptr, nullptr), "dds_create_participant");
    const dds_entity_t ping = checked(dds_create_topic(participant_, &mvip_CoilCurrents_desc, kPingTopic, nullptr, nullptr), "dds_create_topic");
    const dds_entity_t pong = checked(dds_create_topic(participant_, &mvip_CoilCurrents_desc, kPongTopic, nullptr, nullptr), "dds_create_topic");
    dds_qos_t* qos = control_loop_qos();
    writer_ = dds_create_writer(participant_, role == Role::kPinger ? ping : pong, qos, nullptr);
    reader_ = dds_create_reader(participant_, role == Role::kPinger ? pong : ping, qos, nullptr);
    dds_delete_qos(qos);
    checked(writer_, "dds_create_writer");
    checked(reader_, "dds_create_reader");
    waitset_ = checked(dds_create_waitset(participant_), "dds_create_waitset");
    const dds_entity_t condition = checked(dds_create_readcondition(reader_, DDS_ANY_STATE), "dds_create_readcondition");
    checked(dds_waitset_attach(waitset_, condition, 0), "dds_waitset_attach");
  }

  std::optional<Ping> take_valid() {
    void* buffer[1] = {&received_};
    dds_sample_info_t info[1];
    while (checked(dds_take(reader_, buffer, info, 1, 1), "dds_take") > 0) {
      if (info[0].valid_data) return Ping{received_.seq, received_.stamp_ns};
    }
    return std::nullopt;
  }

  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t writer_ = 0;
  dds_entity_t reader_ = 0;
  dds_entity_t waitset_ = 0;
  mvip_CoilCurrents sample_{};
  mvip_CoilCurrents received_{};
};

}  // namespace

std::unique_ptr<PingLink> make_bare_cyclone_link(const bus::ParticipantConfig& config, Role role) {
  return std::make_unique<CycloneBareLink>(config, role);
}

}  // namespace mvip::latency
