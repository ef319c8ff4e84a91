// The contour's reference is the control's own SetpointProgram replayed frame
// by frame: at the centre until the start time, then the ramp to the rim and
// the circle, exactly as the control law computes it from the frame count.
#include "scenarios/contour.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "figures.hpp"

namespace mvip::verification {
namespace {

TEST(ContourReference, ReplaysTheCircleFromItsPlatformStartTime) {
  RunRecord rec;
  for (std::uint64_t f = 1; f <= 2000 * 20; ++f) rec.frames.push_back(FrameRecord{f});
  const auto ref = replay_reference(rec, "circle:0.006:8", 10.0, 1.0);
  ASSERT_EQ(ref.size(), rec.frames.size());
  EXPECT_EQ(ref[2000 * 10 - 2][0], 0.0) << "the centre before the start";
  EXPECT_NEAR(ref[2000 * 10 + 999][0], 0.0015, 1e-6) << "half-way up the 1 s ramp";
  const auto& r = ref[2000 * 13 - 1];  // 2 s into the circle: a quarter turn from +x
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.003, 1e-9);
}

TEST(ContourReference, ThinningKeepsAtMostTheRequestedPoints) {
  std::vector<double> xs(10001), ys(10001);
  const Series s = thinned("x", xs, ys, 4000);
  EXPECT_LE(s.xs.size(), 4000u);
  EXPECT_GE(s.xs.size(), 3000u);
  EXPECT_THROW(thinned("x", xs, std::vector<double>(3), 10), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
