// Cyclone DDS shared memory goes through iceoryx, whose applications
// register with the RouDi daemon. Without RouDi, iceoryx's registration
// waits (and later terminates the process) instead of returning an error, so
// the bus looks for RouDi first and refuses with a message that says what to
// start.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "cyclone_confinement.hpp"
#include "mvip/bus/participant_config.hpp"

namespace mvip::bus::cyclone {

namespace {

// iceoryx 2.0 (Debian's): RouDi's datagram socket, one per host.
constexpr const char* kRoudiSocket = "/tmp/roudi";

// A datagram connect() sends nothing; it succeeds only while a process has
// the socket bound (ECONNREFUSED for a stale file, ENOENT without one).
bool roudi_answers() {
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, kRoudiSocket, sizeof(address.sun_path) - 1);
  const bool connected = ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return connected;
}

}  // namespace

void require_roudi(const std::string& source) {
  if (roudi_answers()) return;
  throw BusError("Cyclone DDS configuration " + source +
                 " enables SharedMemory (iceoryx) but no iceoryx RouDi daemon answers at " + kRoudiSocket +
                 ": start iox-roudi (mvip-launch does for a partition with shared_memory: true) or use "
                 "deployment/dds/cyclonedds-loopback.xml");
}

}  // namespace mvip::bus::cyclone
