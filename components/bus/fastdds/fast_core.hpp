// Private to the Fast DDS backend: the DDS entities a participant owns and
// the participant class itself. Endpoints hold a shared_ptr<FastCore>, so a
// writer or reader that outlives its Participant object still has a live
// DomainParticipant underneath (the last owner tears it down).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <memory>
#include <mutex>
#include <string>

#include "mvip/bus/participant.hpp"

namespace mvip::bus::fast {

namespace dds = eprosima::fastdds::dds;

// Loads config.fastdds_profile_file, takes the participant QoS of
// config.fastdds_profile_name and proves it is confined; throws
// ConfinementError naming the file and the problem otherwise.
dds::DomainParticipantQos confined_participant_qos(const ParticipantConfig& config);

// Data-sharing delivery AUTO (true, the default) or OFF, from
// MVIP_FASTDDS_DATA_SHARING (auto | off); throws BusError on another value.
bool data_sharing_from_environment();

// The single QosSpec -> Fast DDS translation, for writers and readers alike
// (instantiated for DataWriterQos and DataReaderQos in fast_participant.cpp).
template <class EndpointQos>
void apply_qos(const QosSpec& spec, bool data_sharing, EndpointQos& qos);

struct FastCore {
  FastCore(const ParticipantConfig& config, const dds::DomainParticipantQos& qos);
  ~FastCore();
  FastCore(const FastCore&) = delete;
  FastCore& operator=(const FastCore&) = delete;

  // Registers the type (once) and returns the topic `spec` names, creating it
  // on first use. Throws BusError when the generated type name differs from
  // the catalogue's (Cyclone would then never match).
  dds::Topic* topic(const TopicSpec& spec, dds::TypeSupport type);

  ParticipantConfig config;
  bool data_sharing = data_sharing_from_environment();
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  std::mutex mutex;  // guards topic creation and entity deletion
  std::string shm_prefix;  // the GUID prefix its /dev/shm files are named after
};

class FastParticipant final : public Participant {
 public:
  explicit FastParticipant(std::shared_ptr<FastCore> core) : core_(std::move(core)) {}
  Stack stack() const override { return Stack::kFastDds; }
  const ParticipantConfig& config() const override { return core_->config; }

 protected:
#define MVIP_FAST_DECLARE_FACTORIES(T, FIELDS)                                              \
  std::unique_ptr<Writer<msg::T>> make_writer(const TopicSpec&, TypeTag<msg::T>) override; \
  std::unique_ptr<Reader<msg::T>> make_reader(const TopicSpec&, TypeTag<msg::T>) override;
  MVIP_MESSAGE_TYPES(MVIP_FAST_DECLARE_FACTORIES)
#undef MVIP_FAST_DECLARE_FACTORIES

 private:
  std::shared_ptr<FastCore> core_;
};

}  // namespace mvip::bus::fast
