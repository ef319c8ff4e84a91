#include <gtest/gtest.h>

#include <stdexcept>

#include "mvip/verification/series.hpp"
#include "synthetic.hpp"

namespace mvip::verification {
namespace {

TEST(Series, RecordSeriesIsTimeAgainstScaledValue) {
  const auto rec = test::make_record(0.01, [](FrameRecord& f, double t) { f.pose[0] = t; });
  const auto s = record_series(rec, "x_um", [](const FrameRecord& f) { return f.pose[0]; }, 1e6, 0.002);
  ASSERT_EQ(s.xs.size(), 20U);
  EXPECT_DOUBLE_EQ(s.xs[4], 0.0);
  EXPECT_DOUBLE_EQ(s.ys[4], 1e6 * 4 / test::kRate);
  EXPECT_THROW(record_series(rec, "none", nullptr), std::invalid_argument);
}

TEST(Series, XyAndSpectrumAreScaled) {
  const auto rec = test::make_record(0.005, [](FrameRecord& f, double t) {
    f.pose[0] = t;
    f.pose[1] = -t;
  });
  const auto xy = record_xy(rec, "p", [](const FrameRecord& f) { return f.pose[0]; },
                            [](const FrameRecord& f) { return f.pose[1]; }, 1e3);
  EXPECT_DOUBLE_EQ(xy.xs[2], 1e3 * 2 / test::kRate);
  EXPECT_DOUBLE_EQ(xy.ys[2], -1e3 * 2 / test::kRate);
  const auto sp = spectrum_series({{1.0, 2.0}, {2.0, 3.0}}, "s", 10.0);
  EXPECT_EQ(sp.xs, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(sp.ys, (std::vector<double>{20.0, 30.0}));
}

}  // namespace
}  // namespace mvip::verification
