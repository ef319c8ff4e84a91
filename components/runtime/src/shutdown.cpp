#include "mvip/runtime/shutdown.hpp"

#include <atomic>
#include <csignal>
#include <thread>

namespace mvip::runtime {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }
}  // namespace

void install_shutdown_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool shutdown_requested() { return g_stop.load(); }

void request_shutdown() { g_stop.store(true); }

bool wait_for_shutdown(std::chrono::nanoseconds d) {
  const auto until = std::chrono::steady_clock::now() + d;
  while (!g_stop.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= until) return false;
    std::this_thread::sleep_for(std::min<std::chrono::nanoseconds>(until - now, std::chrono::milliseconds(10)));
  }
  return true;
}

}  // namespace mvip::runtime
