// Confinement check of a Cyclone DDS configuration (bus.md, hard rule):
// Cyclone falls back to multicast on every interface when it is given no
// configuration, and a <Domain> whose Id does not match is silently ignored,
// so the bus reads the configuration itself, checks it, and hands Cyclone
// exactly the text it checked.
#pragma once

#include <cstdint>
#include <string>

namespace mvip::bus::cyclone {

// `uri` is ParticipantConfig::cyclone_uri: "file://path", a plain path, or
// inline XML starting with '<'. Returns the XML text to pass to
// dds_create_domain(). Throws ConfinementError naming the source and the
// problem when the configuration is missing, malformed or not confined
// (AllowMulticast must be false, at least one explicit NetworkInterface and
// one discovery Peer in a <Domain> that applies to `domain_id`).
std::string load_confined_config(const std::string& uri, std::uint32_t domain_id);

}  // namespace mvip::bus::cyclone
