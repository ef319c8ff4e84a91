// What mvip-archive does, as functions over opened archives so tests drive
// them without processes: info, export, verify, diff.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "mvip/archive/archive_reader.hpp"

namespace mvip::archive {

void print_info(ArchiveReader& archive, std::ostream& out);

enum class ExportFormat { kCsv, kJson };
ExportFormat parse_export_format(const std::string& text);  // throws ArchiveError naming csv, json
// One row (CSV) or object (JSON array) per sample of `topic`, in seq order.
void export_topic(ArchiveReader& archive, const std::string& topic, ExportFormat format, std::ostream& out);

// Problems found (empty: the archive is sound); `notes` says what is fine
// but worth knowing (an interrupted recording, gaps from drops).
struct VerifyReport {
  std::vector<std::string> problems;
  std::vector<std::string> notes;
  std::int64_t samples = 0;
};
VerifyReport verify(ArchiveReader& archive);

// Sample by sample per topic (topics by name, samples by seq): CDR bytes,
// and for the first differing sample of a topic the first differing field by
// name. Lines say what differs; identical when there are none.
struct DiffReport {
  std::vector<std::string> differences;
  std::vector<std::string> identical_topics;  // "mvip/event: 16 samples"
  bool identical() const { return differences.empty(); }
};
DiffReport diff(ArchiveReader& a, ArchiveReader& b);

}  // namespace mvip::archive
