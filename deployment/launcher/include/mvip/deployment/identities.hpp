// The DDS Security identities a run of a descriptor needs (docs/security.md),
// for mvip-launch (which makes or finds them before starting anything) and
// `mvip-pki init`.
#pragma once

#include <optional>

#include "mvip/deployment/descriptor.hpp"
#include "mvip/pki/pki.hpp"

namespace mvip::deployment {

// The participant name a process has on the bus: its component's name, or
// the process name when it co-locates several (mvip-host).
std::string participant_name(const ProcessSpec& spec);

// The replay identity's only domain.
std::uint32_t replay_domain(const Descriptor& d, std::optional<std::uint32_t> domain_override);

// One identity per process (the roles of its components, its partition's
// domain, or `domain_override`), and the ground segment's: "console" (role
// ground) and "recorder" on every flight domain, "replay" on the replay
// domain only.
pki::PkiSpec identities_for(const Descriptor& d, std::optional<std::uint32_t> domain_override);

}  // namespace mvip::deployment
