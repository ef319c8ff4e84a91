// From a topic name (as stored in an archive or given on a command line) to
// its typed topic, so tools that handle every topic stay free of per-type
// code: with_topic(name, f) calls f(bus::topics::kX) for the matching one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mvip/archive/sqlite.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::archive {

template <class X>
struct MessageOf;
template <class T>
struct MessageOf<bus::Topic<T>> {
  using type = T;
};
// The message type of a typed topic: message_of<decltype(bus::topics::kEvent)> is msg::Event.
template <class TopicT>
using message_of = typename MessageOf<std::remove_cvref_t<TopicT>>::type;

// "mvip/sensor_frame, mvip/state_estimate, ..." for error messages.
std::string valid_topic_names();

// Calls f(topic) for the topic named `name`; throws ArchiveError listing the
// valid names for an unknown one.
template <class F>
decltype(auto) with_topic(std::string_view name, F&& f) {
#define MVIP_ARCHIVE_TRY_TOPIC(K) \
  if (name == bus::topics::K.spec.name) return f(bus::topics::K);
  MVIP_TOPIC_LIST(MVIP_ARCHIVE_TRY_TOPIC)
#undef MVIP_ARCHIVE_TRY_TOPIC
  throw ArchiveError("unknown topic '" + std::string(name) + "'; valid topics are " + valid_topic_names());
}

// "a,b" -> the named topics (full names, or without the "mvip/" prefix);
// "" -> every topic. Throws ArchiveError listing the valid names.
std::vector<bus::TopicSpec> select_topics(std::string_view comma_list);

// The SHA-256 of the IDL file that defines `type_name` in this build, or ""
// when the build knows no such type.
std::string_view idl_hash_of(std::string_view type_name);

}  // namespace mvip::archive
