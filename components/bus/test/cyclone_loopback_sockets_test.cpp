// Cyclone with the shipped configuration opens UDP sockets only on the
// loopback address or the wildcard address (it cannot bind its unicast
// receive sockets to 127.0.0.1; it sends from 127.0.0.1 to 127.0.0.1 peers),
// and no IPv6 socket at all. Read from /proc: the sockets this process owns.
#include <dirent.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "bus_test_support.hpp"

namespace mvip::bus::bustest {
namespace {

std::set<std::string> socket_inodes_of_this_process() {
  std::set<std::string> inodes;
  DIR* dir = ::opendir("/proc/self/fd");
  if (dir == nullptr) return inodes;
  while (dirent* e = ::readdir(dir)) {
    char target[256] = {};
    const std::string link = std::string("/proc/self/fd/") + e->d_name;
    const ssize_t n = ::readlink(link.c_str(), target, sizeof target - 1);
    const std::string t(target, n > 0 ? static_cast<std::size_t>(n) : 0);
    if (t.rfind("socket:[", 0) == 0) inodes.insert(t.substr(8, t.size() - 9));
  }
  ::closedir(dir);
  return inodes;
}

struct UdpSocket {
  std::string local;  // hex address:port as in /proc/net/udp
};

std::vector<UdpSocket> udp_sockets(const char* table, const std::set<std::string>& mine) {
  std::vector<UdpSocket> out;
  std::ifstream in(table);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string sl, local, remote, st, queues, tr, retr, uid, timeout, inode;
    f >> sl >> local >> remote >> st >> queues >> tr >> retr >> uid >> timeout >> inode;
    if (mine.count(inode)) out.push_back({local});
  }
  return out;
}

TEST(CycloneLoopback, EveryUdpSocketIsOnLoopbackOrWildcardAndNoneIsIpv6) {
  auto p = create_participant(cyclone_config("cyclone_sockets"));
  auto writer = p->create_writer(topics::kModeState);
  auto reader = p->create_reader(topics::kModeState);
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));
  const auto mine = socket_inodes_of_this_process();
  const auto v4 = udp_sockets("/proc/net/udp", mine);
  ASSERT_FALSE(v4.empty()) << "Cyclone opened no UDP socket?";
  int loopback = 0;
  for (const auto& s : v4) {
    const std::string addr = s.local.substr(0, 8);  // little-endian hex IPv4
    std::cout << "cyclone udp socket " << s.local << '\n';  // recorded for docs/interop.md
    EXPECT_TRUE(addr == "0100007F" || addr == "00000000") << "bound to " << s.local;
    loopback += addr == "0100007F";
  }
  std::cout << v4.size() << " UDP sockets, " << loopback << " bound to 127.0.0.1\n";
  EXPECT_TRUE(udp_sockets("/proc/net/udp6", mine).empty());
}

}  // namespace
}  // namespace mvip::bus::bustest
