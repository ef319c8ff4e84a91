// The type support the Fast DDS backend registers: the fastddsgen
// PubSubType, except that deserialize() refuses every payload Fast CDR
// throws on. The generated one catches only NotEnoughMemoryException, so a
// payload whose encapsulation does not start with a zero byte
// (BadParamException) threw out of DataReader::take() and ended the
// reading process (found by fuzz_wire_fastdds, docs/security.md "Fuzzing").
// Include after the generated headers.
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace mvip::bus::fast {

template <class PubSub>
class CheckedPubSub final : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSub::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;  // Fast DDS drops the sample
    }
  }
};

}  // namespace mvip::bus::fast
