// Endpoint factories of CycloneParticipant for every message type.
#include "cyclone_endpoints.hpp"

namespace mvip::bus::cyclone {

#define MVIP_CYCLONE_DEFINE_FACTORIES(T, FIELDS)                                                              \
  std::unique_ptr<Writer<msg::T>> CycloneParticipant::make_writer(const TopicSpec& spec, TypeTag<msg::T>) {   \
    return std::make_unique<CycloneWriter<msg::T, mvip_##T>>(participant_, publisher_, spec);                 \
  }                                                                                                           \
  std::unique_ptr<Reader<msg::T>> CycloneParticipant::make_reader(const TopicSpec& spec, TypeTag<msg::T>) {   \
    return std::make_unique<CycloneReader<msg::T, mvip_##T>>(participant_, subscriber_, spec);                \
  }
MVIP_MESSAGE_TYPES(MVIP_CYCLONE_DEFINE_FACTORIES)
#undef MVIP_CYCLONE_DEFINE_FACTORIES

}  // namespace mvip::bus::cyclone
