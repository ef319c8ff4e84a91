// mvip-pki's library: what it makes, that the bus accepts it, and that the
// permissions say exactly what the access table says.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mvip/bus/security.hpp"
#include "mvip/pki/pki.hpp"
#include <openssl/sha.h>

#include "openssl_objects.hpp"

namespace mvip::pki {
namespace {

namespace fs = std::filesystem;
using bus::Role;

struct Folder {
  std::string path = (fs::temp_directory_path() / ("mvip-pki-test-" + std::to_string(::getpid()) + "-" +
                                                   ::testing::UnitTest::GetInstance()->current_test_info()->name()))
                         .string();
  Folder() { fs::remove_all(path); }
  ~Folder() { fs::remove_all(path); }
};

PkiSpec small_spec() {
  return PkiSpec{{{"control", {Role::kControl}, {5}}, {"console", {Role::kGround}, {5}}, {"recorder", {Role::kRecorder}, {5}}},
                 30};
}

bus::ParticipantConfig config_for(const std::string& dir, const std::string& name, bus::Stack stack) {
  bus::ParticipantConfig c;
  c.name = name;
  c.stack = stack;
  c.security_dir = dir;
  return c;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The grant of `name` (both stacks' grants of one identity are alike).
std::string grant_of(const std::string& permissions, const std::string& name) {
  const auto at = permissions.find("<grant name=\"" + name + "_");
  if (at == std::string::npos) return {};
  return permissions.substr(at, permissions.find("</grant>", at) - at);
}

TEST(Pki, MakesFilesEveryStackAccepts) {
  Folder f;
  const auto made = ensure_pki(f.path, small_spec());
  EXPECT_EQ(made.size(), 7u);  // the CA and 3 identities x 2 stacks
  for (auto stack : {bus::Stack::kFastDds, bus::Stack::kCyclone}) {
    for (const char* name : {"control", "console", "recorder"}) {
      EXPECT_NO_THROW(bus::checked_security_files(config_for(f.path, name, stack))) << name;
    }
  }
  const auto report = check_pki(f.path);
  EXPECT_FALSE(report.expired);
  EXPECT_EQ(report.lines.size(), 7u);
  EXPECT_EQ(fs::status(f.path + "/ca.key.pem").permissions() & fs::perms::others_read, fs::perms::none);
}

TEST(Pki, SecondRunKeepsValidIdentitiesAndAddsNewOnes) {
  Folder f;
  ensure_pki(f.path, small_spec());
  const std::string cert = read(f.path + "/identities/control.fast.cert.pem");
  EXPECT_TRUE(ensure_pki(f.path, small_spec()).empty());
  EXPECT_EQ(read(f.path + "/identities/control.fast.cert.pem"), cert);
  const auto made = ensure_pki(f.path, PkiSpec{{{"health", {Role::kHealth}, {5}}}, 30});
  EXPECT_EQ(made.size(), 2u);
  const std::string permissions = read(f.path + "/permissions.xml");
  EXPECT_FALSE(grant_of(permissions, "control").empty()) << "earlier identities keep their grants";
  EXPECT_FALSE(grant_of(permissions, "health").empty());
}

// Fast 2.9 <-> Cyclone 0.10 handshakes only work when Cyclone has the lower
// GUID prefix, whose first byte is 0x80 | (SHA-256(DER subject)[0] >> 1).
TEST(Pki, CycloneSubjectsHashBelowFastOnes) {
  Folder f;
  ensure_pki(f.path, small_spec());
  for (const char* name : {"control", "console", "recorder"}) {
    for (auto stack : {bus::Stack::kFastDds, bus::Stack::kCyclone}) {
      const auto files = bus::security_files_in(f.path, name, stack);
      const auto cert = ossl::read_certificate(files.certificate);
      ASSERT_TRUE(cert);
      unsigned char* der = nullptr;
      const int size = i2d_X509_NAME(X509_get_subject_name(cert.get()), &der);
      unsigned char md[32];
      SHA256(der, static_cast<std::size_t>(size), md);
      OPENSSL_free(der);
      EXPECT_EQ(md[0] < 0x80, stack == bus::Stack::kCyclone) << name << " " << bus::to_string(stack);
    }
  }
}

TEST(Pki, PermissionsFollowTheAccessTable) {
  Folder f;
  ensure_pki(f.path, small_spec());
  const std::string permissions = read(f.path + "/permissions.xml");
  const std::string console = grant_of(permissions, "console");
  EXPECT_NE(console.find("<publish>\n          <topics><topic>mvip/mode_command</topic></topics>"), std::string::npos)
      << console;
  const std::string control = grant_of(permissions, "control");
  for (const char* t : {"mvip/wrench_command", "mvip/monitor/wrench_command", "mvip/platform_telemetry",
                        "mvip/health_status"}) {
    EXPECT_NE(control.find(std::string("<topic>") + t + "</topic>"), std::string::npos) << t;
  }
  EXPECT_EQ(control.find("mvip/mode_command"), std::string::npos);
  EXPECT_EQ(grant_of(permissions, "recorder").find("<publish>"), std::string::npos) << "the recorder writes nothing";
  EXPECT_NE(console.find("<domains><id>5</id></domains>"), std::string::npos);
}

TEST(Pki, GovernanceEncryptsTheCommandPathAndLeavesTheLoopUnprotectedByDefault) {
  const std::string g = governance_xml();
  const auto rule = [&](const std::string& topic) {
    const auto at = g.find("<topic_expression>" + topic + "</topic_expression>");
    return at == std::string::npos ? std::string() : g.substr(at, g.find("</topic_rule>", at) - at);
  };
  EXPECT_NE(rule("mvip/mode_command").find("<data_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_NE(rule("mvip/command_ack").find("<metadata_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_NE(rule("mvip/sensor_frame").find("<data_protection_kind>NONE"), std::string::npos);
  EXPECT_NE(g.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(g.find("<discovery_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_NE(g.find("<liveliness_protection_kind>ENCRYPT"), std::string::npos);
  for (const auto& row : bus::access_table()) EXPECT_FALSE(rule(std::string(row.topic.name)).empty()) << row.topic.name;
}

TEST(Pki, LoopProtectionChangesOnlyTheTopicsTheTableLeavesUnprotected) {
  for (const auto p : {bus::Protection::kSign, bus::Protection::kEncrypt}) {
    const std::string g = governance_xml(p);
    const auto rule = [&](const std::string& topic) {
      const auto at = g.find("<topic_expression>" + topic + "</topic_expression>");
      return g.substr(at, g.find("</topic_rule>", at) - at);
    };
    const std::string kind = std::string("<data_protection_kind>") + bus::to_string(p);
    EXPECT_NE(rule("mvip/sensor_frame").find(kind), std::string::npos) << kind;
    EXPECT_NE(rule("mvip/coil_currents").find(kind), std::string::npos) << kind;
    EXPECT_NE(rule("mvip/mode_command").find("<data_protection_kind>ENCRYPT"), std::string::npos);
  }
}

TEST(Pki, RefusesBadIdentityNamesAndLeavesTheFolderAlone) {
  Folder f;
  ensure_pki(f.path, small_spec());
  const std::string before = read(f.path + "/permissions.p7s");
  EXPECT_THROW(ensure_pki(f.path, PkiSpec{{{"bad,name", {Role::kGround}, {5}}}, 30}), PkiError);
  EXPECT_THROW(ensure_pki(f.path, PkiSpec{{{"nodomain", {Role::kGround}, {}}}, 30}), PkiError);
  EXPECT_EQ(read(f.path + "/permissions.p7s"), before);
}

// tests/fuzz/regressions/pki_files: a domain in identities.list that is
// not a number, or does not fit a domain id, is a PkiError naming the file.
TEST(Pki, BadDomainInTheIdentityListIsAPkiError) {
  Folder f;
  fs::create_directories(f.path);
  for (const char* domains : {"x", "5x", "4294967296", "-1"}) {
    std::ofstream(f.path + "/identities.list") << "health health " << domains << "\n";
    try {
      load_identity_list(f.path);
      ADD_FAILURE() << domains << " was accepted";
    } catch (const PkiError& e) {
      EXPECT_NE(std::string(e.what()).find("identities.list: domain '" + std::string(domains) + "'"), std::string::npos)
          << e.what();
    }
  }
  std::ofstream(f.path + "/identities.list") << "health health 0,232\n";
  EXPECT_EQ(load_identity_list(f.path).at(0).domains, (std::vector<std::uint32_t>{0, 232}));
}

}  // namespace
}  // namespace mvip::pki
