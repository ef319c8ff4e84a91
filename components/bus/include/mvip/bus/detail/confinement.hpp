// The backends' confinement checks, for the one tool that must create a
// vendor participant without the seam (mvip-latency's bare-DDS baseline) and
// still obey the network rule. Nothing else should need this header: every
// other participant comes from create_participant(), which runs these checks.
#pragma once

#include <string>

#include "mvip/bus/participant_config.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace mvip::bus::detail {

// The participant QoS of config.fastdds_profile_name in config.fastdds_profile_file,
// after the same checks the Fast DDS backend makes; throws ConfinementError
// otherwise. Create the vendor participant from exactly this QoS.
eprosima::fastdds::dds::DomainParticipantQos confined_fastdds_participant_qos(const ParticipantConfig& config);

// Fast DDS data-sharing delivery as the backend sets it: AUTO (true) unless
// MVIP_FASTDDS_DATA_SHARING=off; throws BusError on another value.
bool fastdds_data_sharing();

// The checked Cyclone XML of config.cyclone_uri for config.domain_id, to pass
// to dds_create_domain() before creating the participant; throws
// ConfinementError like the Cyclone backend.
std::string confined_cyclone_config(const ParticipantConfig& config);

}  // namespace mvip::bus::detail
