// The XCDR1 encoding of the bus messages, without DDS: exactly the bytes
// (PLAIN_CDR, little endian, after the 4-byte encapsulation header
// 00 01 00 00) that Fast DDS 2.9 and Cyclone DDS 0.10 put on the wire for
// our @final types. The archive stores these bytes, so a recording does not
// depend on the stack that made it. Generated from the MVIP_*_FIELDS lists:
// a field added there is encoded with no change here.
//
// Rules (OMG CDR, XTypes 7.4.1): every primitive is aligned to its size,
// counted from the end of the encapsulation header; bool and octet 1 byte;
// enums uint32; bounded strings uint32 length including the NUL, the chars,
// the NUL; sequences uint32 count then the elements; arrays and nested
// structs are their elements in order. Matrices travel row-major.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/bus/participant_config.hpp"

namespace mvip::bus::cdr {

// Bytes that are not a valid encoding of the expected type (truncated,
// corrupt, over an IDL bound, trailing garbage). The message names the type,
// the byte offset and the field.
class CdrError : public BusError {
 public:
  using BusError::BusError;
};

inline constexpr std::array<std::uint8_t, 4> kEncapsulationHeader{0x00, 0x01, 0x00, 0x00};  // CDR_LE

// for_each_field(m, visit): visit("name", m.name) for every field of a
// message or nested struct, in IDL order (const or mutable m).
#define MVIP_CDR_VISIT_FIELD(f) visit(#f, m.f);
#define MVIP_CDR_DEFINE_WALK(T, FIELDS)                                          \
  template <class M, class V>                                                   \
    requires std::is_same_v<std::remove_const_t<M>, msg::T>                     \
  void for_each_field(M& m, V&& visit) {                                        \
    FIELDS(MVIP_CDR_VISIT_FIELD)                                                \
  }                                                                             \
  template <>                                                                   \
  struct IsStruct<msg::T> : std::true_type {};                                  \
  template <>                                                                   \
  inline constexpr const char* kTypeName<msg::T> = #T;

template <class T>
struct IsStruct : std::false_type {};
template <class T>
inline constexpr const char* kTypeName = nullptr;
MVIP_NESTED_TYPES(MVIP_CDR_DEFINE_WALK)
MVIP_MESSAGE_TYPES(MVIP_CDR_DEFINE_WALK)
#undef MVIP_CDR_DEFINE_WALK
#undef MVIP_CDR_VISIT_FIELD

// A struct the field walk knows (a message or a nested type).
template <class T>
concept Struct = IsStruct<std::remove_const_t<T>>::value;

// serialize_into replaces `out` (its capacity is reused: no allocation in a
// steady loop); throws wire::UnrepresentableSample when a string or sequence
// is over its IDL bound or a string holds a NUL. deserialize_into throws
// CdrError and never reads outside `bytes`.
#define MVIP_CDR_DECLARE_CODEC(T, FIELDS)                                    \
  void serialize_into(const msg::T& sample, std::vector<std::uint8_t>& out); \
  void deserialize_into(std::span<const std::uint8_t> bytes, msg::T& sample);
MVIP_MESSAGE_TYPES(MVIP_CDR_DECLARE_CODEC)
#undef MVIP_CDR_DECLARE_CODEC

template <class T>
std::vector<std::uint8_t> serialize(const T& sample) {
  std::vector<std::uint8_t> out;
  serialize_into(sample, out);
  return out;
}

template <class T>
T deserialize(std::span<const std::uint8_t> bytes) {
  T sample;
  deserialize_into(bytes, sample);
  return sample;
}

}  // namespace mvip::bus::cdr
