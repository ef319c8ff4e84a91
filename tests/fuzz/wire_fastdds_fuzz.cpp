// The Fast DDS side of the bus seam on received bytes: the backend's type
// support's deserialize (fast_type_support.hpp, what a DataReader calls on
// every sample it takes), then its conversion of a received sample to the
// domain type (fast_wire.hpp from_received).
// Bad bytes must be refused (deserialize false, or MalformedSample, which
// the reader counts); what gets through must respect the IDL.
#include <cstring>

#include "calibrationPubSubTypes.h"
#include "coil_currentsPubSubTypes.h"
#include "health_statusPubSubTypes.h"
#include "modePubSubTypes.h"
#include "sensor_framePubSubTypes.h"
#include "state_estimatePubSubTypes.h"
#include "telemetryPubSubTypes.h"
#include "wrench_commandPubSubTypes.h"
// generated headers first: the conversions name their classes
#include "fast_type_support.hpp"
#include "fast_wire.hpp"
#include "wire_input.hpp"

namespace {

template <class Domain>
struct FastOf;
#define MVIP_FUZZ_FAST_OF(T, FIELDS) \
  template <>                        \
  struct FastOf<mvip::msg::T> {      \
    using Wire = ::mvip::T;          \
    using PubSub = ::mvip::T##PubSubType; \
  };
MVIP_MESSAGE_TYPES(MVIP_FUZZ_FAST_OF)
#undef MVIP_FUZZ_FAST_OF

template <class Domain>
void receive(mvip::fuzz::Bytes cdr) {
  mvip::bus::fast::CheckedPubSub<typename FastOf<Domain>::PubSub> type_support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  if (!cdr.empty()) std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  typename FastOf<Domain>::Wire wire;
  bool deserialized = false;
  // A DataReader calls this inside take(): an exception would leave Fast DDS there.
  mvip::fuzz::must_not_throw([&] { deserialized = type_support.deserialize(&payload, &wire); });
  if (!deserialized) return;
  Domain sample;
  if (mvip::fuzz::rejects_cleanly<mvip::bus::wire::MalformedSample>([&] { mvip::bus::wire::from_received(wire, sample); })) {
    return;
  }
  mvip::fuzz::require_valid_sample(sample, "the Fast DDS reader");
}

}  // namespace

MVIP_FUZZ_TARGET(bytes) {
  mvip::fuzz::with_wire_input(bytes, [](auto tag, mvip::fuzz::Bytes cdr) { receive<typename decltype(tag)::type>(cdr); });
}
