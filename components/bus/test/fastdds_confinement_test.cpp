// The Fast DDS backend refuses every configuration that could announce the
// participant off the configured interfaces, and with the shipped profile
// binds nothing but loopback.
#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "bus_test_support.hpp"
#include "mvip/bus/detail/confinement.hpp"

namespace mvip::bus {
namespace {

using namespace bustest;
namespace fs = std::filesystem;

// Fast DDS keeps every loaded profile for the life of the process, so each
// file gets its own profile name.
std::string write_profile_file(const std::string& stem, const std::string& xml) {
  const fs::path dir = fs::temp_directory_path() / ("mvip_fast_confine_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / (stem + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

std::string participant_xml(const std::string& profile, const std::string& transport_extra,
                            const std::string& builtin) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors><transport_descriptor>
    <transport_id>)" + profile + R"(_udp</transport_id><type>UDPv4</type>)" + transport_extra + R"(
  </transport_descriptor></transport_descriptors>
  <participant profile_name=")" + profile + R"("><rtps>
    <useBuiltinTransports>)" + builtin + R"(</useBuiltinTransports>
    <userTransports><transport_id>)" + profile + R"(_udp</transport_id></userTransports>
  </rtps></participant>
</profiles></dds>
)";
}
const std::string kWhitelist = "<interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>";

// The ConfinementError message of creating a participant from `config`, or
// "" when none was thrown.
std::string refusal(const ParticipantConfig& config) {
  try {
    create_participant(config);
  } catch (const ConfinementError& e) {
    return e.what();
  }
  return "";
}

ParticipantConfig with_profile(const std::string& file, const std::string& profile) {
  auto c = fast_config("confine");
  c.fastdds_profile_file = file;
  c.fastdds_profile_name = profile;
  return c;
}

#define EXPECT_MENTIONS(message, text) \
  EXPECT_NE((message).find(text), std::string::npos) << "message: " << (message)

TEST(FastConfinement, MissingProfileFileIsRefused) {
  const std::string file = "/nonexistent/mvip/fastdds.xml";
  const auto msg = refusal(with_profile(file, "mvip_participant"));
  EXPECT_MENTIONS(msg, file);
  EXPECT_MENTIONS(msg, "does not exist");
}

TEST(FastConfinement, MalformedXmlIsRefused) {
  const auto file = write_profile_file("malformed", "<dds><profiles><participant profile_name=\"x\">");
  const auto msg = refusal(with_profile(file, "x"));
  EXPECT_MENTIONS(msg, file);
  EXPECT_MENTIONS(msg, "not a valid Fast DDS XML profile");
}

TEST(FastConfinement, BuiltinTransportsOnAreRefused) {
  const auto file = write_profile_file("builtin_on", participant_xml("mvip_builtin_on", kWhitelist, "true"));
  const auto msg = refusal(with_profile(file, "mvip_builtin_on"));
  EXPECT_MENTIONS(msg, file);
  EXPECT_MENTIONS(msg, "useBuiltinTransports true");
}

TEST(FastConfinement, UdpTransportWithoutWhitelistIsRefused) {
  const auto file = write_profile_file("no_whitelist", participant_xml("mvip_no_whitelist", "", "false"));
  const auto msg = refusal(with_profile(file, "mvip_no_whitelist"));
  EXPECT_MENTIONS(msg, file);
  EXPECT_MENTIONS(msg, "empty interfaceWhiteList");
}

TEST(FastConfinement, UnknownProfileNameIsRefused) {
  auto c = fast_config("confine");
  c.fastdds_profile_name = "no_such_profile";
  const auto msg = refusal(c);
  EXPECT_MENTIONS(msg, c.fastdds_profile_file);
  EXPECT_MENTIONS(msg, "no participant profile named 'no_such_profile'");
}

TEST(FastConfinement, DiscoveryServerEnvironmentIsRefused) {
  ::setenv("ROS_DISCOVERY_SERVER", "192.0.2.1:11811", 1);
  const auto msg = refusal(fast_config("confine"));
  ::unsetenv("ROS_DISCOVERY_SERVER");
  EXPECT_MENTIONS(msg, "ROS_DISCOVERY_SERVER");
}

TEST(FastConfinement, WhitelistedProfileIsAccepted) {
  const auto file = write_profile_file("whitelisted", participant_xml("mvip_whitelisted", kWhitelist, "false"));
  EXPECT_NE(create_participant(with_profile(file, "mvip_whitelisted")), nullptr);
}

// A profile with the given transport descriptors (ids `<profile>_<n>`) and
// extra <rtps> content, for the transport and locator rules.
std::string transports_xml(const std::string& profile, const std::vector<std::string>& descriptors,
                           const std::string& rtps_extra = "") {
  std::string list, ids;
  for (std::size_t i = 0; i < descriptors.size(); ++i) {
    const std::string id = profile + "_" + std::to_string(i);
    list += "<transport_descriptor><transport_id>" + id + "</transport_id>" + descriptors[i] + "</transport_descriptor>";
    ids += "<transport_id>" + id + "</transport_id>";
  }
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors>)" + list + R"(</transport_descriptors>
  <participant profile_name=")" + profile + R"("><rtps>
    <useBuiltinTransports>false</useBuiltinTransports>
    <userTransports>)" + ids + "</userTransports>" + rtps_extra + R"(
  </rtps></participant>
</profiles></dds>
)";
}
const std::string kShm = "<type>SHM</type>";
const std::string kConfinedUdp = "<type>UDPv4</type>" + kWhitelist;
std::string locator(const std::string& address) {
  return "<locator><udpv4><address>" + address + "</address></udpv4></locator>";
}

TEST(FastConfinement, SharedMemoryNextToWhitelistedUdpIsAccepted) {
  const auto file = write_profile_file("shm_udp", transports_xml("mvip_shm_udp", {kShm, kConfinedUdp}));
  auto pub = create_participant(with_profile(file, "mvip_shm_udp"));
  auto sub = create_participant(with_profile(file, "mvip_shm_udp"));
  auto reader = sub->create_reader(topics::kCoilCurrents);
  auto writer = pub->create_writer(topics::kCoilCurrents);
  // Best effort: a sample written before the reader has matched the writer
  // is not delivered, so both sides must have matched.
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
  ASSERT_TRUE(reader->wait_for_writers(1, 5000ms));
  msg::CoilCurrents sample{};
  sample.seq = 7;
  writer->write(sample);
  const auto got = take_at_least(*reader, 1);
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front().data.seq, 7u);
}

