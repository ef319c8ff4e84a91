#include "mvip/bus/shm_files.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>

namespace mvip::bus::shm {
namespace {

constexpr const char* kSegmentPrefix = "fast_datasharing_";
constexpr std::size_t kPatternMax = 64;  // "fast_datasharing_" + 35 + "_"

std::string pattern_of(std::string_view prefix) { return kSegmentPrefix + std::string(prefix) + "_"; }

struct Dirent64 {  // the kernel's linux_dirent64
  std::uint64_t d_ino;
  std::int64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

// Calls on_match(dir_fd, name) for every entry of `dir` whose name starts
// with `pattern`. Async-signal-safe (open, getdents64, close): the signal
// and terminate paths use it as well as the ordinary ones.
template <class F>
void for_each_match(const char* dir, const char* pattern, F&& on_match) {
  const int fd = ::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  const std::size_t n = std::strlen(pattern);
  alignas(8) char buffer[8192];
  for (;;) {
    const long got = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
    if (got <= 0) break;
    for (long at = 0; at < got;) {
      const auto* entry = reinterpret_cast<const Dirent64*>(buffer + at);
      if (std::strncmp(entry->d_name, pattern, n) == 0) on_match(fd, entry->d_name);
      at += entry->d_reclen;
    }
  }
  ::close(fd);
}

std::size_t unlink_matching(const char* dir, const char* pattern) {
  std::size_t removed = 0;
  for_each_match(dir, pattern, [&](int fd, const char* name) {
    if (::unlinkat(fd, name, 0) == 0) ++removed;
  });
  return removed;
}

// The live participants of this process, readable from a signal handler.
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 live
  char pattern[kPatternMax] = {};
};
constexpr std::size_t kSlots = 16;
Slot g_slots[kSlots];

void remove_all_own() noexcept {
  for (auto& slot : g_slots) {
    if (slot.state.load() == 2) unlink_matching(kShmDir, slot.pattern);
  }
}

std::terminate_handler g_previous_terminate = nullptr;

void on_terminate() {
  remove_all_own();
  if (g_previous_terminate != nullptr) g_previous_terminate();
  std::abort();
}

extern "C" void on_fatal_signal(int sig) {
  remove_all_own();
  ::raise(sig);  // SA_RESETHAND: the default action now, once this handler returns
}

// Only where the process left the default (termination without cleanup):
// a handler of the process's own (runtime::install_shutdown_handlers, which
// stops gracefully) is never replaced.
void install_if_default(int sig) {
  struct sigaction current {};
  if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) return;
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  ::sigaction(sig, &action, nullptr);
}

void install_exit_paths() {
  static std::once_flag once;
  std::call_once(once, [] {
    g_previous_terminate = std::set_terminate(on_terminate);
    std::atexit(remove_all_own);
    install_if_default(SIGINT);
    install_if_default(SIGTERM);
  });
}

}  // namespace

std::string guid_prefix_text(const std::array<std::uint8_t, 12>& prefix) {
  std::string text;
  char byte[4];
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    std::snprintf(byte, sizeof byte, i == 0 ? "%02x" : ".%02x", prefix[i]);
    text += byte;
  }
  return text;
}

std::vector<std::string> files_of(std::string_view prefix, const std::string& dir) {
  std::vector<std::string> names;
  for_each_match(dir.c_str(), pattern_of(prefix).c_str(), [&](int, const char* name) { names.emplace_back(name); });
  return names;
}

std::size_t remove_files_of(std::string_view prefix, const std::string& dir) {
  return unlink_matching(dir.c_str(), pattern_of(prefix).c_str());
}

std::size_t remove_files_listed_in(const std::string& manifest, const std::string& dir) {
  std::ifstream in(manifest);
  if (!in) return 0;
  std::size_t removed = 0;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) removed += remove_files_of(line, dir);
  }
  std::error_code ec;
  std::filesystem::remove(manifest, ec);
  return removed;
}

void register_own(std::string_view prefix) {
  const std::string pattern = pattern_of(prefix);
  if (const char* manifest = std::getenv(kManifestVariable); manifest != nullptr && *manifest != '\0') {
    std::ofstream(manifest, std::ios::app) << prefix << "\n";
  }
  if (pattern.size() >= kPatternMax) return;
  install_exit_paths();
  for (auto& slot : g_slots) {
    int expected = 0;
    if (!slot.state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slot.pattern, pattern.c_str(), pattern.size() + 1);
    slot.state.store(2);
    return;
  }
}

void release_own(std::string_view prefix) {
  const std::string pattern = pattern_of(prefix);
  unlink_matching(kShmDir, pattern.c_str());
  for (auto& slot : g_slots) {
    if (slot.state.load() == 2 && pattern == slot.pattern) {
      slot.state.store(0);
      return;
    }
  }
}

}  // namespace mvip::bus::shm
