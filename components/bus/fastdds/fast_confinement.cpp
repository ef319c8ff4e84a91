// Fast DDS fails open: a missing or malformed profile only logs an error and
// the participant falls back to builtin transports (multicast on every
// interface). So the backend proves confinement on the QoS it will actually
// use, and refuses otherwise.
//
// Other profile files (FASTRTPS_DEFAULT_PROFILES_FILE, DEFAULT_FASTRTPS_PROFILES.xml
// in the working directory) cannot weaken this: Fast DDS loads them at the
// first create_participant(), after our file, and refuses their duplicates
// of our profile names (measured); their is_default_profile entries change
// only factory/publisher/subscriber defaults, which this backend never uses
// (endpoint, topic, publisher and subscriber QoS are built from
// default-constructed objects, and the participant QoS checked below is the
// one used).
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/SocketTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <filesystem>
#include <set>
#include <string>

#include "fast_core.hpp"
#include "mvip/bus/detail/confinement.hpp"

namespace mvip::bus::fast {

namespace {

[[noreturn]] void refuse(const ParticipantConfig& c, const std::string& what) {
  throw ConfinementError("Fast DDS profile file '" + c.fastdds_profile_file + "': " + what +
                         "; refusing to create participant '" + c.name + "'");
}

// Environment settings with which Fast DDS 2.9 adds discovery peers of its
// own choosing behind the profile's back.
void check_environment(const ParticipantConfig& c) {
  for (const char* var : {"ROS_DISCOVERY_SERVER", "FASTDDS_ENVIRONMENT_FILE"}) {
    const char* v = std::getenv(var);
    if (v != nullptr && *v != '\0') {
      refuse(c, std::string("environment variable ") + var + "='" + v +
                    "' would make Fast DDS add discovery peers the profile does not name; unset it");
    }
  }
}

void load_profile_file(const ParticipantConfig& c) {
  std::error_code ec;
  if (c.fastdds_profile_file.empty()) refuse(c, "no profile file configured (MVIP_FASTDDS_PROFILE)");
  if (!std::filesystem::is_regular_file(c.fastdds_profile_file, ec)) refuse(c, "file does not exist");
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(c.fastdds_profile_file) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    refuse(c, "not a valid Fast DDS XML profile file (malformed XML or unknown element; Fast DDS logged the cause)");
  }
}

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastdds::rtps::LocatorList;

// Shared memory (SHM transport, and data sharing, which needs no transport)
// never leaves the host, so it is confined by nature. A socket transport is
// confined by its whitelist. Every profile keeps a whitelisted UDPv4
// transport: discovery runs over it, and Cyclone DDS ignores Fast's SHM
// locators, so without UDP no Cyclone participant could reach this one.
// Returns the whitelisted addresses.
std::set<std::string> check_transports(const ParticipantConfig& c, const dds::DomainParticipantQos& qos) {
  const auto& transport = qos.transport();
  const std::string profile = "profile '" + c.fastdds_profile_name + "'";
  if (transport.use_builtin_transports) {
    refuse(c, profile + " leaves useBuiltinTransports true (builtin UDP announces on every interface "
                        "by multicast); set it false and name a whitelisted userTransport");
  }
  if (transport.user_transports.empty()) refuse(c, profile + " names no userTransports");
  std::set<std::string> whitelist;
  bool udp = false;
  for (const auto& descriptor : transport.user_transports) {
    if (std::dynamic_pointer_cast<rtps::SharedMemTransportDescriptor>(descriptor)) continue;
    auto socket = std::dynamic_pointer_cast<rtps::SocketTransportDescriptor>(descriptor);
    if (!socket) refuse(c, profile + " has a transport that is neither UDP/TCP nor SHM; only those are checked");
    if (socket->interfaceWhiteList.empty()) {
      refuse(c, profile + " has a UDP/TCP transport with an empty interfaceWhiteList "
                          "(it would bind every interface); whitelist the interfaces to use, e.g. 127.0.0.1");
    }
    whitelist.insert(socket->interfaceWhiteList.begin(), socket->interfaceWhiteList.end());
    udp = udp || std::dynamic_pointer_cast<rtps::UDPv4TransportDescriptor>(descriptor) != nullptr;
  }
  if (!udp) {
    refuse(c, profile + " has no whitelisted UDPv4 transport: discovery and every Cyclone DDS peer (which ignores "
                        "Fast DDS's SHM locators) need one; keep UDPv4 on 127.0.0.1 next to SHM");
  }
  return whitelist;
}

// Multicast reaches whatever listens on the group; a unicast locator the
// whitelist does not hold would be announced to peers but never bound.
void check_locators(const ParticipantConfig& c, const dds::DomainParticipantQos& qos,
                    const std::set<std::string>& whitelist) {
  const auto& wire = qos.wire_protocol();
  const std::string profile = "profile '" + c.fastdds_profile_name + "'";
  if (!wire.builtin.metatrafficMulticastLocatorList.empty() || !wire.default_multicast_locator_list.empty()) {
    refuse(c, profile + " has a multicast locator list; the project's DDS is unicast only");
  }
  for (const LocatorList* list : {&wire.builtin.metatrafficUnicastLocatorList, &wire.default_unicast_locator_list}) {
    for (const Locator_t& locator : *list) {
      if (locator.kind == LOCATOR_KIND_SHM) continue;
      const std::string address = IPLocator::ip_to_string(locator);
      if (locator.kind != LOCATOR_KIND_UDPv4 || whitelist.count(address) == 0) {
        refuse(c, profile + " has a unicast locator " + address + " that is not a whitelisted UDPv4 address");
      }
    }
  }
}

}  // namespace

dds::DomainParticipantQos confined_participant_qos(const ParticipantConfig& config) {
  check_environment(config);
  load_profile_file(config);
  dds::DomainParticipantQos qos;
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->get_participant_qos_from_profile(config.fastdds_profile_name, qos) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    refuse(config, "no participant profile named '" + config.fastdds_profile_name +
                       "' (MVIP_FASTDDS_PROFILE_NAME) among the loaded profiles");
  }
  check_locators(config, qos, check_transports(config, qos));
  return qos;
}

}  // namespace mvip::bus::fast

namespace mvip::bus::detail {
eprosima::fastdds::dds::DomainParticipantQos confined_fastdds_participant_qos(const ParticipantConfig& config) {
  return fast::confined_participant_qos(config);
}
bool fastdds_data_sharing() { return fast::data_sharing_from_environment(); }
}  // namespace mvip::bus::detail
