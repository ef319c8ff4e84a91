// Part (c) of the confinement test: configurations that would let a
// participant announce itself off loopback are refused with ConfinementError
// by create_participant, and the shipped loopback configurations are
// accepted (so the refusals are not a backend refusing everything).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "mvip/bus/participant.hpp"

namespace mvip::bus {
namespace {

constexpr std::uint32_t kDomain = 19;  // below the 20+ range of the pair tests

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of a shipped file with one edit, in a private temporary directory.
class TempConfig {
 public:
  TempConfig(const std::string& from, const std::string& pattern, const std::string& replacement) {
    const std::string text = read_file(from);
    const std::string edited = std::regex_replace(text, std::regex(pattern), replacement);
    if (edited == text) throw std::logic_error("TempConfig: '" + pattern + "' not found in " + from);
    path_ = std::filesystem::temp_directory_path() /
            ("mvip-confinement-" + std::to_string(::getpid()) + "-" + std::to_string(++counter_) + ".xml");
    std::ofstream(path_) << edited;
  }
  ~TempConfig() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

ParticipantConfig fast_config() {
  auto c = default_participant_config("confinement", "fast");
  c.domain_id = kDomain;
  return c;
}

ParticipantConfig cyclone_config() {
  auto c = default_participant_config("confinement", "cyclone");
  c.domain_id = kDomain;
  return c;
}

std::string cyclone_file(const ParticipantConfig& c) {
  return c.cyclone_uri.starts_with("file://") ? c.cyclone_uri.substr(7) : c.cyclone_uri;
}

// Asserts a ConfinementError whose message names `file`.
void expect_refused(const ParticipantConfig& c, const std::string& file) {
  try {
    auto p = create_participant(c);
    ADD_FAILURE() << "an unconfined configuration was accepted: " << file;
  } catch (const ConfinementError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << "message does not name the file: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected ConfinementError, got: " << e.what();
  }
}

TEST(Confinement, ShippedLoopbackConfigurationsAreAccepted) {
  EXPECT_NO_THROW(create_participant(fast_config()));
  EXPECT_NO_THROW(create_participant(cyclone_config()));
}

TEST(Confinement, FastProfileWithBuiltinTransportsIsRefused) {
  auto c = fast_config();
  TempConfig open(c.fastdds_profile_file, "<useBuiltinTransports>false</useBuiltinTransports>",
                  "<useBuiltinTransports>true</useBuiltinTransports>");
  c.fastdds_profile_file = open.path();
  expect_refused(c, open.path());
}

TEST(Confinement, FastTransportWithoutInterfaceWhitelistIsRefused) {
  auto c = fast_config();
  TempConfig open(c.fastdds_profile_file, "<interfaceWhiteList>[\\s\\S]*?</interfaceWhiteList>", "");
  c.fastdds_profile_file = open.path();
  expect_refused(c, open.path());
}

TEST(Confinement, MissingFastProfileFileIsRefusedNotIgnored) {
  auto c = fast_config();
  c.fastdds_profile_file = "/nonexistent/mvip-fastdds.xml";
  expect_refused(c, c.fastdds_profile_file);
}

TEST(Confinement, CycloneConfigWithMulticastAllowedIsRefused) {
  auto c = cyclone_config();
  TempConfig open(cyclone_file(c), "<AllowMulticast>false</AllowMulticast>", "<AllowMulticast>true</AllowMulticast>");
  c.cyclone_uri = "file://" + open.path();
  expect_refused(c, open.path());
}

TEST(Confinement, CycloneConfigWithoutNetworkInterfaceIsRefused) {
  auto c = cyclone_config();
  TempConfig open(cyclone_file(c), "<Interfaces>[\\s\\S]*?</Interfaces>", "");
  c.cyclone_uri = "file://" + open.path();
  expect_refused(c, open.path());
}

}  // namespace
}  // namespace mvip::bus
