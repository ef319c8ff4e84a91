// mvip-bus-probe: what the real backends do on a loop thread per write and
// per take (a measurement, not a test; docs/performance.md, "The loop
// thread"). For each stack: two participants in this process (writer and
// reader, as a loop hop between processes has them), a StateEstimate
// written and taken N times by one thread with the allocation / mutex
// probes on, counted per write and per take (wait not counted).
//   /work/wt/nsrun <ns> build/components/runtime/mvip-bus-probe [N] [fast|cyclone]
// (tests/latency/count-hop-instructions.sh runs it under callgrind: the
// instructions of one hop on every thread of the process, load-independent.)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/test_participant.hpp"
#include "mvip/runtime/testing/loop_probe.hpp"

namespace {

using mvip::runtime::testing::LoopProbe;

struct PerOp {
  std::uint64_t allocations = 0;
  std::uint64_t locks = 0;
};

void measure(const char* stack, int n) {
  auto a = mvip::runtime::make_test_participant(std::string("bus_probe_w_") + stack, 59, stack);
  auto b = mvip::runtime::make_test_participant(std::string("bus_probe_w_") + stack, 59, stack);
  auto writer = a->create_writer(mvip::bus::topics::kStateEstimate);
  auto reader = b->create_reader(mvip::bus::topics::kStateEstimate);
  if (!writer->wait_for_readers(1, std::chrono::seconds(10))) {
    std::printf("%s: reader never matched\n", stack);
    return;
  }
  LoopProbe probe;
  PerOp write, take;
  int taken = 0;
  std::thread loop([&] {
    std::vector<mvip::bus::Sample<mvip::msg::StateEstimate>> got;
    got.reserve(64);
    mvip::msg::StateEstimate e;
    LoopProbe::count_this_thread(true);
    for (int i = 0; i < n; ++i) {
      e.seq = static_cast<std::uint64_t>(i + 1);
      e.stamp_ns = mvip::runtime::monotonic_ns();
      auto c0 = probe.counts();
      writer->write(e);
      auto c1 = probe.counts();
      write.allocations += c1.allocations - c0.allocations;
      write.locks += c1.mutex_locks - c0.mutex_locks;
      if (!reader->wait(std::chrono::milliseconds(100))) continue;
      c0 = probe.counts();
      got.clear();
      taken += static_cast<int>(reader->take(got, 64));
      c1 = probe.counts();
      take.allocations += c1.allocations - c0.allocations;
      take.locks += c1.mutex_locks - c0.mutex_locks;
    }
    LoopProbe::count_this_thread(false);
  });
  loop.join();
  std::printf("%-8s %d writes, %d samples taken: per write %.2f allocations %.2f mutex locks; per take %.2f allocations %.2f mutex locks\n",
              stack, n, taken, double(write.allocations) / n, double(write.locks) / n, double(take.allocations) / n,
              double(take.locks) / n);
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  const std::string only = argc > 2 ? argv[2] : "";
  if (!only.empty() && only != "fast" && only != "cyclone") {
    std::fprintf(stderr, "mvip-bus-probe: stack must be fast or cyclone, got '%s'\n", only.c_str());
    return 2;
  }
  if (only.empty() || only == "fast") measure("fast", n);
  if (only.empty() || only == "cyclone") measure("cyclone", n);
  return 0;
}
