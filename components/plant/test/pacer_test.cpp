// The pacers against a fake clock and transport: lock-step waits for each
// frame's own answer, resends the frame unchanged on a timeout and gives up
// after its bound; real-time keeps the beat and applies the newest currents.
#include <gtest/gtest.h>

#include <functional>
#include <utility>

#include "mvip/plant/pacer.hpp"
#include "plant_fixture.hpp"

namespace mvip::plant {
namespace {

constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint64_t kPeriod = 500'000;

// Time passes only when the pacer sleeps or waits; answers arrive at scripted times.
class FakeIo final : public PacerIo {
 public:
  std::uint64_t now = 1'000 * kMs;
  std::vector<msg::SensorFrame> published;
  std::vector<std::uint64_t> sleeps;
  std::vector<std::pair<std::uint64_t, msg::CoilCurrents>> arrivals;  // (arrival time, sample)
  std::function<void(const msg::SensorFrame&)> on_publish;
  std::optional<msg::Mode> mode;
  std::uint64_t publish_cost_ns = 0;

  std::uint64_t now_ns() override { return now; }
  void sleep_until(std::uint64_t t) override {
    sleeps.push_back(t);
    now = std::max(now, t);
  }
  void publish(const msg::SensorFrame& f) override {
    published.push_back(f);
    now += publish_cost_ns;
    if (on_publish) on_publish(f);
  }
  std::optional<msg::CoilCurrents> take_currents() override {
    std::optional<msg::CoilCurrents> newest;
    for (auto it = arrivals.begin(); it != arrivals.end();) {
      if (it->first <= now) {
        newest = it->second;
        it = arrivals.erase(it);
      } else {
        ++it;
      }
    }
    return newest;
  }
  std::optional<msg::Mode> take_mode() override { return std::exchange(mode, std::nullopt); }
  void wait_for_currents(std::uint64_t deadline) override {
    std::uint64_t t = deadline;
    for (const auto& a : arrivals) t = std::min(t, std::max(a.first, now));
    now = std::max(now, t);
  }
  // Answers frame `seq` `delay` after each publish of it.
  void answer_after(std::uint64_t delay, const core::Vec8& amps = core::Vec8::Zero()) {
    on_publish = [this, delay, amps](const msg::SensorFrame& f) {
      arrivals.emplace_back(now + delay, test::currents(amps, f.seq));
    };
  }
  std::size_t publishes_of(std::uint64_t seq) const {
    return static_cast<std::size_t>(
        std::count_if(published.begin(), published.end(), [&](const auto& f) { return f.seq == seq; }));
  }
};

class LockstepPacerTest : public ::testing::Test {
 protected:
  PlantSimulator sim{core::PlatformConfig{}, PlantSimulatorConfig{}};
  LockstepPacer pacer{};
  FakeIo io;
};

TEST_F(LockstepPacerTest, AdvancesOneFramePerAnswerAndAppliesTheAnsweredCurrents) {
  io.answer_after(2 * kMs, core::Vec8::Constant(0.25));
  for (int k = 0; k < 5; ++k) {
    const auto timing = pacer.step(sim, io);
    EXPECT_EQ(timing.done_ns - timing.input_ns, 2 * kMs);
  }
  ASSERT_EQ(io.published.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(io.published[k].seq, k + 1);
  EXPECT_EQ(pacer.resends(), 0u);
  EXPECT_NEAR(sim.truth().applied_currents_a[0], 0.25, 1e-4);
  EXPECT_DOUBLE_EQ(sim.time_s(), 5 * sim.period_s());
}

TEST_F(LockstepPacerTest, ResendsTheSameFrameAfter50msAndProceedsOnItsAnswer) {
  io.answer_after(1 * kMs);
  pacer.step(sim, io);
  io.on_publish = [this](const msg::SensorFrame& f) {
    if (f.seq == 2 && io.publishes_of(2) == 1) io.arrivals.emplace_back(io.now + 70 * kMs, test::currents(core::Vec8::Zero(), 2));
  };
  const std::uint64_t start = io.now;
  pacer.step(sim, io);
  EXPECT_EQ(io.publishes_of(2), 2u);  // the original and one resend at 50 ms
  EXPECT_EQ(pacer.resends(), 1u);
  EXPECT_EQ(io.published[1], io.published[2]);  // unchanged, stamp included
  EXPECT_EQ(io.now - start, 70 * kMs);
  io.answer_after(1 * kMs);
  pacer.step(sim, io);
  EXPECT_EQ(io.published.back().seq, 3u);
}

TEST_F(LockstepPacerTest, StopsWithAnErrorAfterOneSecondWithoutAnswer) {
  io.answer_after(1 * kMs);
  pacer.step(sim, io);
  io.on_publish = nullptr;
  const std::uint64_t start = io.now;
  try {
    pacer.step(sim, io);
    FAIL() << "the pacer waited for ever";
  } catch (const PacingError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor_seq 2 within 1000 ms"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io.now - start, 1000 * kMs);
  EXPECT_EQ(io.publishes_of(2), 20u);  // at 0, 50, ..., 950 ms
  EXPECT_EQ(pacer.resends(), 19u);
  for (std::size_t k = 2; k < io.published.size(); ++k) EXPECT_EQ(io.published[k], io.published[1]);
  EXPECT_DOUBLE_EQ(sim.time_s(), 2 * sim.period_s());  // did not advance past the unanswered frame
}

TEST_F(LockstepPacerTest, IgnoresAnswersToOtherFrames) {
  io.answer_after(1 * kMs);
  pacer.step(sim, io);
  io.on_publish = [this](const msg::SensorFrame& f) {
    io.arrivals.emplace_back(io.now + 1 * kMs, test::currents(core::Vec8::Constant(0.9), f.seq - 1));  // stale
    io.arrivals.emplace_back(io.now + 3 * kMs, test::currents(core::Vec8::Constant(0.7), f.seq));
  };
  const std::uint64_t start = io.now;
  pacer.step(sim, io);
  EXPECT_EQ(io.now - start, 3 * kMs);
  EXPECT_NEAR(sim.truth().applied_currents_a[4], 0.7, 1e-4);
}

TEST_F(LockstepPacerTest, GivesTheFirstFrameTheLongerStartupBound) {
  EXPECT_THROW(pacer.step(sim, io), PacingError);
  EXPECT_EQ(io.now - 1'000 * kMs, 10'000 * kMs);
  EXPECT_EQ(io.publishes_of(1), 200u);
}

TEST_F(LockstepPacerTest, AppliesTheModeBeforeTheFrame) {
  io.answer_after(1 * kMs);
  io.mode = msg::Mode::kLevitate;
  pacer.step(sim, io);
  EXPECT_FALSE(sim.status().locked);
}

TEST_F(LockstepPacerTest, CappedAtRealTimeItPublishesNoFasterThanThePeriod) {
  LockstepConfig capped;
  capped.min_frame_interval_ns = kPeriod;
  LockstepPacer capped_pacer(capped);
  io.answer_after(kPeriod / 10);  // the loop answers ten times faster than real time
  const std::uint64_t t0 = io.now;
  for (int k = 0; k < 4; ++k) capped_pacer.step(sim, io);
  ASSERT_EQ(io.published.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(io.published[k].stamp_ns, t0 + (k + 1) * kPeriod) << k;
  EXPECT_DOUBLE_EQ(sim.time_s(), 4 * sim.period_s());  // platform time == wall time
}

TEST_F(LockstepPacerTest, CappedItWaitsOutAStalledLoopAndThenDoesNotBurst) {
  LockstepConfig capped;
  capped.min_frame_interval_ns = kPeriod;
  LockstepPacer capped_pacer(capped);
  io.answer_after(kPeriod / 10);
  capped_pacer.step(sim, io);
  io.answer_after(40 * kMs);  // the flight software frozen for 40 ms: the frame waits, no watchdog
  capped_pacer.step(sim, io);
  const std::uint64_t after_stall = io.now;
  io.answer_after(kPeriod / 10);
  capped_pacer.step(sim, io);
  capped_pacer.step(sim, io);
  EXPECT_EQ(io.published[2].stamp_ns, after_stall + kPeriod);  // re-anchored on the present
  EXPECT_EQ(io.published[3].stamp_ns, after_stall + 2 * kPeriod);
  EXPECT_EQ(capped_pacer.resends(), 0u);
  EXPECT_DOUBLE_EQ(sim.time_s(), 4 * sim.period_s());
}

TEST(LockstepPacerConfig, RefusesZeroOrInconsistentBounds) {
  EXPECT_THROW(LockstepPacer(LockstepConfig{0, kMs, kMs}), std::invalid_argument);
  EXPECT_THROW(LockstepPacer(LockstepConfig{2 * kMs, kMs, kMs}), std::invalid_argument);
  EXPECT_THROW(make_pacer("sometimes", kPeriod), std::invalid_argument);
}

TEST(RealtimePacerTest, WakesEveryPeriodOnTheAbsoluteScheduleAndAppliesTheNewestCurrents) {
  PlantSimulator sim{core::PlatformConfig{}, PlantSimulatorConfig{}};
  RealtimePacer pacer(kPeriod);
  FakeIo io;
  const std::uint64_t t0 = io.now;
  io.arrivals.emplace_back(t0 + kPeriod + 1, test::currents(core::Vec8::Constant(0.1)));
  io.arrivals.emplace_back(t0 + kPeriod + 2, test::currents(core::Vec8::Constant(0.4)));
  io.publish_cost_ns = 100'000;  // the loop's own work must not shift the schedule
  const auto first = pacer.step(sim, io);
  EXPECT_EQ(sim.truth().applied_currents_a, core::Vec8::Zero());
  const auto second = pacer.step(sim, io);
  EXPECT_NEAR(sim.truth().applied_currents_a[7], 0.4, 1e-4);
  pacer.step(sim, io);
  EXPECT_EQ(io.sleeps, (std::vector<std::uint64_t>{t0 + kPeriod, t0 + 2 * kPeriod, t0 + 3 * kPeriod}));
  EXPECT_EQ(first.input_ns, t0 + kPeriod);
  EXPECT_EQ(second.done_ns, t0 + 2 * kPeriod);  // stamped at publish
  EXPECT_EQ(io.published[1].stamp_ns, t0 + 2 * kPeriod);
  EXPECT_EQ(pacer.overruns(), 0u);
}

TEST(RealtimePacerTest, ReAnchorsInsteadOfBurstingAfterFallingFarBehind) {
  PlantSimulator sim{core::PlatformConfig{}, PlantSimulatorConfig{}};
  RealtimePacer pacer(kPeriod);
  FakeIo io;
  const std::uint64_t t0 = io.now;
  io.publish_cost_ns = 20 * kPeriod;  // one stall of 10 ms
  pacer.step(sim, io);
  io.publish_cost_ns = 0;
  pacer.step(sim, io);
  EXPECT_EQ(pacer.overruns(), 1u);
  EXPECT_EQ(io.sleeps.back(), t0 + kPeriod + 20 * kPeriod + kPeriod);
}

}  // namespace
}  // namespace mvip::plant
