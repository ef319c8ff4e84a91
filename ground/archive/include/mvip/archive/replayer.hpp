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
// possible, everything due at once), plus the time lost to stalls. A send
// more than kMaxLag late shifts the rest of the schedule by its lateness
// instead of bursting the overdue samples: a burst of a 2 kHz stream after
// a 31 ms stall of the replayer overflowed a best-effort reader (CI,
// 2026-12-25: "readers lost 23"), and a receiver should see the recorded
// spacing, late, rather than stale samples bunched.
class ReplaySchedule {
 public:
  static constexpr std::chrono::nanoseconds kMaxLag = std::chrono::milliseconds(5);

  ReplaySchedule(std::int64_t first_receive_ns, std::optional<double> rate);  // rate > 0
  std::chrono::nanoseconds due(std::int64_t receive_ns) const;
  // A sample went out `late` after its due time: past kMaxLag, the rest of
  // the schedule moves by it (counted). Nothing moves at --rate max.
  void sent_late(std::chrono::nanoseconds late);
  std::uint64_t slips() const { return slips_; }
  std::chrono::nanoseconds slipped() const { return slipped_; }

 private:
  std::int64_t first_;
  std::optional<double> rate_;
  std::uint64_t slips_ = 0;
  std::chrono::nanoseconds slipped_{0};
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
  std::uint64_t slips = 0;          // stalls the schedule was shifted after (ReplaySchedule)
  double slipped_ms = 0;            // by this much in all
  std::vector<std::string> topics_without_readers;
};

// Throws ArchiveError when a topic is not in the archive or was recorded
// with another IDL than this build's.
ReplayReport replay(ArchiveReader& archive, bus::Participant& participant, const ReplayOptions& options);

}  // namespace mvip::archive
