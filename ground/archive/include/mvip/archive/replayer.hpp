// Publishes an archive's samples again (decoded, through typed writers) with
// the recorded inter-sample timing scaled by a rate, and measures how far
// each send was from its schedule.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mvip/archive/archive_reader.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::archive {

// Send time of every sample relative to the start of the replay: recorded
// offset from the first sample divided by the rate (no rate: as fast as
// possible, everything due at once).
class ReplaySchedule {
 public:
  ReplaySchedule(std::int64_t first_receive_ns, std::optional<double> rate);  // rate > 0
  std::chrono::nanoseconds due(std::int64_t receive_ns) const;

 private:
  std::int64_t first_;
  std::optional<double> rate_;
};

struct TimingSummary {
  double p50_us = 0, p99_us = 0, max_us = 0;
};
// Percentiles of (actual - scheduled) send times, nearest rank.
TimingSummary summarize(std::vector<std::int64_t> errors_ns);

struct ReplayOptions {
  std::optional<double> rate;          // nullopt: --rate max
  std::vector<std::string> topics;     // empty: every topic in the archive
  std::optional<double> from_s, to_s;  // from the archive's first sample
  int loops = 1;
  std::chrono::milliseconds reader_wait{5000};  // bound on waiting for readers
  // After the writers matched: the readers' side matches a moment later. With
  // a gate (--start-paused) whoever sees the readers ready opens it; without,
  // `settle` is a best guess that a loaded machine can outlast.
  std::function<void()> start_gate;
  std::chrono::milliseconds settle{300};
  std::chrono::milliseconds linger{500};        // after the last send: let reliable repairs finish
};

struct ReplayReport {
  std::uint64_t sent = 0;
  double seconds = 0;
  TimingSummary timing;
  std::vector<std::string> topics_without_readers;
};

// Throws ArchiveError when a topic is not in the archive or was recorded
// with another IDL than this build's.
ReplayReport replay(ArchiveReader& archive, bus::Participant& participant, const ReplayOptions& options);

}  // namespace mvip::archive
