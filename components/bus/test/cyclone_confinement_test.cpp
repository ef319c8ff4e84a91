// The Cyclone backend refuses every configuration that could let the
// participant announce itself beyond the configured interfaces, with a
// ConfinementError that says what is wrong, and accepts the confined ones in
// every accepted form (file://, plain path, inline XML).
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include "bus_test_support.hpp"

namespace mvip::bus::bustest {
namespace {

// A complete confined configuration with pieces that each test replaces.
struct Xml {
  std::string domain_attr = R"( Id="any")";
  std::string multicast = "<AllowMulticast>false</AllowMulticast>";
  std::string interfaces = R"(<Interfaces><NetworkInterface name="lo"/></Interfaces>)";
  std::string peers = R"(<Peers><Peer address="127.0.0.1"/></Peers>)";
  std::string in_domain;  // after <Discovery>, inside <Domain>
  std::string extra;
  std::string text() const {
    return "<?xml version=\"1.0\"?>\n<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain" + domain_attr + "><General>" +
           interfaces + multicast + "</General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
           "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>" + peers + "</Discovery>" + in_domain + "</Domain>" + extra +
           "</CycloneDDS>";
  }
};

std::string write_file(const std::string& text, const std::string& stem) {
  const std::string path = ::testing::TempDir() + "/" + stem + "_" + std::to_string(::getpid()) + ".xml";
  std::ofstream(path) << text;
  return path;
}

// Returns the ConfinementError message, or "" when a participant was created.
std::string refusal(const std::string& uri) {
  ParticipantConfig c = cyclone_config("cyclone_confinement");
  c.cyclone_uri = uri;
  try {
    create_participant(c);
  } catch (const ConfinementError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& uri, const std::string& expected_words) {
  const std::string what = refusal(uri);
  ASSERT_FALSE(what.empty()) << "accepted: " << uri;
  EXPECT_NE(what.find(expected_words), std::string::npos) << what;
}

TEST(CycloneConfinement, EmptyUriIsRefused) { expect_refused("", "empty"); }
TEST(CycloneConfinement, BlankUriIsRefused) { expect_refused("  \n", "empty"); }

TEST(CycloneConfinement, MissingFileIsRefusedNamingIt) {
  expect_refused("file:///nonexistent/mvip-cyclone.xml", "/nonexistent/mvip-cyclone.xml");
  expect_refused("/nonexistent/mvip-cyclone.xml", "cannot be read");
}

TEST(CycloneConfinement, MalformedXmlIsRefused) {
  std::string text = Xml{}.text();
  text.resize(text.size() - 5);  // cut the closing tag
  expect_refused("file://" + write_file(text, "malformed"), "malformed XML");
}

TEST(CycloneConfinement, MulticastAllowedIsRefused) {
  Xml x;
  x.multicast = "<AllowMulticast>true</AllowMulticast>";
  expect_refused(x.text(), "AllowMulticast is 'true'");
  x.multicast = "<AllowMulticast>spdp</AllowMulticast>";
  expect_refused(x.text(), "AllowMulticast is 'spdp'");
}

TEST(CycloneConfinement, MulticastLeftAtDefaultIsRefused) {
  Xml x;
  x.multicast.clear();
  expect_refused(x.text(), "AllowMulticast is not set");
}

TEST(CycloneConfinement, NoExplicitInterfaceIsRefused) {
  Xml x;
  x.interfaces.clear();
  expect_refused(x.text(), "NetworkInterface");
  x.interfaces = R"(<Interfaces><NetworkInterface autodetermine="true"/></Interfaces>)";
  expect_refused(x.text(), "NetworkInterface");
}

TEST(CycloneConfinement, NoPeerIsRefused) {
  Xml x;
  x.peers.clear();
  expect_refused(x.text(), "Peer");
}

TEST(CycloneConfinement, ConfinementForAnotherDomainOnlyIsRefused) {
  Xml x;
  x.domain_attr = R"( Id="5")";  // Cyclone would use its defaults for domain 11
  expect_refused(x.text(), "no <Domain> applies to domain 11");
}

TEST(CycloneConfinement, LaterDomainThatReenablesMulticastIsRefused) {
  Xml x;
  x.extra = "<Domain><General><AllowMulticast>default</AllowMulticast></General></Domain>";
  expect_refused(x.text(), "AllowMulticast is 'default'");
}

TEST(CycloneConfinement, SettingsOutsideDomainAreRefused) {
  Xml x;
  x.extra = "<General><AllowMulticast>true</AllowMulticast></General>";
  expect_refused(x.text(), "outside <Domain>");
}

TEST(CycloneConfinement, EnvironmentExpansionIsRefused) {
  Xml x;
  x.peers = R"(<Peers><Peer address="${MVIP_PEER}"/></Peers>)";
  expect_refused(x.text(), "'$'");
}

TEST(CycloneConfinement, ConfinedConfigIsAcceptedInEveryForm) {
  const std::string path = write_file(Xml{}.text(), "confined");
  for (const std::string& uri : {"file://" + path, path, Xml{}.text()}) {
    EXPECT_EQ(refusal(uri), "") << uri;
  }
}

const std::string kSharedMemory = "<SharedMemory><Enable>true</Enable></SharedMemory>";

TEST(CycloneConfinement, SharedMemoryDoesNotExcuseMulticastOrAMissingInterface) {
  Xml x;
  x.in_domain = kSharedMemory;
  x.multicast = "<AllowMulticast>true</AllowMulticast>";
  expect_refused(x.text(), "AllowMulticast is 'true'");
  x = Xml{};
  x.in_domain = kSharedMemory;
  x.interfaces.clear();
  expect_refused(x.text(), "NetworkInterface");
  x = Xml{};
  x.in_domain = kSharedMemory;
  x.peers.clear();
  expect_refused(x.text(), "Peer");
}

TEST(CycloneConfinement, SharedMemoryEnableMustBeABoolean) {
  Xml x;
  x.in_domain = "<SharedMemory><Enable>maybe</Enable></SharedMemory>";
  expect_refused(x.text(), "SharedMemory/Enable is 'maybe'");
}

bool roudi_socket_present() {
  struct stat st {};
  return ::stat("/tmp/roudi", &st) == 0;
}

// Confined + shared memory passes the confinement check; what decides then
// is iceoryx's RouDi: without it the bus refuses (a BusError that says to
// start iox-roudi) instead of letting iceoryx wait for it.
TEST(CycloneConfinement, ShippedSharedMemoryFileIsConfinedAndNeedsRoudi) {
  ParticipantConfig c = cyclone_config("cyclone_shm");
  c.cyclone_uri = "file://" MVIP_DDS_CONFIG_DIR "/cyclonedds-loopback-shm.xml";
  if (roudi_socket_present()) GTEST_SKIP() << "an iceoryx RouDi runs on this host: the refusal cannot be shown";
  try {
    create_participant(c);
    FAIL() << "created a shared-memory participant without RouDi";
  } catch (const ConfinementError& e) {
    FAIL() << "the shipped shared-memory configuration was refused as unconfined: " << e.what();
  } catch (const BusError& e) {
    EXPECT_NE(std::string(e.what()).find("no iceoryx RouDi daemon answers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cyclonedds-loopback-shm.xml"), std::string::npos) << e.what();
  }
  EXPECT_EQ(refusal(Xml{}.text()), "");  // the refusal left no half-created domain behind
}

TEST(CycloneConfinement, ShippedLoopbackFileIsAccepted) {
  ::unsetenv("CYCLONEDDS_URI");
  const ParticipantConfig c = cyclone_config("cyclone_shipped");
  EXPECT_NE(c.cyclone_uri.find("cyclonedds-loopback.xml"), std::string::npos);
  EXPECT_EQ(refusal(c.cyclone_uri), "");
}

TEST(CycloneConfinement, RefusalLeavesNothingBehind) {
  ASSERT_NE(refusal(""), "");
  EXPECT_EQ(refusal(Xml{}.text()), "");  // the domain was not half-created by the refusal
}

// Cyclone would read CYCLONEDDS_URI only for a domain created without a
// configuration; the bus always passes one, so a stray variable is ignored.
TEST(CycloneConfinement, StrayCycloneddsUriIsIgnored) {
  ::setenv("CYCLONEDDS_URI", "file:///nonexistent/stray.xml", 1);
  EXPECT_EQ(refusal(Xml{}.text()), "");
  ::unsetenv("CYCLONEDDS_URI");
}

TEST(CycloneConfinement, DifferentConfigForAnExistingDomainIsRefused) {
  ParticipantConfig first = cyclone_config("cyclone_first");
  first.cyclone_uri = Xml{}.text();
  auto p = create_participant(first);
  Xml other;
  other.peers = R"(<Peers><Peer address="127.0.0.1"/><Peer address="127.0.0.2"/></Peers>)";
  ParticipantConfig second = first;
  second.cyclone_uri = other.text();
  try {
    create_participant(second);
    FAIL() << "expected BusError";
  } catch (const BusError& e) {
    EXPECT_NE(std::string(e.what()).find("different configuration"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::bus::bustest
