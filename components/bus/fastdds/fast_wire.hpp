// Domain <-> fastddsgen conversions, generated from the MVIP_*_FIELDS lists.
// Only Fast DDS's own representation (fixed_string<N>) gets an overload here;
// numbers, enums, arrays and sequences come from detail/wire_copy.hpp.
// Include after the generated headers.
#pragma once

#include <cstring>
#include <fastrtps/utils/fixed_size_string.hpp>
#include <string>

#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::bus::wire {

// Bounded strings. check_bounds() has already named the offending field;
// this is the backstop that keeps fixed_string from truncating silently.
template <std::size_t N>
void to_wire(const std::string& d, eprosima::fastrtps::fixed_string<N>& w) {
  if (d.size() > N) {
    throw UnrepresentableSample("string of " + std::to_string(d.size()) + " characters exceeds its IDL bound " +
                                std::to_string(N));
  }
  if (std::memchr(d.data(), '\0', d.size()) != nullptr) {
    throw UnrepresentableSample("string contains a NUL character, which CDR strings cannot carry");
  }
  w = d.c_str();  // not assign(): that one leaves no terminator after a longer value
}
template <std::size_t N>
void from_wire(const eprosima::fastrtps::fixed_string<N>& w, std::string& d) {
  d.assign(w.c_str(), w.size());
}

// The IDL enums must list their values in the domain order.
#define MVIP_FAST_ASSERT_ENUM(D, W)                                                         \
  static_assert(static_cast<std::uint32_t>(msg::D) == static_cast<std::uint32_t>(::mvip::W), \
                "IDL enumerator " #W " is not in the position of msg::" #D);
MVIP_MODE_VALUES(MVIP_FAST_ASSERT_ENUM)
MVIP_COMPONENT_STATE_VALUES(MVIP_FAST_ASSERT_ENUM)
MVIP_ACK_STAGE_VALUES(MVIP_FAST_ASSERT_ENUM)
MVIP_SEVERITY_VALUES(MVIP_FAST_ASSERT_ENUM)
MVIP_COMMAND_KIND_VALUES(MVIP_FAST_ASSERT_ENUM)
#undef MVIP_FAST_ASSERT_ENUM

// Whole structs, field by field in IDL order; nested types first.
#define MVIP_FAST_TO_WIRE_FIELD(f) to_wire(d.f, w.f());
#define MVIP_FAST_FROM_WIRE_FIELD(f) from_wire(w.f(), d.f);
#define MVIP_FAST_STRUCT_COPIES(T, FIELDS)                                      \
  inline void to_wire(const msg::T& d, ::mvip::T& w) { FIELDS(MVIP_FAST_TO_WIRE_FIELD) } \
  inline void from_wire(const ::mvip::T& w, msg::T& d) { FIELDS(MVIP_FAST_FROM_WIRE_FIELD) }
MVIP_NESTED_TYPES(MVIP_FAST_STRUCT_COPIES)
MVIP_MESSAGE_TYPES(MVIP_FAST_STRUCT_COPIES)
#undef MVIP_FAST_STRUCT_COPIES
#undef MVIP_FAST_FROM_WIRE_FIELD
#undef MVIP_FAST_TO_WIRE_FIELD

// A received sample in the domain type. The generated deserialize does not
// hold a sequence to its IDL bound (17 fault codes arrive as 17; Cyclone
// refuses them), so a sample over a bound is malformed like an enum out of
// range: the reader drops and counts it (found by fuzz_wire_fastdds).
template <class W, class D>
void from_received(const W& w, D& d) {
  from_wire(w, d);
  try {
    check_bounds(d);
  } catch (const UnrepresentableSample& e) {
    throw MalformedSample(std::string("over an IDL bound: ") + e.what());
  }
}

}  // namespace mvip::bus::wire
