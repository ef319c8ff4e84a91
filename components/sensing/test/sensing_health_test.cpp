// The health the sensing node reports, from the estimator and the clock.
#include <gtest/gtest.h>

#include "frames.hpp"
#include "mvip/sensing/sensing_health.hpp"

namespace mvip::sensing {
namespace {

using test::frame_at;
using S = msg::ComponentState;
constexpr std::uint64_t kMs = 1'000'000;

TEST(SensingHealth, StartingUntilTheFirstFrameThenNominal) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  SensingHealthMonitor mon;
  EXPECT_EQ(mon.assess(est, 0, 5 * kMs).state, S::kStarting);
  msg::StateEstimate out;
  est.update(frame_at(p, 1, core::Vec6::Zero()), out);
  const auto a = mon.assess(est, 6 * kMs, 7 * kMs);
  EXPECT_EQ(a.state, S::kNominal);
  EXPECT_TRUE(a.detail.empty());
}

TEST(SensingHealth, InvalidChannelsDegradeAndAreNamed) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  SensingHealthMonitor mon;
  auto f = frame_at(p, 1, core::Vec6::Zero());
  f.valid_mask &= static_cast<std::uint16_t>(~((1u << 1) | (1u << 10)));
  msg::StateEstimate out;
  est.update(f, out);
  const auto a = mon.assess(est, kMs, kMs);
  EXPECT_EQ(a.state, S::kDegraded);
  EXPECT_EQ(a.detail, "invalid channels: psd p2y, stator_accel y; pose held");
}

TEST(SensingHealth, AccelerometerOnlyFaultDoesNotClaimAHeldPose) {
  EXPECT_EQ(invalid_channel_names(kAllChannelBits & ~(1u << 6)), "floater_accel x");
}

TEST(SensingHealth, SilenceBeyondTheStaleLimitDegrades) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  SensingHealthMonitor mon;  // stale after 100 ms
  msg::StateEstimate out;
  est.update(frame_at(p, 1, core::Vec6::Zero()), out);
  EXPECT_EQ(mon.assess(est, 10 * kMs, 100 * kMs).state, S::kNominal);
  const auto a = mon.assess(est, 10 * kMs, 111 * kMs);
  EXPECT_EQ(a.state, S::kDegraded);
  EXPECT_NE(a.detail.find("no sensor frame"), std::string::npos);
}

TEST(SensingHealth, LossAboveTheAllowedFractionDegradesForTheNextWindow) {
  const core::PlatformConfig p;
  StateEstimator est(p);
  SensingHealthMonitor mon;  // 1 s windows, 1 % allowed
  msg::StateEstimate out;
  std::uint64_t seq = 0;
  auto feed = [&](int frames, int skip_every) {
    for (int i = 0; i < frames; ++i) {
      seq += (skip_every && i % skip_every == 0) ? 2 : 1;
      est.update(frame_at(p, seq, core::Vec6::Zero()), out);
    }
  };
  mon.assess(est, 0, 1);       // opens the first window
  feed(1000, 0);
  EXPECT_EQ(mon.assess(est, 1000 * kMs, 1000 * kMs).state, S::kNominal);
  feed(1000, 200);             // 5 lost of 1005: 0.5 %
  EXPECT_EQ(mon.assess(est, 2000 * kMs, 2000 * kMs).state, S::kNominal);
  feed(1000, 20);              // 50 lost of 1050: 4.8 %
  const auto a = mon.assess(est, 3000 * kMs, 3000 * kMs);
  EXPECT_EQ(a.state, S::kDegraded);
  EXPECT_NE(a.detail.find("sequence gaps"), std::string::npos);
  feed(1000, 0);
  EXPECT_EQ(mon.assess(est, 4000 * kMs, 4000 * kMs).state, S::kNominal);
}

}  // namespace
}  // namespace mvip::sensing
