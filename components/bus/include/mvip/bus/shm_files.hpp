// The shared-memory files a Fast DDS participant leaves in /dev/shm, and who
// removes them. With data sharing (AUTO, the default) Fast DDS 2.9 makes one
// segment per writer and per reader of a plain type, named
// "fast_datasharing_<participant GUID prefix>_<entity id>" (measured:
// "fast_datasharing_01.0f.78.fd.15.7d.e6.4e.00.00.00.00_0.0.3.3"); it
// removes them when it deletes the endpoints, but a process that dies
// without deleting them (kill -9, std::terminate) leaves them. The
// prefix is the participant's GUID prefix as Fast DDS prints it: vendor,
// host, the low 16 bits of the pid, random bytes, participant id (measured
// unsecured); with DDS Security it derives from the certificate. Either way
// only the process itself knows for sure which files are its own. Hence:
//  - the process: each participant's files are removed when the participant
//    is deleted, and, for a process ended by an uncaught exception
//    (std::terminate), SIGINT/SIGTERM without a handler of its own, or exit()
//    with participants still alive, by a handler installed with the first
//    participant (async-signal-safe: raw getdents64 and unlinkat);
//  - whoever started it: MVIP_SHM_MANIFEST names a file the process appends
//    each participant's prefix to, so that a launcher can remove what a
//    killed child (kill -9) left: those files and no one else's.
// The confined profiles have no Fast DDS SHM transport (fastrtps_* port
// files) and Cyclone DDS makes no files of its own (with iceoryx, RouDi owns
// the segments and reclaims a dead client's share).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mvip::bus::shm {

inline constexpr const char* kShmDir = "/dev/shm";
inline constexpr const char* kManifestVariable = "MVIP_SHM_MANIFEST";

// "01.0f.78.fd.15.7d.e6.4e.00.00.00.00".
std::string guid_prefix_text(const std::array<std::uint8_t, 12>& prefix);

// Names (not paths) of the files in `dir` that belong to the participant of `prefix`.
std::vector<std::string> files_of(std::string_view prefix, const std::string& dir = kShmDir);
// Removes them; returns how many it removed.
std::size_t remove_files_of(std::string_view prefix, const std::string& dir = kShmDir);

// Removes the files of every prefix listed in `manifest` (one per line), then
// the manifest; returns how many files it removed (0 when there is none).
std::size_t remove_files_listed_in(const std::string& manifest, const std::string& dir = kShmDir);

// A participant of this process: its files go when it goes (release_own) or
// when the process ends by another path (see above). Appends the prefix to
// $MVIP_SHM_MANIFEST when set. At most 16 live participants are watched
// (a process has one or two); more are still cleaned by release_own.
void register_own(std::string_view prefix);
void release_own(std::string_view prefix);

}  // namespace mvip::bus::shm
