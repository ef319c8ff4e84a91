#include "cpu_poller.hpp"

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cstring>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace mvip::latency {
namespace {

// Pins the calling thread and drops it to SCHED_IDLE; an empty string when both worked.
std::string become_idle_poller(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (int e = ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set); e != 0) {
    return "cannot pin a thread to CPU " + std::to_string(cpu) + ": " + std::strerror(e);
  }
  sched_param none{};
  if (int e = ::pthread_setschedparam(::pthread_self(), SCHED_IDLE, &none); e != 0) {
    return "cannot give the poller of CPU " + std::to_string(cpu) + " SCHED_IDLE: " + std::strerror(e);
  }
  return {};
}

// Spins until stopped, until another poller failed (a half-awake host would
// hide the cause), or until `until`.
void poll_until(const std::atomic<bool>& stop, const std::atomic<bool>& failed,
                std::chrono::steady_clock::time_point until) {
  using clock = std::chrono::steady_clock;
  while (!stop.load(std::memory_order_relaxed) && !failed.load(std::memory_order_relaxed) && clock::now() < until) {
    for (int i = 0; i < 4096; ++i) __builtin_ia32_pause();  // spin without hammering the clock
  }
}

}  // namespace

std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> cpus;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::size_t used = 0;
    int cpu = -1;
    try {
      cpu = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || cpu < 0 || cpu >= CPU_SETSIZE) {
      throw std::invalid_argument("'" + item + "' in the CPU list '" + text + "' is not a CPU number (0.." +
                                  std::to_string(CPU_SETSIZE - 1) + ")");
    }
    cpus.push_back(cpu);
  }
  if (cpus.empty()) throw std::invalid_argument("the CPU list is empty");
  return cpus;
}

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) != 0) throw std::runtime_error("sched_getaffinity failed");
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  }
  return cpus;
}

void poll_cpus(const CpuPollerOptions& options, const std::atomic<bool>& stop) {
  const auto cpus = options.cpus.empty() ? allowed_cpus() : options.cpus;
  const auto until = options.run_for_s > 0.0
                         ? std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                  std::chrono::duration<double>(options.run_for_s))
                         : std::chrono::steady_clock::time_point::max();
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::string problems;
  std::vector<std::thread> pollers;
  for (int cpu : cpus) {
    pollers.emplace_back([&, cpu] {
      if (auto problem = become_idle_poller(cpu); !problem.empty()) {
        std::lock_guard lock(mutex);
        problems += (problems.empty() ? "" : "; ") + problem;
        failed.store(true);
        return;
      }
      poll_until(stop, failed, until);
    });
  }
  for (auto& t : pollers) t.join();
  if (failed.load()) throw std::runtime_error(problems);
}

}  // namespace mvip::latency
