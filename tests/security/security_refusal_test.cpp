// A participant refuses to start, naming the file, when its security files
// are missing, expired, not signed by the CA or not its own; on both stacks,
// before the vendor library sees them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mvip/bus/security.hpp"
#include "openssl_objects.hpp"
#include "security_test_support.hpp"

namespace mvip::security_test {
namespace {

namespace fs = std::filesystem;
using bus::Role;
using bus::Stack;

constexpr std::uint32_t kDomain = 60;

pki::PkiSpec spec() {
  return {{{"control", {Role::kControl}, {kDomain}}, {"console", {Role::kGround}, {kDomain}}}, 30};
}

class SecurityRefusal : public ::testing::TestWithParam<Stack> {
 protected:
  // A fresh folder per case: the cases damage it.
  SecurityRefusal() : folder_("refusal-" + std::to_string(counter_++), spec()) {}
  std::string dir() const { return folder_.path(); }
  bus::ParticipantConfig config(const std::string& name) const { return secured_config(dir(), name, GetParam(), kDomain); }
  bus::SecurityFiles files(const std::string& name) const { return bus::security_files_in(dir(), name, GetParam()); }

  // create_participant must throw SecurityError naming `file` and saying `what`.
  void expect_refused(const bus::ParticipantConfig& c, const std::string& file, const std::string& what) const {
    try {
      bus::create_participant(c);
      ADD_FAILURE() << "participant '" << c.name << "' started";
    } catch (const bus::SecurityError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'" + file + "'"), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
      EXPECT_NE(m.find("participant '" + c.name + "'"), std::string::npos) << m;
    }
  }

 private:
  static inline int counter_ = 0;
  PkiFolder folder_;
};

TEST_P(SecurityRefusal, StartsWithItsOwnFiles) { EXPECT_NE(bus::create_participant(config("control")), nullptr); }

TEST_P(SecurityRefusal, MissingIdentity) {
  expect_refused(config("sensing"), files("sensing").certificate, "is missing");
}

TEST_P(SecurityRefusal, MissingGovernance) {
  fs::remove(files("control").governance);
  expect_refused(config("control"), files("control").governance, "is missing");
}

TEST_P(SecurityRefusal, IdentityFromAnotherCa) {
  PkiFolder other("refusal-other-ca", spec());
  const auto theirs = bus::security_files_in(other.path(), "control", GetParam());
  fs::copy_file(theirs.certificate, files("control").certificate, fs::copy_options::overwrite_existing);
  fs::copy_file(theirs.private_key, files("control").private_key, fs::copy_options::overwrite_existing);
  expect_refused(config("control"), files("control").certificate, "is not signed by the CA");
}

TEST_P(SecurityRefusal, PermissionsSignedByAnotherCa) {
  PkiFolder other("refusal-other-perm", spec());
  fs::copy_file(other.path() + "/permissions.p7s", files("control").permissions, fs::copy_options::overwrite_existing);
  expect_refused(config("control"), files("control").permissions, "is not signed by the CA");
}

TEST_P(SecurityRefusal, TamperedPermissions) {
  std::string text;
  {
    std::ifstream in(files("control").permissions);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("<default>DENY</default>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 23, "<default>ALLOW</default>");
  std::ofstream(files("control").permissions, std::ios::trunc) << text;
  expect_refused(config("control"), files("control").permissions, "is not signed by the CA");
}

TEST_P(SecurityRefusal, SomeoneElsesIdentity) {
  fs::copy_file(files("console").certificate, files("control").certificate, fs::copy_options::overwrite_existing);
  fs::copy_file(files("console").private_key, files("control").private_key, fs::copy_options::overwrite_existing);
  expect_refused(config("control"), files("control").certificate, "is the identity of 'console'");
}

TEST_P(SecurityRefusal, TheOtherStacksIdentity) {
  const Stack other = GetParam() == Stack::kFastDds ? Stack::kCyclone : Stack::kFastDds;
  const auto theirs = bus::security_files_in(dir(), "control", other);
  fs::copy_file(theirs.certificate, files("control").certificate, fs::copy_options::overwrite_existing);
  fs::copy_file(theirs.private_key, files("control").private_key, fs::copy_options::overwrite_existing);
  expect_refused(config("control"), files("control").certificate, "is for stack");
}

TEST_P(SecurityRefusal, KeyOfAnotherIdentity) {
  fs::copy_file(files("console").private_key, files("control").private_key, fs::copy_options::overwrite_existing);
  expect_refused(config("control"), files("control").private_key, "is not the key of");
}

TEST_P(SecurityRefusal, ExpiredIdentity) {
  const auto ca = pki::ossl::read_certificate(dir() + "/ca.pem");
  const auto ca_key = pki::ossl::read_key(dir() + "/ca.key.pem");
  const std::string unit = bus::stack_unit_prefix(GetParam()) + "0";
  auto key = pki::ossl::make_key();
  auto cert = pki::ossl::make_certificate({{{"O", "MVIP"}, {"OU", unit}, {"CN", "control"}}, 99, std::chrono::seconds(-30), false},
                                          key.get(), ca.get(), ca_key.get());
  pki::ossl::write_certificate(files("control").certificate, cert.get());
  pki::ossl::write_key(files("control").private_key, key.get());
  expect_refused(config("control"), files("control").certificate, "has expired");
}

TEST_P(SecurityRefusal, NoSecurityFolder) {
  auto c = config("control");
  c.security_dir.clear();
  try {
    bus::create_participant(c);
    ADD_FAILURE() << "started without a security folder";
  } catch (const bus::SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("MVIP_SECURITY_DIR"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(BothStacks, SecurityRefusal, ::testing::Values(Stack::kFastDds, Stack::kCyclone),
                         [](const auto& info) { return std::string(bus::to_string(info.param)); });

}  // namespace
}  // namespace mvip::security_test
