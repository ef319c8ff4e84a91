// The checks a process makes on its DDS Security files before it creates a
// participant (bus::checked_security_files) and mvip-pki check, on a folder
// made once by mvip-pki (ensure_pki) whose one file the input corrupts.
// Input: byte 0 picks the file (low 3 bits, modulo 6) and the stack (bit 3),
// byte 1 the corruption (replace / overwrite at / truncate at), bytes 2-3
// the offset (little endian), the rest the bytes written. No key is ever in
// the corpus: the files are made at run time.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_support.hpp"
#include "mvip/bus/security.hpp"
#include "mvip/pki/pki.hpp"

namespace {

namespace fs = std::filesystem;
constexpr const char* kName = "health";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// A good folder, with each file's pristine content to restore after an input.
struct Folder {
  std::string dir = (fs::temp_directory_path() / ("mvip-fuzz-pki-" + std::to_string(::getpid()))).string();
  std::vector<std::pair<std::string, std::string>> files;  // path, content

  Folder() {
    fs::remove_all(dir);
    mvip::pki::ensure_pki(dir, {{{kName, {mvip::bus::Role::kHealth}, {0}}}, 30});
    const auto f = mvip::bus::security_files_in(dir, kName, mvip::bus::Stack::kFastDds);
    for (const auto& path : {f.ca, f.certificate, f.private_key, f.governance, f.permissions, dir + "/identities.list"}) {
      files.emplace_back(path, read_file(path));
    }
  }
  ~Folder() { fs::remove_all(dir); }
};

std::string corrupted(const std::string& good, std::uint8_t how, std::size_t offset, std::string_view data) {
  const std::size_t at = good.empty() ? 0 : offset % good.size();
  switch (how % 3) {
    case 0: return std::string(data);
    case 1: return good.substr(0, at) + std::string(data) + good.substr(std::min(good.size(), at + data.size()));
    default: return good.substr(0, at) + std::string(data);
  }
}

}  // namespace

MVIP_FUZZ_TARGET(bytes) {
  static Folder folder;
  if (bytes.size() < 4) return;
  auto& [path, good] = folder.files[(bytes[0] & 0x7u) % folder.files.size()];
  const auto stack = (bytes[0] & 0x8u) ? mvip::bus::Stack::kCyclone : mvip::bus::Stack::kFastDds;
  write_file(path, corrupted(good, bytes[1], bytes[2] | bytes[3] << 8, mvip::fuzz::as_text(bytes.subspan(4))));

  mvip::bus::ParticipantConfig config;
  config.name = kName;
  config.stack = stack;
  config.security_dir = folder.dir;
  mvip::fuzz::rejects_cleanly<mvip::bus::SecurityError>([&] { mvip::bus::checked_security_files(config); });
  mvip::fuzz::rejects_cleanly<mvip::pki::PkiError>([&] { mvip::pki::check_pki(folder.dir); });
  write_file(path, good);
}
