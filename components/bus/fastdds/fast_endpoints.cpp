// The endpoint factories of FastParticipant: one writer and one reader
// instantiation per message type, generated from MVIP_MESSAGE_TYPES.
#include "calibrationPubSubTypes.h"
#include "coil_currentsPubSubTypes.h"
#include "commonPubSubTypes.h"
#include "health_statusPubSubTypes.h"
#include "modePubSubTypes.h"
#include "sensor_framePubSubTypes.h"
#include "state_estimatePubSubTypes.h"
#include "telemetryPubSubTypes.h"
#include "wrench_commandPubSubTypes.h"
// generated headers first: the conversions below name their classes
#include "fast_wire.hpp"
#include "fast_endpoints.hpp"

namespace mvip::bus::fast {

#define MVIP_FAST_DEFINE_FACTORIES(T, FIELDS)                                                           \
  std::unique_ptr<Writer<msg::T>> FastParticipant::make_writer(const TopicSpec& spec, TypeTag<msg::T>) { \
    return std::make_unique<FastWriter<msg::T, ::mvip::T, ::mvip::T##PubSubType>>(core_, spec);       \
  }                                                                                                     \
  std::unique_ptr<Reader<msg::T>> FastParticipant::make_reader(const TopicSpec& spec, TypeTag<msg::T>) { \
    return std::make_unique<FastReader<msg::T, ::mvip::T, ::mvip::T##PubSubType>>(core_, spec);       \
  }
MVIP_MESSAGE_TYPES(MVIP_FAST_DEFINE_FACTORIES)
#undef MVIP_FAST_DEFINE_FACTORIES

}  // namespace mvip::bus::fast
