// Checks what a reader receives against what it must receive. Order is
// checked per instance (all of a keyless topic is one instance): that is
// what DDS promises under the default presentation QoS, and Cyclone's take()
// returns several waiting samples grouped by instance.
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::interop {

enum class DisposeCheck {
  kStrict,    // every disposal must arrive, for the right instance, in order
  kTolerant,  // a lost or phantom disposal is only reported; data must still be
              // exact and no instance received alive may be reported disposed
};

template <class T>
class Matcher {
 public:
  Matcher(const std::vector<Expected<T>>& expected, DisposeCheck check) : check_(check) {
    for (std::size_t i = 0; i < expected.size(); ++i)
      pending_[key_of(expected[i].sample)].push_back({static_cast<int>(i), expected[i]});
  }

  // nullopt when `s` is what was due next for its instance; else why not.
  std::optional<std::string> accept(const bus::Sample<T>& s) {
    const std::string key = key_of(s.data);
    if (!s.info.valid_data) return accept_state_change(s.info, key);
    auto& q = pending_[key];
    if (check_ == DisposeCheck::kTolerant && !q.empty() && q.front().second.disposal) {
      notes_.push_back("disposal of instance '" + key + "' (step #" + std::to_string(q.front().first) +
                       ") was not delivered before its next sample");
      q.pop_front();
    }
    if (q.empty()) return "unexpected extra sample for instance '" + key + "': " + describe(s.data);
    const auto [index, want] = q.front();
    if (want.disposal)
      return "expected the disposal of instance '" + key + "' (step #" + std::to_string(index) +
             "), received a sample first: " + describe(s.data);
    if (auto m = first_mismatch(want.sample, s.data))
      return "sample #" + std::to_string(index) + " differs: " + *m;
    q.pop_front();
    ++data_received_;
    seen_alive_.insert(key);
    return std::nullopt;
  }

  bool complete() const {
    for (const auto& [key, q] : pending_) {
      for (const auto& [index, e] : q)
        if (!(check_ == DisposeCheck::kTolerant && e.disposal)) return false;
    }
    return true;
  }

  // The first expected step not yet received, for the failure message.
  std::string first_missing() const {
    std::optional<std::pair<int, Expected<T>>> first;
    for (const auto& [key, q] : pending_)
      if (!q.empty() && (!first || q.front().first < first->first)) first = q.front();
    if (!first) return "nothing";
    return (first->second.disposal ? "disposal of instance '" + key_of(first->second.sample) + "'"
                                   : "sample " + describe(first->second.sample)) +
           " (step #" + std::to_string(first->first) + ")";
  }

  int data_received() const { return data_received_; }
  int disposals_received() const { return disposals_received_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  std::optional<std::string> accept_state_change(const bus::SampleInfo& info, const std::string& key) {
    if (!info.disposed) {
      notes_.push_back("instance '" + key + "' lost its writers");
      return std::nullopt;
    }
    ++disposals_received_;
    auto it = pending_.find(key);
    if (it != pending_.end() && !it->second.empty() && it->second.front().second.disposal) {
      it->second.pop_front();
      return std::nullopt;
    }
    const std::string what = "disposal notice for instance '" + key + "', which was not due to be disposed";
    // Tolerated: a notice for an instance this reader never saw (a phantom).
    // Never tolerated: a live instance reported disposed.
    if (check_ == DisposeCheck::kStrict || seen_alive_.count(key)) return what;
    notes_.push_back(what + " (a phantom: never received alive)");
    return std::nullopt;
  }

  DisposeCheck check_;
  std::map<std::string, std::deque<std::pair<int, Expected<T>>>> pending_;
  std::vector<std::string> notes_;
  std::set<std::string> seen_alive_;  // instances received with data
  int data_received_ = 0;
  int disposals_received_ = 0;
};

}  // namespace mvip::interop