TEST(FastConfinement, SharedMemoryWithoutUdpIsRefused) {
  const auto file = write_profile_file("shm_only", transports_xml("mvip_shm_only", {kShm}));
  const auto msg = refusal(with_profile(file, "mvip_shm_only"));
  EXPECT_MENTIONS(msg, file);
  EXPECT_MENTIONS(msg, "no whitelisted UDPv4 transport");
}

TEST(FastConfinement, SharedMemoryDoesNotExcuseAnUnwhitelistedUdp) {
  const auto file = write_profile_file("shm_open_udp", transports_xml("mvip_shm_open_udp", {kShm, "<type>UDPv4</type>"}));
  EXPECT_MENTIONS(refusal(with_profile(file, "mvip_shm_open_udp")), "empty interfaceWhiteList");
}

TEST(FastConfinement, MulticastLocatorsAreRefused) {
  const auto meta = write_profile_file(
      "meta_multicast", transports_xml("mvip_meta_multicast", {kConfinedUdp},
                                       "<builtin><metatrafficMulticastLocatorList>" + locator("239.255.0.1") +
                                           "</metatrafficMulticastLocatorList></builtin>"));
  EXPECT_MENTIONS(refusal(with_profile(meta, "mvip_meta_multicast")), "multicast locator list");
  const auto user = write_profile_file(
      "user_multicast", transports_xml("mvip_user_multicast", {kShm, kConfinedUdp},
                                       "<defaultMulticastLocatorList>" + locator("239.255.0.2") +
                                           "</defaultMulticastLocatorList>"));
  EXPECT_MENTIONS(refusal(with_profile(user, "mvip_user_multicast")), "multicast locator list");
}

