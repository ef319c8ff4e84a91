// The DDS configuration of a networked computer, written by the launcher
// from the descriptor: unicast only, bound to the computer's own address,
// discovery peers = every computer's address. Both pass the bus's
// confinement checks (components/bus/*/..._confinement.cpp).
#pragma once

#include <string>
#include <vector>

#include "mvip/deployment/descriptor.hpp"

namespace mvip::deployment {

// Fast DDS profile "mvip_participant": UDPv4 whitelisted to self.address,
// builtin transports off, initial peers = `peers`; with `shared_memory` the
// SHM transport too (and no default locator list, so each transport
// announces its own).
std::string fastdds_profile_xml(const Computer& self, const std::vector<std::string>& peers,
                                bool shared_memory = false);
// Cyclone: NetworkInterface address = self.address, AllowMulticast false,
// Peers = `peers`; with `shared_memory` SharedMemory (iceoryx) enabled too.
std::string cyclone_config_xml(const Computer& self, const std::vector<std::string>& peers,
                               bool shared_memory = false);

// `fastdds_xml` with <library_settings> intraprocess_delivery OFF (co-located nodes).
std::string without_intraprocess_delivery(const std::string& fastdds_xml);

// Every networked computer's address, in descriptor order.
std::vector<std::string> peer_addresses(const Descriptor& descriptor);

}  // namespace mvip::deployment
