// Entry points of the two backends; only create_participant() calls them.
#pragma once

#include <memory>

#include "mvip/bus/participant.hpp"

namespace mvip::bus::detail {

// Each checks confinement first and throws ConfinementError when the
// configuration could let the participant announce itself off the
// configured interfaces.
std::unique_ptr<Participant> create_fastdds_participant(const ParticipantConfig& config);
std::unique_ptr<Participant> create_cyclone_participant(const ParticipantConfig& config);

}  // namespace mvip::bus::detail
