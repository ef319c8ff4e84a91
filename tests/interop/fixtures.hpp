// Deterministic samples for the cross-vendor interoperability tests, and a
// bitwise, field-by-field comparison of received against expected samples.
// Both are generated from the MVIP_*_FIELDS lists of messages.hpp, so a
// field added there is filled, compared and printed with no change here.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/bus/qos.hpp"

namespace mvip::interop {

enum class Case {
  kValues,    // edge values of every field, one sample per edge pattern
  kKeyed,     // several instances of a keyed type, each written several times
  kDispose,   // write instances, dispose one, write again (keyed types)
  kLateJoin,  // written before the reader exists (transient-local topics)
  kDemo,      // a few plausible samples, for the human-readable demo
};

// "values" / "keyed" / "dispose" / "late-join" / "demo"; nullopt otherwise.
std::optional<Case> parse_case(std::string_view text);
const char* to_string(Case c);

// One step of what the writer does.
template <class T>
struct Step {
  enum class Action { kWrite, kDispose } action = Action::kWrite;
  T sample;  // for kDispose only the key fields matter
};

// One thing the reader must observe: a data sample, or the disposal of the
// instance whose key `sample` carries.
template <class T>
struct Expected {
  bool disposal = false;
  T sample;
};

// Declares, for every message type T: the writer's script for a case (throws
// std::invalid_argument naming the type and case when they do not fit, e.g.
// keyed for a keyless type), whether T has a key, the key of a sample as
// text ("" for keyless types), a bitwise comparison returning the first
// mismatching field ("CommandAck.reason: ..."), and a one-line description.
#define MVIP_DECLARE_FIXTURES(T, FIELDS)                                                     \
  std::vector<Step<msg::T>> script(Case c, const msg::T* /*type tag*/);                     \
  bool is_keyed(const msg::T*);                                                              \
  std::string key_of(const msg::T& sample);                                                  \
  std::optional<std::string> first_mismatch(const msg::T& expected, const msg::T& received); \
  std::string describe(const msg::T& sample);
MVIP_MESSAGE_TYPES(MVIP_DECLARE_FIXTURES)
MVIP_DECLARE_FIXTURES(LoopStatistics, MVIP_LOOP_STATISTICS_FIELDS)
#undef MVIP_DECLARE_FIXTURES

template <class T>
std::vector<Step<T>> script_for(Case c) {
  return script(c, static_cast<const T*>(nullptr));
}
template <class T>
bool keyed() {
  return is_keyed(static_cast<const T*>(nullptr));
}

// What a reader on a topic with QoS `qos` must observe when the writer runs
// `script_for<T>(c)`: every step in order, except that a late joiner sees
// only what the writer's history keeps (the last `depth` samples of each
// live instance).
template <class T>
std::vector<Expected<T>> expected_for(Case c, const bus::QosSpec& qos);

// Number of samples in the values case (the length of the edge tables).
inline constexpr int kValueSamples = 16;

}  // namespace mvip::interop

#include "expected_inl.hpp"
