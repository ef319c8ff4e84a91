// The command history from a telemetry archive (mvip-record): every
// CommandAck stage recorded, in the order it was received — where the bus
// only still holds the last stages of each command, the archive holds them all.
#pragma once

#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"

namespace mvip::ground {

// Throws archive::ArchiveError naming the file and the problem (missing,
// not an archive, corrupt sample); opens the archive read-only.
std::vector<msg::CommandAck> acks_from_archive(const std::string& path);

}  // namespace mvip::ground
