// The Cyclone DDS participant: one DDS participant with one publisher and
// one subscriber carrying the configured partitions. Endpoint factories are
// defined in cyclone_endpoints.cpp.
#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mvip/bus/participant.hpp"

namespace mvip::bus::cyclone {

// QosSpec -> Cyclone QoS, the one translation for this stack. The caller
// owns the result (dds_delete_qos).
dds_qos_t* make_qos(const QosSpec& spec);

// Throws BusError naming `what` (and `subject`) when `rc` is a Cyclone error
// code. string_view, so the success path of a write allocates nothing.
dds_return_t check(dds_return_t rc, std::string_view what, std::string_view subject = {});

class CycloneParticipant final : public Participant {
 public:
  explicit CycloneParticipant(const ParticipantConfig& config);
  ~CycloneParticipant() override;
  CycloneParticipant(const CycloneParticipant&) = delete;
  CycloneParticipant& operator=(const CycloneParticipant&) = delete;

  Stack stack() const override { return Stack::kCyclone; }
  const ParticipantConfig& config() const override { return config_; }

 protected:
#define MVIP_CYCLONE_DECLARE_FACTORIES(T, FIELDS)                                                 \
  std::unique_ptr<Writer<msg::T>> make_writer(const TopicSpec&, TypeTag<msg::T>) override; \
  std::unique_ptr<Reader<msg::T>> make_reader(const TopicSpec&, TypeTag<msg::T>) override;
  MVIP_MESSAGE_TYPES(MVIP_CYCLONE_DECLARE_FACTORIES)
#undef MVIP_CYCLONE_DECLARE_FACTORIES

 private:
  ParticipantConfig config_;
  dds_entity_t participant_ = 0;
  dds_entity_t publisher_ = 0;
  dds_entity_t subscriber_ = 0;
};

}  // namespace mvip::bus::cyclone
