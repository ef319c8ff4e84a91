#include "mvip/bus/detail/backends.hpp"
namespace mvip::bus::detail {
std::unique_ptr<Participant> create_fastdds_participant(const ParticipantConfig&) { throw BusError("fastdds backend not built yet"); }
}
