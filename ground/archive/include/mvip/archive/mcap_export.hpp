// Exports for tools outside the project: MCAP (Foxglove, PlotJuggler, the
// mcap CLI) and a folder of CSV files, one per topic.
#pragma once

#include <string>

#include "mvip/archive/archive_reader.hpp"

namespace mvip::archive {

// Every sample of every topic into an MCAP file at `path`: one channel per
// topic (message encoding "cdr": the archived XCDR1 bytes as they are), one
// "omgidl" schema per type holding the IDL text, log time = the recorder's
// receive time, publish time = the writer's source time, sequence = the
// archive's per-topic seq. Written to `path`.part and renamed at the end,
// so a failure never leaves a truncated file under `path`. Refuses a topic
// recorded with another IDL than this build's (its schema would lie).
// Returns the number of messages written.
std::int64_t export_mcap(ArchiveReader& archive, const std::string& path);

// One `<topic>.csv` per topic with samples (mvip/event -> mvip_event.csv) in
// `dir`, created if missing; columns as `export --format csv`. Returns the
// files written.
int export_csv_dir(ArchiveReader& archive, const std::string& dir);

}  // namespace mvip::archive
