#include "mvip/archive/typed_topics.hpp"

#include "mvip/archive/idl_hashes.hpp"

namespace mvip::archive {

std::string valid_topic_names() {
  std::string names;
  for (const auto& t : bus::topics::kAll) names += (names.empty() ? "" : ", ") + std::string(t.name);
  return names;
}

namespace {
const bus::TopicSpec& find_topic(std::string_view name) {
  for (const auto& t : bus::topics::kAll) {
    if (t.name == name || t.name.substr(t.name.find('/') + 1) == name) return t;
  }
  throw ArchiveError("unknown topic '" + std::string(name) + "'; valid topics are " + valid_topic_names());
}
}  // namespace

std::vector<bus::TopicSpec> select_topics(std::string_view comma_list) {
  if (comma_list.empty()) return {bus::topics::kAll.begin(), bus::topics::kAll.end()};
  std::vector<bus::TopicSpec> chosen;
  while (!comma_list.empty()) {
    const auto comma = comma_list.find(',');
    const auto item = comma_list.substr(0, comma);
    const auto& topic = find_topic(item);
    bool seen = false;
    for (const auto& c : chosen) seen = seen || c.name == topic.name;
    if (!seen) chosen.push_back(topic);
    comma_list = comma == std::string_view::npos ? std::string_view() : comma_list.substr(comma + 1);
  }
  return chosen;
}

std::string_view idl_hash_of(std::string_view type_name) {
  for (const auto& h : kIdlHashes) {
    if (h.type_name == type_name) return h.sha256;
  }
  return {};
}

}  // namespace mvip::archive
