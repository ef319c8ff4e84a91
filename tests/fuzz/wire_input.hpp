// The input of the wire targets (wire_fastdds, wire_cyclone, cdr_record):
// byte 0 picks the message type (index into MVIP_MESSAGE_TYPES, modulo
// their count), the rest is the serialized sample as it travels, starting
// with its 4-byte encapsulation header. One corpus (corpus/wire) serves all.
#pragma once

#include <string>

#include "fuzz_support.hpp"
#include "mvip/bus/cdr.hpp"
#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::fuzz {

template <class T>
struct TypeTag {
  using type = T;
};

// Calls visit(TypeTag<msg::T>{}, cdr) for the type byte 0 picks.
template <class F>
void with_wire_input(Bytes bytes, F&& visit) {
  if (bytes.empty()) return;
#define MVIP_FUZZ_COUNT_TYPE(T, FIELDS) +1
  constexpr unsigned kTypes = 0 MVIP_MESSAGE_TYPES(MVIP_FUZZ_COUNT_TYPE);
#undef MVIP_FUZZ_COUNT_TYPE
  unsigned index = bytes[0] % kTypes;
  const Bytes cdr = bytes.subspan(1);
#define MVIP_FUZZ_VISIT_TYPE(T, FIELDS) \
  if (index-- == 0) return visit(TypeTag<msg::T>{}, cdr);
  MVIP_MESSAGE_TYPES(MVIP_FUZZ_VISIT_TYPE)
#undef MVIP_FUZZ_VISIT_TYPE
}

// What a reader hands the application must respect the IDL: within every
// bound and encodable again (else the recorder, a console or health throws
// on it later, far from the cause).
template <class T>
void require_valid_sample(const T& sample, const char* who) {
  const auto error = error_of<bus::wire::UnrepresentableSample>([&] {
    bus::wire::check_bounds(sample);
    bus::cdr::serialize(sample);
  });
  if (error) fail(std::string(who) + " delivered a " + bus::cdr::kTypeName<T> + " outside its IDL type: " + *error);
}

}  // namespace mvip::fuzz
