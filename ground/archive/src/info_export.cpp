// mvip-archive info and export.
#include <iomanip>

#include "mvip/archive/field_text.hpp"
#include "mvip/archive/inspect.hpp"
#include "mvip/archive/typed_topics.hpp"

namespace mvip::archive {

void print_info(ArchiveReader& archive, std::ostream& out) {
  out << "archive " << archive.path() << "\n";
  for (const auto& [key, value] : archive.meta()) out << "  " << key << ": " << value << "\n";
  std::int64_t total = 0;
  out << "  topics:\n";
  for (const auto& t : archive.topics()) {
    const auto build_hash = idl_hash_of(t.type_name);
    out << "    " << std::left << std::setw(26) << t.name << std::setw(26) << t.type_name << std::setw(15)
        << t.qos_profile << std::right << std::setw(9) << t.samples << " samples  idl " << t.idl_hash.substr(0, 12)
        << (build_hash == t.idl_hash ? " (matches this build)" : " (DIFFERS from this build)") << "\n";
    total += t.samples;
  }
  out << "  samples: " << total << "\n";
}

ExportFormat parse_export_format(const std::string& text) {
  if (text == "csv") return ExportFormat::kCsv;
  if (text == "json") return ExportFormat::kJson;
  throw ArchiveError("unknown export format '" + text + "'; valid formats are csv, json");
}

namespace {
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}
}  // namespace

void export_topic(ArchiveReader& archive, const std::string& topic_name, ExportFormat format, std::ostream& out) {
  const std::string name(select_topics(topic_name).at(0).name);  // accepts "event" for "mvip/event"
  const auto* row = archive.topic(name);
  if (!row) throw ArchiveError("archive " + archive.path() + ": has no topic '" + name + "'");
  with_topic(name, [&](const auto& topic) {
    using T = message_of<decltype(topic)>;
    bool first = true;
    if (format == ExportFormat::kJson) out << "[";
    archive.for_each(SampleFilter::of_topic(row->id), [&](const StoredSample& s) {
      const auto message = bus::cdr::deserialize<T>(s.cdr);
      if (format == ExportFormat::kJson) {
        nlohmann::json j = {{"seq", s.seq}, {"receive_ns", s.receive_ns}, {"source_ns", s.source_ns}};
        j["data"] = to_json(message);
        out << (first ? "\n" : ",\n") << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      } else {
        const auto fields = flatten(message);
        if (first) {
          out << "sample_seq,receive_ns,source_ns";  // the archive's; the message's own follow
          for (const auto& f : fields) out << "," << csv_cell(f.first);
          out << "\n";
        }
        out << s.seq << "," << s.receive_ns << "," << s.source_ns;
        for (const auto& f : fields) out << "," << csv_cell(f.second);
        out << "\n";
      }
      first = false;
      return true;
    });
    if (format == ExportFormat::kJson) out << "\n]\n";
  });
}

}  // namespace mvip::archive
