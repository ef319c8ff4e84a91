// Matches each SensorFrame with the CoilCurrents that answers it (by
// sensor_seq) inside a bounded window, and counts deadline misses. Either may
// reach the tool first (they come from different processes), so an entry is
// created by whichever arrives first and decided when both are there or when
// the window has passed.
#pragma once

#include <cstdint>
#include <map>

#include "latency_samples.hpp"

namespace mvip::latency {

struct LoopMatcherConfig {
  std::uint64_t deadline_ns = 500'000;   // one 2 kHz loop period
  std::uint64_t window_ns = 5'000'000;   // ten periods: no answer by then = never
  std::size_t max_entries = 4096;        // bound on memory whatever the input
};

struct LoopCounts {
  std::uint64_t on_time = 0;              // frame seen, answer within the deadline
  std::uint64_t late = 0;                 // frame seen, answer after the deadline
  std::uint64_t unanswered = 0;           // frame seen, no answer within the window
  std::uint64_t answers_without_frame = 0;  // answer to a frame the tool never saw
  std::uint64_t duplicate_frames = 0;
  std::uint64_t duplicate_answers = 0;
  std::uint64_t in_flight_at_end = 0;     // undecided at finish(): not counted
  std::uint64_t frames() const { return on_time + late + unanswered; }
  std::uint64_t misses() const { return late + unanswered; }
  double miss_ratio() const { return frames() == 0 ? 0.0 : static_cast<double>(misses()) / frames(); }
};

class LoopMatcher {
 public:
  // Throws std::invalid_argument unless 0 < deadline <= window and max_entries > 0.
  explicit LoopMatcher(const LoopMatcherConfig& config, std::size_t expected_samples = 0);

  // A SensorFrame `seq` stamped `stamp_ns`, seen by the tool at `now_ns`.
  void on_frame(std::uint64_t seq, std::uint64_t stamp_ns, std::uint64_t now_ns);
  // A CoilCurrents answering `sensor_seq` (stamped `sensor_stamp_ns`) arrived at `arrival_ns`.
  void on_answer(std::uint64_t sensor_seq, std::uint64_t sensor_stamp_ns, std::uint64_t arrival_ns);
  // Decides entries older than the window at `now_ns`.
  void expire(std::uint64_t now_ns);
  // expire(now_ns), then drops what is still undecided (counted in_flight_at_end).
  void finish(std::uint64_t now_ns);

  const LoopCounts& counts() const { return counts_; }
  // Latency of every first answer: its arrival minus its frame's stamp.
  const LatencySamples& latencies() const { return latencies_; }

 private:
  struct Entry {
    std::uint64_t created_ns = 0;
    bool frame_seen = false;
    bool answered = false;
    bool decided = false;  // kept after the decision to recognise duplicates
    std::uint64_t latency_ns = 0;
  };
  Entry& entry(std::uint64_t seq, std::uint64_t now_ns);
  void decide_if_complete(Entry& e);
  void close(const Entry& e);

  LoopMatcherConfig config_;
  std::map<std::uint64_t, Entry> entries_;
  LoopCounts counts_;
  LatencySamples latencies_;
};

}  // namespace mvip::latency
