#include "mvip/core/stator_excitation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace mvip::core;

namespace {

// Central differences of position and velocity must reproduce velocity and acceleration.
void expect_consistent(const StatorExcitation& e, double t) {
  const double h = 1e-6;  // truncation (h w)^2/6 < 1e-7 up to 100 Hz
  const StatorMotion lo = e.motion(t - h), mid = e.motion(t), hi = e.motion(t + h);
  for (int i = 0; i < 3; ++i) {
    const double v = (hi.position[i] - lo.position[i]) / (2 * h);
    const double a = (hi.velocity[i] - lo.velocity[i]) / (2 * h);
    EXPECT_NEAR(v, mid.velocity[i], 1e-9 + 1e-6 * std::abs(mid.velocity[i]))
        << e.describe() << " t=" << t << " axis " << i;
    EXPECT_NEAR(a, mid.acceleration[i], 1e-9 + 1e-6 * std::abs(mid.acceleration[i]))
        << e.describe() << " t=" << t << " axis " << i;
  }
}

void expect_spec_error(const std::string& spec, const std::string& names) {
  try {
    make_excitation(spec);
    ADD_FAILURE() << "no error for '" << spec << "'";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(names), std::string::npos) << "message: " << msg;
    EXPECT_NE(msg.find(spec), std::string::npos) << "message: " << msg;
  }
}

}  // namespace

TEST(StatorExcitation, DerivativesAreConsistentForEveryKind) {
  const char* specs[] = {"none", "sine:x:0.98:3", "sweep:x:0.01:0.1:100:60", "worst-case:z",
                         "impulse:y:0.05:2", "impulse:y:0.05:2:0.3", "random:z:1e-3:0.5:50:7"};
  // Times avoid the impulse edges (kinks in jerk only) and the end of the sweep.
  const double times[] = {0.013, 0.77, 1.9, 2.05, 3.3, 5.13, 7.1, 30.2, 59.5, 61.0};
  for (const char* spec : specs) {
    const auto e = make_excitation(spec);
    for (double t : times) expect_consistent(*e, t);
  }
}

TEST(StatorExcitation, SinePeakAccelerationIsTheAmplitude) {
  const SineExcitation e(kY, 0.5, 2.0);
  EXPECT_NEAR(e.motion(0.125).acceleration.y(), 0.5, 1e-12);  // quarter period
  EXPECT_NEAR(e.motion(0.125).position.y(), -0.5 / std::pow(4 * std::numbers::pi, 2), 1e-12);
  EXPECT_EQ(e.motion(0.125).acceleration.x(), 0.0);
}

TEST(StatorExcitation, WorstCaseIsTenthOfGAtThreeHzGivingEq2Stroke) {
  const auto e = make_excitation("worst-case");
  double peak_a = 0.0, peak_x = 0.0;
  for (double t = 0.0; t < 1.0; t += 1e-4) {
    peak_a = std::max(peak_a, std::abs(e->motion(t).acceleration.x()));
    peak_x = std::max(peak_x, std::abs(e->motion(t).position.x()));
  }
  EXPECT_NEAR(peak_a, 0.981, 1e-4);
  EXPECT_NEAR(peak_x, 0.981 / std::pow(6 * std::numbers::pi, 2), 1e-6);  // eq. 2: 2.8 mm
  EXPECT_NEAR(peak_x, 2.8e-3, 0.05e-3);
}

TEST(StatorExcitation, SweepKeepsAccelerationAmplitudeAndRaisesFrequency) {
  const LogSweepExcitation e(kX, 0.01, 0.1, 100.0, 60.0);
  double peak = 0.0;  // around t = 40 s the sweep is at 10 Hz
  for (double t = 40.0; t < 41.0; t += 1e-4) peak = std::max(peak, std::abs(e.motion(t).acceleration.x()));
  EXPECT_NEAR(peak, 0.01, 0.01 * 0.01);
  int crossings = 0;  // zero crossings of a over 1 s at 10 Hz: ~20
  for (double t = 40.0; t < 41.0; t += 1e-4) {
    crossings += (e.motion(t).position.x() > 0) != (e.motion(t + 1e-4).position.x() > 0);
  }
  EXPECT_NEAR(crossings, 2.0 * 0.1 * std::pow(1000.0, 40.5 / 60.0), 2);
}

