#include "mvip/runtime/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace mvip::runtime {
namespace {

constexpr std::size_t kStackPrefaultBytes = 256 * 1024;  // well above the loop's deepest call chain

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

int parse_int(const std::string& text, const char* name, int lo, int hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi) {
    throw std::invalid_argument(std::string(name) + "='" + text + "': expected an integer " + std::to_string(lo) +
                                ".." + std::to_string(hi));
  }
  return static_cast<int>(v);
}

std::vector<int> parse_cpus(const std::string& text) {
  std::vector<int> cpus;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) cpus.push_back(parse_int(item, "MVIP_RT_CPUS", 0, CPU_SETSIZE - 1));
  if (cpus.empty()) throw std::invalid_argument("MVIP_RT_CPUS is set but empty");
  return cpus;
}

std::string limit_text(int resource) {
  rlimit l{};
  if (::getrlimit(resource, &l) != 0) return "unknown";
  return l.rlim_cur == RLIM_INFINITY ? "unlimited" : std::to_string(l.rlim_cur);
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int c : v) s += (s.empty() ? "" : ",") + std::to_string(c);
  return s;
}

std::string apply_affinity(const std::vector<int>& cpus) {
  const long online = ::sysconf(_SC_NPROCESSORS_CONF);
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) {
    if (c >= online) {
      return "CPU affinity " + join(cpus) + " refused: CPU " + std::to_string(c) + " does not exist (this computer has " +
             std::to_string(online) + ", 0.." + std::to_string(online - 1) + ")";
    }
    CPU_SET(c, &set);
  }
  const int rc = ::pthread_setaffinity_np(::pthread_self(), sizeof(set), &set);
  if (rc == 0) return {};
  return "CPU affinity " + join(cpus) + " refused (" + std::strerror(rc) + "): CPU not available to this process (cpuset)";
}

std::string apply_fifo(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  const int rc = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &param);
  if (rc == 0) return {};
  return "SCHED_FIFO priority " + std::to_string(priority) + " refused (" + std::strerror(rc) +
         "): needs CAP_SYS_NICE or RLIMIT_RTPRIO >= " + std::to_string(priority) + " (RLIMIT_RTPRIO is " +
         limit_text(RLIMIT_RTPRIO) + ")";
}

// Touches the stack the loop will use, so that no page fault (and no
// allocation of a page by the kernel) happens in a cycle later.
void prefault_stack() {
  volatile unsigned char buffer[kStackPrefaultBytes];
  for (std::size_t i = 0; i < sizeof(buffer); i += 4096) buffer[i] = 0;
}

}  // namespace

std::optional<int> RealtimeSettings::supervision_priority() const {
  if (!priority) return std::nullopt;
  return std::max(1, *priority - kSupervisionBelowLoop);
}

RealtimeSettings realtime_from_environment() {
  RealtimeSettings s;
  if (const auto p = env("MVIP_RT_PRIORITY"); !p.empty()) s.priority = parse_int(p, "MVIP_RT_PRIORITY", 1, 99);
  if (const auto c = env("MVIP_RT_CPUS"); !c.empty()) s.cpus = parse_cpus(c);
  if (const auto m = env("MVIP_RT_MLOCK"); !m.empty()) s.lock_memory = parse_int(m, "MVIP_RT_MLOCK", 0, 1) == 1;
  const auto r = env("MVIP_RT_REQUIRED");
  if (r == "optional") s.required = false;
  else if (r.empty() || r == "required") s.required = true;
  else throw std::invalid_argument("MVIP_RT_REQUIRED='" + r + "': expected required or optional");
  return s;
}

std::string apply_process_realtime(const RealtimeSettings& s) {
  if (!s.lock_memory) return {};
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {};
  const std::string problem = std::string("mlockall(MCL_CURRENT|MCL_FUTURE) refused (") + std::strerror(errno) +
                              "): needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK (now " + limit_text(RLIMIT_MEMLOCK) +
                              " bytes)";
  if (s.required) throw RealtimeError(problem);
  return problem;
}

std::string apply_thread_realtime(const RealtimeSettings& s) {
  std::string problems;
  auto note = [&](std::string p) {
    if (!p.empty()) problems += (problems.empty() ? "" : "; ") + p;
  };
  if (!s.cpus.empty()) note(apply_affinity(s.cpus));
  if (s.priority) note(apply_fifo(*s.priority));
  if (s.lock_memory) prefault_stack();
  return problems;
}

std::string describe(const RealtimeSettings& s) {
  if (!s.any()) return "normal scheduling";
  std::string d;
  auto add = [&](const std::string& part) { d += (d.empty() ? "" : ", ") + part; };
  if (s.priority) add("SCHED_FIFO " + std::to_string(*s.priority));
  if (!s.cpus.empty()) add("cpus " + join(s.cpus));
  if (s.lock_memory) add("mlockall");
  add(s.required ? "required" : "optional");
  return d;
}

RealtimeSettings start_process_realtime(const std::string& process_name) {
  const RealtimeSettings settings = realtime_from_environment();
  if (!settings.any()) return settings;
  const std::string problem = apply_process_realtime(settings);
  if (!problem.empty()) spdlog::warn("{}: real-time settings optional, running without: {}", process_name, problem);
  spdlog::info("{}: loop threads: {}", process_name, describe(settings));
  return settings;
}

void start_supervision_realtime(const std::string& process_name, const RealtimeSettings& settings) {
  const auto priority = settings.supervision_priority();
  if (!priority) return;
  // The loops' priority first: a refusal then names the priority the
  // descriptor asked for; lowering to the supervision priority is always allowed.
  std::string problem = apply_fifo(*settings.priority);
  if (problem.empty()) problem = apply_fifo(*priority);
  if (problem.empty()) {
    spdlog::info("{}: supervision and DDS threads: SCHED_FIFO {}", process_name, *priority);
  } else if (settings.required) {
    throw RealtimeError("main thread: " + problem);
  } else {
    spdlog::warn("{}: real-time settings optional, running without: {}", process_name, problem);
  }
}

}  // namespace mvip::runtime