TEST(FastConfinement, UnicastLocatorOutsideTheWhitelistIsRefused) {
  const auto file = write_profile_file(
      "foreign_locator", transports_xml("mvip_foreign_locator", {kShm, kConfinedUdp},
                                        "<defaultUnicastLocatorList>" + locator("192.0.2.7") +
                                            "</defaultUnicastLocatorList>"));
  const auto msg = refusal(with_profile(file, "mvip_foreign_locator"));
  EXPECT_MENTIONS(msg, "192.0.2.7");
  EXPECT_MENTIONS(msg, "not a whitelisted UDPv4 address");
}

TEST(FastConfinement, DataSharingSettingIsReadFromTheEnvironment) {
  ::setenv("MVIP_FASTDDS_DATA_SHARING", "off", 1);
  EXPECT_FALSE(detail::fastdds_data_sharing());
  EXPECT_NE(create_participant(fast_config("ds_off")), nullptr);
  ::setenv("MVIP_FASTDDS_DATA_SHARING", "on", 1);
  try {
    create_participant(fast_config("ds_bad"));
    FAIL() << "accepted MVIP_FASTDDS_DATA_SHARING=on";
  } catch (const BusError& e) {
    EXPECT_MENTIONS(std::string(e.what()), "valid values are auto, off");
  }
  ::unsetenv("MVIP_FASTDDS_DATA_SHARING");
  EXPECT_TRUE(detail::fastdds_data_sharing());
}

// ---- what the process really binds

std::set<std::string> own_socket_inodes() {
  std::set<std::string> inodes;
  DIR* dir = ::opendir("/proc/self/fd");
  if (dir == nullptr) return inodes;
  while (const dirent* entry = ::readdir(dir)) {
    char target[128] = {};
    const std::string link = std::string("/proc/self/fd/") + entry->d_name;
    const auto n = ::readlink(link.c_str(), target, sizeof(target) - 1);
    const std::string t(target, n > 0 ? static_cast<std::size_t>(n) : 0);
    if (t.rfind("socket:[", 0) == 0) inodes.insert(t.substr(8, t.size() - 9));
  }
  ::closedir(dir);
  return inodes;
}

// Local addresses (hex, as the kernel prints them) of the UDP sockets in
// `table` whose inode is one of ours.
std::vector<std::string> own_udp_addresses(const std::string& table, const std::set<std::string>& inodes) {
  std::vector<std::string> addresses;
  std::ifstream in(table);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state, queues, timer, retr, uid, timeout, inode;
    fields >> slot >> local >> remote >> state >> queues >> timer >> retr >> uid >> timeout >> inode;
    if (inodes.count(inode) != 0) addresses.push_back(local.substr(0, local.find(':')));
  }
  return addresses;
}

void expect_only_loopback_sockets(const ParticipantConfig& pub_config, const ParticipantConfig& sub_config) {
  auto pub = create_participant(pub_config);
  auto sub = create_participant(sub_config);
  auto reader = sub->create_reader(topics::kPlatformTelemetry);
  auto writer = pub->create_writer(topics::kPlatformTelemetry);
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));

  const auto inodes = own_socket_inodes();
  const auto v4 = own_udp_addresses("/proc/net/udp", inodes);
  const auto v6 = own_udp_addresses("/proc/net/udp6", inodes);
  ASSERT_FALSE(v4.empty()) << "found none of Fast DDS's UDP sockets: the check would prove nothing";
  for (const auto& a : v4) EXPECT_EQ(a, "0100007F") << "UDPv4 socket bound to " << a << ", not 127.0.0.1";
  for (const auto& a : v6) {
    const bool loopback = a == "00000000000000000000000001000000" || a == "0000000000000000FFFF00000100007F";
    EXPECT_TRUE(loopback) << "UDPv6 socket bound to " << a << ", not loopback";
  }
}

TEST(FastConfinement, ParticipantAndEndpointsBindOnlyLoopback) {
  expect_only_loopback_sockets(fast_config("sockets_pub"), fast_config("sockets_sub"));
}

TEST(FastConfinement, ShippedSharedMemoryProfileBindsOnlyLoopback) {
  const std::string file = MVIP_DDS_CONFIG_DIR "/fastdds-loopback-shm.xml";
  expect_only_loopback_sockets(with_profile(file, "mvip_participant"), with_profile(file, "mvip_participant"));
}

}  // namespace
}  // namespace mvip::bus
