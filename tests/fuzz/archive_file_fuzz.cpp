// The archive reader on a whole file (ground/archive): any bytes as a .mvip
// file, then what mvip-archive does with it (info, verify, export of every
// topic as CSV and JSON). A corrupt file or record must give an ArchiveError
// or a CdrError naming the problem, nothing else.
#include <sstream>

#include "fuzz_support.hpp"
#include "mvip/archive/inspect.hpp"
#include "mvip/bus/cdr.hpp"

MVIP_FUZZ_TARGET(bytes) {
  using namespace mvip::archive;
  static mvip::fuzz::ScratchFile file(".mvip");
  const std::string& path = file.write(bytes);
  mvip::fuzz::rejects_cleanly<ArchiveError, mvip::bus::cdr::CdrError>([&] {
    ArchiveReader archive(path);
    std::ostringstream sink;
    print_info(archive, sink);
    verify(archive);
    for (const auto& topic : archive.topics()) {
      export_topic(archive, topic.name, ExportFormat::kCsv, sink);
      export_topic(archive, topic.name, ExportFormat::kJson, sink);
    }
  });
}
