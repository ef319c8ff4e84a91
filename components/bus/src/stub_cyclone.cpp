#include "mvip/bus/detail/backends.hpp"
namespace mvip::bus::detail {
std::unique_ptr<Participant> create_cyclone_participant(const ParticipantConfig&) { throw BusError("cyclone backend not built yet"); }
}
