// The DDS-free codec writes exactly the bytes Fast DDS's own generated
// serializer writes, for every message type and every edge-value sample
// (full-length strings and sequences included), and reads Fast's bytes back.
#include <gtest/gtest.h>

#include "calibrationPubSubTypes.h"
#include "coil_currentsPubSubTypes.h"
#include "health_statusPubSubTypes.h"
#include "modePubSubTypes.h"
#include "sensor_framePubSubTypes.h"
#include "state_estimatePubSubTypes.h"
#include "telemetryPubSubTypes.h"
#include "wrench_commandPubSubTypes.h"
// The backend's generated domain <-> Fast DDS copies (private to the bus,
// used here only to feed Fast's serializer the same values).
#include "fast_wire.hpp"
#include "fixtures.hpp"
#include "mvip/bus/cdr.hpp"

namespace mvip::bus::cdr {
namespace {

template <class Domain, class FastType, class PubSub>
void expect_fast_bytes_equal() {
  PubSub type_support;
  for (const auto& step : interop::script_for<Domain>(interop::Case::kValues)) {
    FastType fast;
    wire::to_wire(step.sample, fast);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type_support.getSerializedSizeProvider(&fast)());
    ASSERT_TRUE(type_support.serialize(&fast, &payload));
    const std::vector<std::uint8_t> theirs(payload.data, payload.data + payload.length);
    const auto ours = serialize(step.sample);
    ASSERT_EQ(ours, theirs) << kTypeName<Domain> << ": " << interop::describe(step.sample);
    EXPECT_EQ(serialize(deserialize<Domain>(theirs)), theirs) << kTypeName<Domain>;
  }
}

#define MVIP_FAST_EQUALITY_TEST(T, FIELDS) \
  TEST(CdrMatchesFastDds, T) { expect_fast_bytes_equal<msg::T, ::mvip::T, ::mvip::T##PubSubType>(); }
MVIP_MESSAGE_TYPES(MVIP_FAST_EQUALITY_TEST)
#undef MVIP_FAST_EQUALITY_TEST

}  // namespace
}  // namespace mvip::bus::cdr
