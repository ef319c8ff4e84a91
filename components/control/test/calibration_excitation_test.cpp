#include "mvip/control/calibration_excitation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "law_fixture.hpp"

namespace mvip::control {
namespace {

using msg::Mode;

TEST(CalibrationExcitation, StartsAtZeroAndPeaksAtMassTimesTheAccelerationPerAxis) {
  const ExcitationConfig c;
  const core::PlatformConfig p = test::tuned_platform();
  const CalibrationExcitation x(c, p.mass_kg, p.inertia_kgm2);
  EXPECT_TRUE(x.at(0.0).isZero(0.0)) << "a run must not start with a wrench step";
  core::Vec6 peak = core::Vec6::Zero();
  for (double t = 0.0; t < 40.0; t += 1e-3) peak = peak.cwiseMax(x.at(t).cwiseAbs());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(peak(i), p.mass_kg * c.accel_mps2, 1e-3 * p.mass_kg * c.accel_mps2) << "axis " << i;
    EXPECT_NEAR(peak(i + 3), p.inertia_kgm2(i, i) * c.angular_accel_radps2, 1e-3 * p.inertia_kgm2(i, i)) << "axis " << i + 3;
  }
}

TEST(CalibrationExcitation, AxesRunDifferentFrequenciesSoTheRegressorsAreNotCollinear) {
  const core::PlatformConfig p = test::tuned_platform();
  const CalibrationExcitation x(ExcitationConfig{}, p.mass_kg, p.inertia_kgm2);
  // Over one up-down chirp, the normalised correlation of every two axes is small.
  core::Mat6 gram = core::Mat6::Zero();
  for (double t = 0.0; t < 20.0; t += 5e-4) {
    const core::Vec6 w = x.at(t);
    gram += w * w.transpose();
  }
  const core::Vec6 d = gram.diagonal().cwiseSqrt();
  const core::Mat6 corr = d.cwiseInverse().asDiagonal() * gram * d.cwiseInverse().asDiagonal();
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) EXPECT_LT(std::abs(corr(i, j)), 0.2) << i << "," << j;
  }
}

TEST(CalibrationExcitation, BadConfigOrInertiaIsRefusedByName) {
  const core::PlatformConfig p = test::tuned_platform();
  ExcitationConfig c;
  c.angular_accel_radps2 = -1.0;
  try {
    CalibrationExcitation(c, p.mass_kg, p.inertia_kgm2);
    FAIL() << "a negative amplitude was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("angular_accel_radps2"), std::string::npos) << e.what();
  }
  c = ExcitationConfig{};
  c.f1_hz = 1.0;  // below f0
  EXPECT_THROW(CalibrationExcitation(c, p.mass_kg, p.inertia_kgm2), std::invalid_argument);
  EXPECT_THROW(CalibrationExcitation(ExcitationConfig{}, 0.0, p.inertia_kgm2), std::invalid_argument);
}

// The chirp is in the WrenchCommand (the wrench the RLS regresses on) in
// CALIBRATE, and nowhere else: with and without it, LEVITATE is the same.
TEST(CalibrationExcitation, ControlAddsItInCalibrateOnly) {
  const core::PlatformConfig p = test::tuned_platform();
  ControlLawConfig with, without;
  without.excitation.accel_mps2 = 0.0;
  without.excitation.angular_accel_radps2 = 0.0;
  const CalibrationExcitation x(with.excitation, p.mass_kg, p.inertia_kgm2);
  for (Mode mode : {Mode::kCalibrate, Mode::kLevitate}) {
    ControlLaw a(p, with), b(p, without);
    a.set_mode_state(test::mode_state(mode));
    b.set_mode_state(test::mode_state(mode));
    msg::WrenchCommand wa, wb;
    for (std::uint64_t k = 0; k < 400; ++k) {
      const auto e = test::estimate(k);
      a.step(e, e.stamp_ns, wa);
      b.step(e, e.stamp_ns, wb);
    }
    // The run's clock is the frame count; its first frame is the first estimate's.
    const core::Vec6 expected = mode == Mode::kCalibrate ? x.at(399.0 / p.control.loop_rate_hz) : core::Vec6::Zero();
    EXPECT_LT((wa.wrench - wb.wrench - expected).norm(), 1e-9) << "mode " << static_cast<int>(mode);
  }
  EXPECT_GT(x.at(399.0 / p.control.loop_rate_hz).norm(), 0.01) << "the comparison above must see a chirp";
}

}  // namespace
}  // namespace mvip::control
