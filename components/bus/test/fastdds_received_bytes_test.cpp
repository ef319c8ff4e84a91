// What the Fast DDS backend does with received bytes before the application
// sees them: the two holes fuzz_wire_fastdds found (inputs kept in
// tests/fuzz/regressions/wire_fastdds). No participant: the type support
// and the conversion are what a FastReader runs on every sample it takes.
#include <gtest/gtest.h>

#include <cstring>

#include "calibrationPubSubTypes.h"
#include "coil_currentsPubSubTypes.h"
#include "health_statusPubSubTypes.h"
#include "modePubSubTypes.h"
#include "sensor_framePubSubTypes.h"
#include "state_estimatePubSubTypes.h"
#include "telemetryPubSubTypes.h"
#include "wrench_commandPubSubTypes.h"
// generated headers first: the backend's headers name their classes
#include "fast_type_support.hpp"
#include "fast_wire.hpp"

namespace mvip::bus {
namespace {

eprosima::fastrtps::rtps::SerializedPayload_t payload_of(std::vector<std::uint8_t> bytes) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return payload;
}

TEST(FastDdsReceivedBytes, PayloadFastCdrThrowsOnIsRefusedNotThrown) {
  std::vector<std::uint8_t> bytes(64, 0);
  bytes[0] = 0x01;  // the encapsulation's first byte must be 0
  bytes[1] = 0x01;
  auto payload = payload_of(bytes);
  ::mvip::ModeCommand wire;
  ::mvip::ModeCommandPubSubType generated;
  EXPECT_THROW(generated.deserialize(&payload, &wire), eprosima::fastcdr::exception::Exception);
  fast::CheckedPubSub<::mvip::ModeCommandPubSubType> checked;
  EXPECT_FALSE(checked.deserialize(&payload, &wire));
  bytes[0] = 0x00;  // the same bytes with a good encapsulation: a sample
  auto good = payload_of(bytes);
  EXPECT_TRUE(checked.deserialize(&good, &wire));
}

TEST(FastDdsReceivedBytes, SequenceOverItsIdlBoundIsMalformed) {
  ::mvip::HealthStatus wire;
  wire.component_name("plant");
  msg::HealthStatus sample;
  wire.fault_codes(std::vector<std::uint32_t>(msg::kFaultCodesMax + 1, 7));
  EXPECT_THROW(wire::from_received(wire, sample), wire::MalformedSample);
  wire.fault_codes(std::vector<std::uint32_t>(msg::kFaultCodesMax, 7));
  wire::from_received(wire, sample);
  EXPECT_EQ(sample.fault_codes.size(), msg::kFaultCodesMax);
  EXPECT_EQ(sample.component_name, "plant");
}

}  // namespace
}  // namespace mvip::bus
