// expected_for(): what a reader must see for a writer's script.
#pragma once

#include <algorithm>
#include <map>

namespace mvip::interop {

template <class T>
std::vector<Expected<T>> expected_for(Case c, const bus::QosSpec& qos) {
  const auto steps = script_for<T>(c);
  std::vector<Expected<T>> all;
  for (const auto& s : steps) all.push_back({s.action == Step<T>::Action::kDispose, s.sample});
  if (c != Case::kLateJoin) return all;

  // A late joiner gets the writer's history: per instance, the samples
  // written since its last disposal, of which keep-last keeps `depth`.
  std::map<std::string, std::vector<Expected<T>>> per_instance;
  std::vector<std::string> order;  // instances in order of their first write
  for (const auto& e : all) {
    auto& h = per_instance[key_of(e.sample)];
    if (h.empty() && std::find(order.begin(), order.end(), key_of(e.sample)) == order.end())
      order.push_back(key_of(e.sample));
    if (e.disposal) {
      h.clear();
      continue;
    }
    h.push_back(e);
    if (qos.history == bus::History::kKeepLast && h.size() > static_cast<std::size_t>(qos.depth))
      h.erase(h.begin());
  }
  std::vector<Expected<T>> kept;
  for (const auto& k : order) kept.insert(kept.end(), per_instance[k].begin(), per_instance[k].end());
  return kept;
}

}  // namespace mvip::interop
