// Domain <-> idlc C types, generated from the MVIP_*_FIELDS lists. Only the
// representations that are Cyclone's own get overloads here: bounded strings
// (char[N+1]) and sequences (dds_sequence_*); everything else comes from
// wire_copy.hpp.
#pragma once

#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "calibration.h"
#include "coil_currents.h"
#include "common.h"
#include "health_status.h"
#include "mode.h"
#include "sensor_frame.h"
#include "state_estimate.h"
#include "telemetry.h"
#include "wrench_command.h"
#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::bus::cyclone {

using wire::from_wire;
using wire::to_wire;

// ---- bounded strings: char[N+1], NUL-terminated. check_bounds() has
// already refused an over-long string; the throw is the last line of defence.
template <std::size_t M>
void to_wire(const std::string& d, char (&w)[M]) {
  if (d.size() >= M) throw wire::UnrepresentableSample("string exceeds its IDL bound " + std::to_string(M - 1));
  std::memcpy(w, d.data(), d.size());
  w[d.size()] = '\0';
}
template <std::size_t M>
void from_wire(const char (&w)[M], std::string& d) {
  d.assign(w, ::strnlen(w, M));
}

// ---- sequences: dds_sequence_X {_maximum, _length, _buffer, _release}.
template <class S>
concept DdsSequence = requires(S s) {
  s._maximum;
  s._length;
  s._buffer;
  s._release;
};

// Borrows the vector's storage (no copy, no allocation): the wire sample
// must not outlive `d`, and _release=false keeps Cyclone from freeing it.
template <class E, DdsSequence S>
void to_wire(const std::vector<E>& d, S& w) {
  static_assert(std::is_same_v<E, std::remove_pointer_t<decltype(w._buffer)>>, "sequence element types differ");
  w._maximum = static_cast<std::uint32_t>(d.size());
  w._length = static_cast<std::uint32_t>(d.size());
  w._buffer = const_cast<E*>(d.data());
  w._release = false;
}
template <DdsSequence S, class E>
void from_wire(const S& w, std::vector<E>& d) {
  static_assert(std::is_same_v<E, std::remove_pointer_t<decltype(w._buffer)>>, "sequence element types differ");
  if (w._length == 0) {
    d.clear();
    return;
  }
  d.assign(w._buffer, w._buffer + w._length);
}

// ---- whole structs, nested types first.
#define MVIP_CYCLONE_TO_WIRE_FIELD(f) to_wire(d.f, w.f);
#define MVIP_CYCLONE_FROM_WIRE_FIELD(f) from_wire(w.f, d.f);
#define MVIP_CYCLONE_STRUCT_COPIES(T, FIELDS)                                                      \
  inline void to_wire(const msg::T& d, mvip_##T& w) { FIELDS(MVIP_CYCLONE_TO_WIRE_FIELD) }          \
  inline void from_wire(const mvip_##T& w, msg::T& d) { FIELDS(MVIP_CYCLONE_FROM_WIRE_FIELD) }
MVIP_NESTED_TYPES(MVIP_CYCLONE_STRUCT_COPIES)
MVIP_MESSAGE_TYPES(MVIP_CYCLONE_STRUCT_COPIES)
#undef MVIP_CYCLONE_STRUCT_COPIES

// ---- the domain type's generated C type and topic descriptor.
template <class T>
struct WireOf;
#define MVIP_CYCLONE_WIRE_OF(T, FIELDS)                                       \
  template <>                                                                 \
  struct WireOf<msg::T> {                                                     \
    using type = mvip_##T;                                                    \
    static const dds_topic_descriptor_t* descriptor() { return &mvip_##T##_desc; } \
  };
MVIP_MESSAGE_TYPES(MVIP_CYCLONE_WIRE_OF)
#undef MVIP_CYCLONE_WIRE_OF

}  // namespace mvip::bus::cyclone
