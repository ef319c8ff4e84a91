// MultiToneExcitation: many sines at once for lock-in transmissibility,
// amplitudes bounded in displacement and acceleration, no step at the onset.
#include "mvip/core/stator_excitation.hpp"
#include "mvip/core/tone_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace mvip::core;

namespace {

TEST(MultiToneExcitation, EachToneAmplitudeIsBoundedByDisplacementShareAndAcceleration) {
  const MultiToneExcitation e(kX, 2e-3, 0.5, {0.1, 1.0, 50.0, 100.0});
  const double w01 = 2 * std::numbers::pi * 0.1, w1 = 2 * std::numbers::pi;
  ASSERT_EQ(e.amplitudes().size(), 4u);
  EXPECT_NEAR(e.amplitudes()[0], 2e-3 * w01 * w01 / 4, 1e-15) << "displacement-limited, shared by 4 tones";
  EXPECT_NEAR(e.amplitudes()[1], 2e-3 * w1 * w1 / 4, 1e-15);
  EXPECT_EQ(e.amplitudes()[2], 0.5) << "acceleration-limited";
  EXPECT_EQ(e.amplitudes()[3], 0.5);
}

TEST(MultiToneExcitation, StaysInsideTheDisplacementAndIsConsistentAlongOneAxis) {
  const MultiToneExcitation e(kY, 1e-3, 0.2, {0.2, 0.5, 1.0, 3.0, 10.0, 30.0});
  EXPECT_LT(e.motion(0.0).position.norm(), 1e-15) << "an onset must not step the position";
  for (double t = 0.0; t < 20.0; t += 0.0013) {
    const StatorMotion m = e.motion(t);
    EXPECT_LE(std::abs(m.position.y()), 2e-3 + 1e-12) << t;  // |x - x(0)| <= 2 max displacement
    EXPECT_EQ(m.position.x(), 0.0);
    EXPECT_EQ(m.acceleration.z(), 0.0);
  }
  const double h = 1e-6, t = 3.21;
  const double v = (e.motion(t + h).position.y() - e.motion(t - h).position.y()) / (2 * h);
  const double a = (e.motion(t + h).velocity.y() - e.motion(t - h).velocity.y()) / (2 * h);
  EXPECT_NEAR(v, e.motion(t).velocity.y(), 1e-9);
  EXPECT_NEAR(a, e.motion(t).acceleration.y(), 1e-6);
}

TEST(MultiToneExcitation, LockInReadsEachToneAmplitudeOverAnOrthogonalWindow) {
  const std::vector<double> f = {0.5, 1.5, 4.0, 12.5};  // multiples of 1 / 10 s
  const MultiToneExcitation e(kZ, 1e-3, 0.1, f);
  for (std::size_t k = 0; k < f.size(); ++k) {
    ToneFit fit(f[k]);
    for (int i = 0; i < 20000; ++i) fit.add(i / 2000.0, e.motion(i / 2000.0).acceleration.z());
    EXPECT_NEAR(fit.amplitude(), e.amplitudes()[k], 1e-6 * e.amplitudes()[k] + 1e-9) << f[k] << " Hz";
  }
}

TEST(MultiToneExcitation, SpecParsesRoundTripsAndNamesBadFields) {
  EXPECT_EQ(make_excitation("tones:x:0.002:0.5:0.1,1,10")->describe(), "tones:x:0.002:0.5:0.1,1,10");
  EXPECT_EQ(make_excitation("tones:z:0.001:0.1:3@12")->describe(), "tones:z:0.001:0.1:3@12");
  for (const auto& [spec, what] : std::vector<std::pair<std::string, std::string>>{
           {"tones:x:0.002:0.5", "expected tones:<axis>"},
           {"tones:x:0.002:0.5:1,abc", "frequency 2 'abc'"},
           {"tones:x:0.002:0.5:1,,2", "frequency 2 ''"},
           {"tones:x:0.002:0.5:1,-2", "frequency 2 must be finite and > 0"},
           {"tones:x:0:0.5:1", "max_displacement_m must be finite and > 0"},
           {"tones:x:0.002:-1:1", "max_accel_mps2"},
           {"tones:q:0.002:0.5:1", "axis 'q'"}}) {
    try {
      make_excitation(spec);
      ADD_FAILURE() << "no error for '" << spec << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << "names the spec: " << e.what();
    }
  }
}

}  // namespace
