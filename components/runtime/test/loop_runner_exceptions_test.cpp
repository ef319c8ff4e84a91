// A loop cycle that throws does not end the loop: LoopRunner counts it, the
// next input is answered as usual, and the count reaches HealthStatus
// (loop_exceptions) with the next housekeeping report. On the in-memory bus.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "mvip/bus/topics.hpp"
#include "mvip/runtime/loop_runner.hpp"
#include "mvip/runtime/testing/fake_bus.hpp"

namespace mvip::runtime {
namespace {

using namespace std::chrono_literals;

// Answers every even frame; throws on every odd one.
class HalfBrokenStage final : public LoopStage<msg::SensorFrame, msg::StateEstimate> {
 public:
  bool step(const msg::SensorFrame& in, std::uint64_t, msg::StateEstimate& out) override {
    ++steps;
    if (in.seq % 2 == 1) throw std::runtime_error("odd frame " + std::to_string(in.seq));
    out.seq = in.seq;
    out.sensor_seq = in.seq;
    return true;
  }
  void publish_status(std::uint64_t) override {}
  void report(std::uint64_t, LoopReport&) override {}
  std::atomic<std::uint64_t> steps{0};
};

bool eventually(const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

TEST(LoopRunnerExceptions, AreCountedTheLoopGoesOnAndHealthStatusSaysHowMany) {
  testing::FakeParticipant bus;
  const core::PlatformConfig platform;
  auto frames = bus.create_writer(bus::topics::kSensorFrame);
  auto estimates = bus.create_reader(bus::topics::kStateEstimate);
  auto health = bus.create_reader(bus::topics::kHealthStatus);
  HalfBrokenStage stage;
  LoopRunner<msg::SensorFrame, msg::StateEstimate> runner(
      NodeContext{bus, platform, "half-broken"},
      {bus::topics::kSensorFrame, bus::topics::kStateEstimate, bus::topics::kStateEstimateMonitor}, stage);

  constexpr std::uint64_t kFrames = 10;
  std::vector<msg::StateEstimate> answers;
  for (std::uint64_t k = 1; k <= kFrames; ++k) {  // one at a time: the loop keeps only the newest
    msg::SensorFrame f;
    f.seq = k;
    f.stamp_ns = monotonic_ns();
    frames->write(f);
    ASSERT_TRUE(eventually([&] { return stage.steps.load() == k; })) << "frame " << k << " never stepped";
  }
  eventually([&] {  // the last answer leaves after its step began
    estimates->take_data(answers);
    return answers.size() >= kFrames / 2;
  });
  ASSERT_EQ(answers.size(), kFrames / 2) << "every even frame answered, odd ones not";
  EXPECT_EQ(answers.back().sensor_seq, kFrames);
  EXPECT_EQ(runner.report().errors(), kFrames / 2);

  runner.housekeeping(monotonic_ns());
  std::vector<msg::HealthStatus> reports;
  health->take_data(reports);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back().component_name, "half-broken");
  EXPECT_EQ(reports.back().loop_exceptions, kFrames / 2);
  runner.stop(monotonic_ns());
}

}  // namespace
}  // namespace mvip::runtime