TEST(StatorExcitation, ImpulsesChangeVelocityByTheirAreaAndReturnToRest) {
  const ImpulseExcitation e(kY, 0.05, 2.0, 0.1);
  EXPECT_NEAR(e.motion(0.05).acceleration.y(), 0.05, 1e-12);  // mid-pulse peak
  EXPECT_NEAR(e.motion(1.0).velocity.y(), 2 * 0.05 * 0.1 / std::numbers::pi, 1e-12);
  EXPECT_EQ(e.motion(1.0).acceleration.y(), 0.0);
  const StatorMotion cycle = e.motion(8.0 - 1e-9);  // four intervals later
  EXPECT_NEAR(cycle.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(cycle.velocity.y(), 0.0, 1e-9);
}

TEST(StatorExcitation, RandomIsDeterministicGivenSeedWithTheRequestedRms) {
  const RandomExcitation a(kZ, 1e-3, 0.5, 50.0, 42), b(kZ, 1e-3, 0.5, 50.0, 42),
      c(kZ, 1e-3, 0.5, 50.0, 43);
  EXPECT_EQ(a.motion(1.234).acceleration, b.motion(1.234).acceleration);
  EXPECT_NE(a.motion(1.234).acceleration.z(), c.motion(1.234).acceleration.z());
  double sum_sq = 0.0;
  int n = 0;
  for (double t = 0.0; t < 400.0; t += 1e-3, ++n) sum_sq += std::pow(a.motion(t).acceleration.z(), 2);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 1e-3, 0.1e-3);
}

TEST(StatorExcitation, SpecRoundTripsThroughDescribe) {
  EXPECT_EQ(make_excitation("sine:x:0.98:3")->describe(), "sine:x:0.98:3");
  EXPECT_EQ(make_excitation("sweep:x:0.01:0.1:100:60")->describe(), "sweep:x:0.01:0.1:100:60");
  EXPECT_EQ(make_excitation("impulse:y:0.05:2")->describe(), "impulse:y:0.05:2:0.1");
  EXPECT_EQ(make_excitation("random:z:0.001:0.5:50:9")->describe(), "random:z:0.001:0.5:50:9");
  EXPECT_EQ(make_excitation("none")->describe(), "none");
  EXPECT_EQ(make_excitation("sine:x:0.98:3@5")->describe(), "sine:x:0.98:3@5");
}

TEST(StatorExcitation, OnsetKeepsTheStatorAtRestThenPlaysTheExcitationFromItsStart) {
  const auto delayed = make_excitation("sine:y:0.98:3@2.5");
  const auto plain = make_excitation("sine:y:0.98:3");
  for (double t : {0.0, 1.0, 2.49}) {
    EXPECT_EQ(delayed->motion(t).position, Vec3::Zero()) << t;
    EXPECT_EQ(delayed->motion(t).acceleration, Vec3::Zero()) << t;
  }
  for (double dt : {0.0, 0.1, 1.37}) {  // (2.5 + dt) - 2.5 is dt only to rounding
    EXPECT_LT((delayed->motion(2.5 + dt).acceleration - plain->motion(dt).acceleration).norm(), 1e-12) << dt;
    EXPECT_LT((delayed->motion(2.5 + dt).position - plain->motion(dt).position).norm(), 1e-15) << dt;
  }
}

TEST(StatorExcitation, ParseErrorsNameTheBadField) {
  expect_spec_error("sine:x:abc:3", "amplitude_mps2");
  expect_spec_error("sine:w:1:3", "axis 'w'");
  expect_spec_error("sine:x:1", "expected sine:<axis>");
  expect_spec_error("sine:x:1:-3", "frequency_hz");
  expect_spec_error("sweep:x:0.01:0.1:100:0", "duration_s");
  expect_spec_error("impulse:y:0.05:2:3", "width_s");
  expect_spec_error("random:z:1e-3:0.5:50:seed", "seed 'seed'");
  expect_spec_error("random:z:1e-3:50:0.5", "f_hi_hz");
  expect_spec_error("shake:x:1:2", "unknown kind 'shake'");
  expect_spec_error("", "unknown kind ''");
  expect_spec_error("none:x", "'none' with no parameters");
  expect_spec_error("sine:x:0.98:3@soon", "onset_s 'soon'");
  expect_spec_error("sine:x:0.98:3@-1", "onset_s must be >= 0");
  expect_spec_error("sine:x:abc:3@1", "amplitude_mps2");
}
