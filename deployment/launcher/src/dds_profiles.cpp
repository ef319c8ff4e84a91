#include "mvip/deployment/dds_profiles.hpp"

namespace mvip::deployment {
namespace {

std::string udp_locator(const std::string& address) {
  return "<locator><udpv4><address>" + address + "</address></udpv4></locator>";
}

}  // namespace

std::string without_intraprocess_delivery(const std::string& xml) {
  const auto at = xml.find("<profiles>");
  if (at == std::string::npos) return xml;
  return xml.substr(0, at) + "<library_settings><intraprocess_delivery>OFF</intraprocess_delivery></library_settings>\n  " +
         xml.substr(at);
}

std::vector<std::string> peer_addresses(const Descriptor& d) {
  std::vector<std::string> out;
  for (const auto& c : d.computers) {
    if (!c.loopback()) out.push_back(c.address);
  }
  return out;
}

std::string fastdds_profile_xml(const Computer& self, const std::vector<std::string>& peers, bool shared_memory) {
  const std::string shm_descriptor =
      shared_memory ? "      <transport_descriptor><transport_id>mvip_shm</transport_id><type>SHM</type></transport_descriptor>\n"
                    : "";
  const std::string shm_id = shared_memory ? "<transport_id>mvip_shm</transport_id>" : "";
  const std::string default_locators =
      shared_memory ? "" : "        <defaultUnicastLocatorList>" + udp_locator(self.address) + "</defaultUnicastLocatorList>\n";
  std::string initial_peers;
  for (const auto& p : peers) initial_peers += "          " + udp_locator(p) + "\n";
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
         "<!-- written by mvip-launch for computer " + self.name + " (" + self.interface + "): unicast on " +
         self.address + " only -->\n"
         "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
         "  <profiles>\n"
         "    <transport_descriptors>\n" + shm_descriptor +
         "      <transport_descriptor>\n"
         "        <transport_id>mvip_udp_confined</transport_id>\n"
         "        <type>UDPv4</type>\n"
         "        <interfaceWhiteList><address>" + self.address + "</address></interfaceWhiteList>\n"
         "        <maxInitialPeersRange>32</maxInitialPeersRange>\n"
         "      </transport_descriptor>\n"
         "    </transport_descriptors>\n"
         "    <participant profile_name=\"mvip_participant\">\n"
         "      <rtps>\n"
         "        <useBuiltinTransports>false</useBuiltinTransports>\n"
         "        <userTransports>" + shm_id + "<transport_id>mvip_udp_confined</transport_id></userTransports>\n"
         "        <builtin>\n"
         "          <metatrafficUnicastLocatorList>" + udp_locator(self.address) + "</metatrafficUnicastLocatorList>\n"
         "          <initialPeersList>\n" + initial_peers + "          </initialPeersList>\n"
         "        </builtin>\n" + default_locators +
         "      </rtps>\n"
         "    </participant>\n"
         "  </profiles>\n"
         "</dds>\n";
}

std::string cyclone_config_xml(const Computer& self, const std::vector<std::string>& peers, bool shared_memory) {
  std::string peer_list;
  for (const auto& p : peers) peer_list += "        <Peer address=\"" + p + "\" />\n";
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
         "<!-- written by mvip-launch for computer " + self.name + " (" + self.interface + "): unicast on " +
         self.address + " only -->\n"
         "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
         "  <Domain Id=\"any\">\n"
         "    <General>\n"
         "      <Interfaces><NetworkInterface address=\"" + self.address + "\" /></Interfaces>\n"
         "      <AllowMulticast>false</AllowMulticast>\n"
         "    </General>\n"
         "    <Discovery>\n"
         "      <ParticipantIndex>auto</ParticipantIndex>\n"
         "      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>\n"
         "      <Peers>\n" + peer_list + "      </Peers>\n"
         "    </Discovery>\n"
         "    <Internal><GenerateKeyhash>true</GenerateKeyhash></Internal>\n" +
         (shared_memory ? "    <SharedMemory><Enable>true</Enable><LogLevel>warn</LogLevel></SharedMemory>\n" : "") +
         "  </Domain>\n"
         "</CycloneDDS>\n";
}

}  // namespace mvip::deployment
