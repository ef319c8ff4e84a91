// The sensing loop thread neither allocates nor takes a lock: 100,000 frames
// through SensingNode on the in-memory bus, with housekeeping running
// alongside at 100 Hz, counted by the probes on the loop thread only.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "frames.hpp"
#include "mvip/bus/topics.hpp"
#include "mvip/runtime/testing/fake_bus.hpp"
#include "mvip/runtime/testing/loop_drive.hpp"
#include "mvip/runtime/testing/loop_probe.hpp"
#include "mvip/sensing/sensing_node.hpp"

namespace mvip::sensing {
namespace {

// The probes themselves: a loop thread that does allocate and lock is seen
// doing it (so the zeros below mean something).
TEST(SensingLoopThread, ProbesSeeAnAllocationAndALockOnALoopThread) {
  runtime::testing::LoopProbe probe;
  std::mutex mutex;
  std::atomic<bool> done{false};
  {
    runtime::LoopThread thread("loop-probe", {}, [&](const std::atomic<bool>&) {
      void* p = ::operator new(64);  // a direct call: never elided like a new-expression may be
      { std::lock_guard lock(mutex); }
      ::operator delete(p);
      done = true;
    });
    while (!done) std::this_thread::yield();
  }
  const auto counts = probe.counts();
  EXPECT_EQ(counts.probed_threads, 1u);
  EXPECT_GE(counts.allocations, 1u);
  EXPECT_GE(counts.mutex_locks, 1u);
}

TEST(SensingLoopThread, HundredThousandCyclesWithoutAllocationOrLock) {
  runtime::testing::FakeParticipant bus;
  runtime::testing::LoopProbe probe;
  const core::PlatformConfig platform;
  auto frames = bus.create_writer(bus::topics::kSensorFrame);
  auto estimates = bus.create_reader(bus::topics::kStateEstimate);
  auto monitor = bus.create_reader(bus::topics::kStateEstimateMonitor);
  SensingNode node(runtime::NodeContext{bus, platform, "sensing"});

  const auto pose = test::off_centre_pose();
  const std::uint64_t done = runtime::testing::drive_loop(
      node, *frames, *estimates, {},
      [&](std::uint64_t k) {
        auto f = test::frame_at(platform, k + 1, pose);
        f.stamp_ns = runtime::monotonic_ns();
        return f;
      },
      [](const msg::StateEstimate& e, std::uint64_t k) { return e.sensor_seq == k + 1; });
  const auto counts = probe.counts();
  node.stop(runtime::monotonic_ns());

  EXPECT_EQ(done, 100'000u);
  EXPECT_EQ(counts.probed_threads, 1u);
  EXPECT_EQ(counts.allocations, 0u);
  EXPECT_EQ(counts.mutex_locks, 0u);
  std::vector<msg::StateEstimate> decimated;
  monitor->take_data(decimated);
  EXPECT_FALSE(decimated.empty());  // the 100 Hz monitor hand-off ran (the fake keeps the newest 64)
}

}  // namespace
}  // namespace mvip::sensing
