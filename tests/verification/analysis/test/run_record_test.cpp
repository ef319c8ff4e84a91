#include <gtest/gtest.h>

#include <stdexcept>

#include "mvip/verification/run_record.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

TEST(RunRecord, WindowKeepsFramesWhoseTimeIsInTheHalfOpenInterval) {
  const auto rec = test::make_record(1.0, [](FrameRecord&, double) {});
  const auto w = rec.window(0.25, 0.5);
  ASSERT_EQ(w.frames.size(), 500U);
  EXPECT_EQ(w.frames.front().frame, 500U);
  EXPECT_EQ(w.frames.back().frame, 999U);
  EXPECT_EQ(w.rate_hz, rec.rate_hz);
  EXPECT_TRUE(rec.window(5.0, 6.0).frames.empty());
}

TEST(RunRecord, WindowRefusesAnEmptyOrNonFiniteInterval) {
  const auto rec = test::make_record(1.0, [](FrameRecord&, double) {});
  EXPECT_THROW(rec.window(0.5, 0.5), std::invalid_argument);
  EXPECT_THROW(rec.window(0.0, NAN), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
