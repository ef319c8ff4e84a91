// mvip-cpu-poller [--cpus LIST] [--run-for S]: one SCHED_IDLE poller per CPU
// (cpu_poller.hpp); the launcher starts it on a computer
// whose descriptor says keep_awake: true.
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

#include "cpu_poller.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  mvip::latency::CpuPollerOptions o;
  std::string cpus;
  CLI::App app{"mvip-cpu-poller: keep every CPU from halting with a SCHED_IDLE poller (host-floor benchmark)"};
  app.add_option("--cpus", cpus, "comma-separated CPU numbers (default: every CPU this process may use)");
  app.add_option("--run-for", o.run_for_s, "stop by itself after this many seconds")->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
    if (!cpus.empty()) o.cpus = mvip::latency::parse_cpu_list(cpus);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "mvip-cpu-poller: " << e.what() << std::endl;
    return 2;
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  try {
    mvip::latency::poll_cpus(o, g_stop);
  } catch (const std::exception& e) {
    std::cerr << "mvip-cpu-poller: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
