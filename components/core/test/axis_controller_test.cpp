#include "mvip/core/axis_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mvip/core/platform_controller.hpp"

using namespace mvip::core;

namespace {

constexpr double kRate = 2000.0;
constexpr double kTs = 1.0 / kRate;

AxisGains tuned_x() { return default_tuned_control().axes[kX]; }

// Exact ZOH double integrator m x'' = u with the one-sample computation delay
// of Fig. 9: the force computed at sample k acts over [k+1, k+2).
struct DelayedMass {
  double m, x = 0.0, v = 0.0, applied = 0.0;
  double accel() const { return applied / m; }
  void advance(double commanded) {
    const double a = applied / m;
    x += v * kTs + 0.5 * a * kTs * kTs;
    v += a * kTs;
    applied = commanded;
  }
};

}  // namespace

TEST(AxisController, ClosedLoopStepSettlesOnTheSetpoint) {
  AxisController c(tuned_x(), kRate);
  DelayedMass plant{8.0};
  const double r = 1e-3;
  double peak = 0.0;
  for (int k = 0; k < static_cast<int>(30.0 * kRate); ++k) {
    plant.advance(c.step(r, plant.x, plant.accel()));
    peak = std::max(peak, plant.x);
  }
  EXPECT_NEAR(plant.x, r, 1e-6);
  EXPECT_NEAR(plant.v, 0.0, 1e-6);
  EXPECT_LT(peak, 1.3 * r);  // I-PD: no derivative/proportional kick on the setpoint
}

TEST(AxisController, DerivativeStepResponseMatchesTheContinuousFilterAtSamples) {
  AxisGains g;
  g.kd = 2.0;
  g.d_filter_hz = 5.0;
  AxisController c(g, kRate);
  const double n = 2.0 * std::numbers::pi * g.d_filter_hz;
  for (int k = 0; k < 200; ++k)  // y steps to 1 at k = 0; output is -K_D N e^{-N t}
    EXPECT_NEAR(c.step(0.0, 1.0, 0.0), -g.kd * n * std::exp(-n * k * kTs), 1e-9) << k;
}

TEST(AxisController, BandPassStepResponseMatchesEq27AtSamples) {
  AxisGains g;
  g.ka = 1.0;
  g.wa_center_hz = 10.0;
  g.wa_xi = 0.5;
  AxisController c(g, kRate);
  const double wn = 2.0 * std::numbers::pi * 10.0, xi = 0.5, wd = wn * std::sqrt(1 - xi * xi);
  for (int k = 0; k < 400; ++k) {  // unit accel step at k = 0; output -K_A * w(t)
    const double t = k * kTs;
    const double w = 2.0 * xi * wn / wd * std::exp(-xi * wn * t) * std::sin(wd * t);
    EXPECT_NEAR(c.step(0.0, 0.0, 1.0), -w, 1e-9) << k;
  }
}

TEST(AxisController, IntegralNeverExceedsItsClamp) {
  AxisController c(tuned_x(), kRate);
  for (int k = 0; k < 100000; ++k) c.step(1.0, 0.0, 0.0);  // 1 m error: winds up fast
  EXPECT_DOUBLE_EQ(c.integral(), tuned_x().integrator_limit);
  for (int k = 0; k < 100000; ++k) c.step(-1.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(c.integral(), -tuned_x().integrator_limit);
}

TEST(AxisController, ReportedSaturationStopsWindingFurtherButAllowsUnwinding) {
  AxisController c(tuned_x(), kRate);
  c.step(1e-3, 0.0, 0.0);
  const double before = c.integral();
  c.report_saturation(+1);
  for (int k = 0; k < 100; ++k) c.step(1e-3, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(c.integral(), before);
  c.step(-1e-3, 0.0, 0.0);
  EXPECT_LT(c.integral(), before);
  c.report_saturation(0);
  const double mid = c.integral();
  c.step(1e-3, 0.0, 0.0);
  EXPECT_GT(c.integral(), mid);
}

TEST(AxisController, HeldIntegratorDoesNotMove) {
  AxisController c(tuned_x(), kRate);
  c.hold_integrator(true);
  for (int k = 0; k < 100; ++k) c.step(1e-3, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(c.integral(), 0.0);
}

TEST(AxisController, ResetIsBumpless) {
  AxisController c(tuned_x(), kRate);
  for (int k = 0; k < 50; ++k) c.step(0.0, 1e-3 * k, 0.3);
  c.reset(2e-3, 0.7);
  EXPECT_NEAR(c.step(2e-3, 2e-3, 0.0), 0.7, 1e-12);
}

TEST(AxisController, SetpointStepDoesNotKickTheOutput) {
  AxisController a(tuned_x(), kRate), b(tuned_x(), kRate);
  a.step(0.0, 0.0, 0.0);
  b.step(0.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(a.step(1e-3, 0.0, 0.0), b.step(0.0, 0.0, 0.0));  // only I sees r, one sample later
}

TEST(AxisController, NonFiniteInputThrowsAndLeavesStateIntact) {
  AxisController a(tuned_x(), kRate), twin(tuned_x(), kRate);
  for (int k = 0; k < 10; ++k) {
    a.step(1e-3, 1e-4 * k, 0.01);
    twin.step(1e-3, 1e-4 * k, 0.01);
  }
  EXPECT_THROW(a.step(NAN, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(a.step(0.0, INFINITY, 0.0), std::invalid_argument);
  EXPECT_THROW(a.step(0.0, 0.0, NAN), std::invalid_argument);
  EXPECT_DOUBLE_EQ(a.step(1e-3, 2e-3, 0.02), twin.step(1e-3, 2e-3, 0.02));
}

TEST(AxisController, RejectsInvalidGainsNamingTheField) {
  AxisGains g = tuned_x();
  g.d_filter_hz = 1500.0;  // above Nyquist
  try {
    AxisController c(g, kRate);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("d_filter_hz"), std::string::npos);
  }
  g = tuned_x();
  g.integrator_limit = 0.0;
  EXPECT_THROW(AxisController(g, kRate), std::invalid_argument);
  g = tuned_x();
  g.kp = -1.0;
  EXPECT_THROW(AxisController(g, kRate), std::invalid_argument);
}
