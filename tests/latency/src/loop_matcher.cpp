#include "loop_matcher.hpp"

#include <stdexcept>
#include <string>

namespace mvip::latency {

LoopMatcher::LoopMatcher(const LoopMatcherConfig& config, std::size_t expected_samples)
    : config_(config), latencies_(expected_samples) {
  if (config.deadline_ns == 0 || config.deadline_ns > config.window_ns) {
    throw std::invalid_argument("LoopMatcher: need 0 < deadline_ns <= window_ns, got deadline " +
                                std::to_string(config.deadline_ns) + " ns, window " +
                                std::to_string(config.window_ns) + " ns");
  }
  if (config.max_entries == 0) throw std::invalid_argument("LoopMatcher: max_entries must be > 0");
}

LoopMatcher::Entry& LoopMatcher::entry(std::uint64_t seq, std::uint64_t now_ns) {
  auto [it, inserted] = entries_.try_emplace(seq);
  if (inserted) it->second.created_ns = now_ns;
  // Over the bound (a flood of unmatched seqs): decide the oldest other entry now.
  if (entries_.size() > config_.max_entries) {
    auto oldest = entries_.begin() == it ? std::next(entries_.begin()) : entries_.begin();
    close(oldest->second);
    entries_.erase(oldest);
  }
  return it->second;
}

void LoopMatcher::on_frame(std::uint64_t seq, std::uint64_t stamp_ns, std::uint64_t now_ns) {
  (void)stamp_ns;  // the answer carries the same stamp; latency is taken from it
  Entry& e = entry(seq, now_ns);
  if (e.frame_seen) {
    ++counts_.duplicate_frames;
    return;
  }
  e.frame_seen = true;
  decide_if_complete(e);
}

void LoopMatcher::on_answer(std::uint64_t sensor_seq, std::uint64_t sensor_stamp_ns, std::uint64_t arrival_ns) {
  Entry& e = entry(sensor_seq, arrival_ns);
  if (e.answered) {
    ++counts_.duplicate_answers;
    return;
  }
  e.answered = true;
  // A stamp after the arrival (clock misuse upstream) counts as 0, not as 584 years.
  e.latency_ns = arrival_ns > sensor_stamp_ns ? arrival_ns - sensor_stamp_ns : 0;
  latencies_.add(e.latency_ns);
  decide_if_complete(e);
}

void LoopMatcher::decide_if_complete(Entry& e) {
  if (e.decided || !e.frame_seen || !e.answered) return;
  e.decided = true;
  if (e.latency_ns > config_.deadline_ns) {
    ++counts_.late;
  } else {
    ++counts_.on_time;
  }
}

// Final accounting of an entry leaving the window.
void LoopMatcher::close(const Entry& e) {
  if (e.decided) return;
  if (e.frame_seen) {
    ++counts_.unanswered;
  } else {
    ++counts_.answers_without_frame;
  }
}

void LoopMatcher::expire(std::uint64_t now_ns) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (now_ns - it->second.created_ns < config_.window_ns || now_ns < it->second.created_ns) {
      ++it;
      continue;
    }
    close(it->second);
    it = entries_.erase(it);
  }
}

void LoopMatcher::finish(std::uint64_t now_ns) {
  expire(now_ns);
  for (const auto& [seq, e] : entries_) {
    if (!e.decided) ++counts_.in_flight_at_end;
  }
  entries_.clear();
}

}  // namespace mvip::latency
