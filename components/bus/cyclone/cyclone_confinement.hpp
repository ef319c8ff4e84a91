// Confinement check of a Cyclone DDS configuration (bus.md, hard rule):
// Cyclone falls back to multicast on every interface when it is given no
// configuration, and a <Domain> whose Id does not match is silently ignored,
// so the bus reads the configuration itself, checks it, and hands Cyclone
// exactly the text it checked.
#pragma once

#include <cstdint>
#include <string>

namespace mvip::bus::cyclone {

struct CheckedConfig {
  std::string xml;            // exactly what was checked: pass it to dds_create_domain()
  std::string source;         // for messages: the file, or "(inline XML)"
  bool shared_memory = false;  // SharedMemory/Enable true: iceoryx, needs RouDi
};

// `uri` is ParticipantConfig::cyclone_uri: "file://path", a plain path, or
// inline XML starting with '<'. Throws ConfinementError naming the source and
// the problem when the configuration is missing, malformed or not confined
// (AllowMulticast must be false, at least one explicit NetworkInterface and
// one discovery Peer in a <Domain> that applies to `domain_id`). Shared
// memory is accepted on top of that, never instead of it.
CheckedConfig load_confined_config(const std::string& uri, std::uint32_t domain_id);

// Throws BusError when no iceoryx RouDi daemon answers on this host: Cyclone
// would otherwise wait for one (iceoryx's runtime registration) instead of
// failing. `source` names the configuration in the message.
void require_roudi(const std::string& source);

}  // namespace mvip::bus::cyclone
