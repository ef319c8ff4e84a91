#include "mvip/archive/mcap_export.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "mvip/archive/idl_hashes.hpp"
#include "mvip/archive/idl_texts.hpp"
#include "mvip/archive/inspect.hpp"
#include "mvip/archive/mcap_writer.hpp"
#include "mvip/archive/typed_topics.hpp"

namespace mvip::archive {
namespace {

std::string_view idl_text_of_file(std::string_view file) {
  for (const auto& t : kIdlTexts) {
    if (t.idl_file == file) return t.text;
  }
  throw ArchiveError("no IDL text for " + std::string(file) + " in this build");
}

// The IDL of `type_name` as one self-contained text: omgidl readers do not
// follow #include, so the shared definitions (common.idl) come first and the
// include lines are dropped.
std::string schema_text(const std::string& type_name) {
  for (const auto& h : kIdlHashes) {
    if (h.type_name != type_name) continue;
    std::string out(idl_text_of_file("common.idl"));
    if (h.idl_file == "common.idl") return out;
    std::istringstream in{std::string(idl_text_of_file(h.idl_file))};
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("#include", 0) != 0) out += "\n" + line;
    }
    return out + "\n";
  }
  throw ArchiveError("type " + type_name + " is not defined by this build's IDL");
}

void require_this_build_idl(const ArchiveReader& archive, const TopicRow& t) {
  if (idl_hash_of(t.type_name) == t.idl_hash) return;
  throw ArchiveError("archive " + archive.path() + ": topic " + t.name + " was recorded with another IDL of " +
                     t.type_name + " (hash " + t.idl_hash.substr(0, 12) +
                     ") than this build's; an MCAP schema from this build would not describe its bytes");
}

}  // namespace

std::int64_t export_mcap(ArchiveReader& archive, const std::string& path) {
  for (const auto& t : archive.topics()) require_this_build_idl(archive, t);
  const std::string part = path + ".part";
  std::int64_t written = 0;
  try {
    McapWriter mcap(part, "mvip-archive");
    std::map<std::string, std::uint16_t> schemas;
    std::map<std::int64_t, std::uint16_t> channels;  // archive topic id -> channel
    for (const auto& t : archive.topics()) {
      auto [it, fresh] = schemas.try_emplace(t.type_name, 0);
      if (fresh) it->second = mcap.add_schema(t.type_name, "omgidl", schema_text(t.type_name));
      channels[t.id] = mcap.add_channel(it->second, t.name, "cdr",
                                        {{"qos_profile", t.qos_profile}, {"stack", t.stack}, {"idl_hash", t.idl_hash}});
    }
    SampleFilter all;
    all.order = SampleFilter::Order::kByReceiveTime;
    archive.for_each(all, [&](const StoredSample& s) {
      mcap.write_message(channels.at(s.topic_id), static_cast<std::uint32_t>(s.seq),
                         static_cast<std::uint64_t>(s.receive_ns), static_cast<std::uint64_t>(s.source_ns), s.cdr);
      ++written;
      return true;
    });
    mcap.close();
  } catch (...) {
    std::remove(part.c_str());
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::remove(part.c_str());
    throw ArchiveError(path + ": cannot move the finished export into place: " + ec.message());
  }
  return written;
}

int export_csv_dir(ArchiveReader& archive, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ArchiveError(dir + ": cannot create the CSV folder: " + ec.message());
  int files = 0;
  for (const auto& t : archive.topics()) {
    if (t.samples == 0) continue;
    std::string name = t.name;
    for (char& c : name) c = c == '/' ? '_' : c;
    const auto file = (std::filesystem::path(dir) / (name + ".csv")).string();
    std::ofstream out(file, std::ios::trunc);
    if (!out) throw ArchiveError(file + ": cannot create");
    export_topic(archive, t.name, ExportFormat::kCsv, out);
    out.close();
    if (!out) throw ArchiveError(file + ": writing failed (disk full?)");
    ++files;
  }
  return files;
}

}  // namespace mvip::archive
