#include "mvip/bus/detail/backends.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::bus {

std::unique_ptr<Participant> create_participant(const ParticipantConfig& config) {
  switch (config.stack) {
    case Stack::kFastDds: return detail::create_fastdds_participant(config);
    case Stack::kCyclone: return detail::create_cyclone_participant(config);
  }
  throw BusError("create_participant: unknown stack");
}

}  // namespace mvip::bus
