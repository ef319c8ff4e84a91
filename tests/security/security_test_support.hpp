// A DDS Security folder made once per test process (a CA and a few
// identities take well under a second), removed at exit.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "mvip/bus/participant.hpp"
#include "mvip/pki/pki.hpp"

namespace mvip::security_test {

class PkiFolder {
 public:
  PkiFolder(const std::string& tag, const pki::PkiSpec& spec)
      : path_((std::filesystem::temp_directory_path() / ("mvip-" + tag + "-" + std::to_string(::getpid()))).string()) {
    std::filesystem::remove_all(path_);
    pki::ensure_pki(path_, spec);
  }
  ~PkiFolder() { std::filesystem::remove_all(path_); }
  PkiFolder(const PkiFolder&) = delete;
  PkiFolder& operator=(const PkiFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A secured configuration of `name` on `stack`, confined like every other,
// in a partition of this process's own.
inline bus::ParticipantConfig secured_config(const std::string& dir, const std::string& name, bus::Stack stack,
                                             std::uint32_t domain) {
  auto c = bus::default_participant_config(name, bus::to_string(stack));
  c.domain_id = domain;
  c.security = true;
  c.security_dir = dir;
  c.partitions = {"mvip_security_test_" + std::to_string(::getpid())};
  return c;
}

}  // namespace mvip::security_test
