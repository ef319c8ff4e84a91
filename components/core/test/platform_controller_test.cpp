#include "mvip/core/platform_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mvip/core/platform_config.hpp"

using namespace mvip::core;

namespace {

PlatformController make() {
  const PlatformConfig p;
  return PlatformController(default_tuned_control(), p.mass_kg, p.inertia_kgm2);
}

Pose offset_on(int axis, double value) {
  Vec6 v = Vec6::Zero();
  v(axis) = value;
  return Pose::from_vector(v);
}

}  // namespace

TEST(PlatformController, EachLoopActsOnlyOnItsOwnAxis) {
  for (int i = 0; i < kDof; ++i) {
    PlatformController c = make();
    const Vec6 f = c.step(Pose{}, offset_on(i, 1e-3), Vec6::Zero());
    for (int j = 0; j < kDof; ++j) {
      if (j == i) EXPECT_LT(f(j), 0.0) << i;  // restoring
      else EXPECT_EQ(f(j), 0.0) << i << "," << j;
    }
  }
}

TEST(PlatformController, AppliesTheRectificationToTheLoopForces) {
  PlatformController c = make();
  Mat6 r = Mat6::Identity();
  r(0, 1) = 0.1;
  r(4, 2) = -0.2;
  c.set_rectification(r);
  const Vec6 f = c.step(Pose{}, Pose::from_vector((Vec6() << 1, 2, 3, 4, 5, 6).finished() * 1e-4), Vec6::Zero());
  EXPECT_LT((f - r * c.loop_forces()).norm(), 1e-12);
  EXPECT_GT((f - c.loop_forces()).norm(), 1e-4);
}

TEST(PlatformController, LevitateIgnoresAccelerationIsolateUsesIt) {
  PlatformController lev = make(), iso = make();
  lev.set_mode(ControlMode::kLevitate);
  const Vec6 accel = Vec6::Constant(0.05);
  Vec6 f_lev, f_iso;
  for (int k = 0; k < 20; ++k) {
    f_lev = lev.step(Pose{}, Pose{}, accel);
    f_iso = iso.step(Pose{}, Pose{}, accel);
  }
  EXPECT_EQ(f_lev.norm(), 0.0);
  EXPECT_LT(f_iso(kX), 0.0);  // -K_A W_A a opposes the measured acceleration
}

TEST(PlatformController, ClosedLoopRegulatesAllSixAxes) {
  // Six decoupled double integrators with the one-sample delay.
  const PlatformConfig p;
  PlatformController c = make();
  const Vec6 inertia = (Vec6() << 8, 8, 8, p.inertia_kgm2.diagonal()).finished();
  const double ts = 1.0 / 2000.0;
  Vec6 x = (Vec6() << 1e-3, -2e-3, 5e-4, 0.01, -0.01, 0.02).finished(), v = Vec6::Zero(), applied = Vec6::Zero();
  c.reset(Pose::from_vector(x));
  for (int k = 0; k < 40000; ++k) {
    const Vec6 a = applied.cwiseQuotient(inertia);
    const Vec6 cmd = c.step(Pose{}, Pose::from_vector(x), a);
    x += v * ts + 0.5 * a * ts * ts;
    v += a * ts;
    applied = cmd;
  }
  EXPECT_LT(x.cwiseAbs().maxCoeff(), 1e-7);
}

TEST(PlatformController, HeldIntegratorsStayPut) {
  PlatformController c = make();
  c.hold_integrators(true);
  for (int k = 0; k < 100; ++k) c.step(offset_on(kZ, 1e-3), Pose{}, Vec6::Zero());
  EXPECT_EQ(c.axis(kZ).integral(), 0.0);
}

TEST(PlatformController, RejectsAccelGainNotBelowTheAxisInertia) {
  ControlConfig cfg = default_tuned_control();
  cfg.axes[kRz].ka = 0.1;  // > J_zz = 0.085
  const PlatformConfig p;
  EXPECT_THROW(PlatformController(cfg, p.mass_kg, p.inertia_kgm2), std::invalid_argument);
}

TEST(PlatformController, NonFiniteInputThrowsAndLeavesStateIntact) {
  PlatformController c = make(), twin = make();
  const Pose y = offset_on(kY, 1e-4);
  c.step(Pose{}, y, Vec6::Zero());
  twin.step(Pose{}, y, Vec6::Zero());
  Vec6 bad = Vec6::Zero();
  bad(3) = NAN;
  EXPECT_THROW(c.step(Pose{}, y, bad), std::invalid_argument);
  EXPECT_THROW(c.step(Pose::from_vector(bad), y, Vec6::Zero()), std::invalid_argument);
  EXPECT_THROW(c.set_rectification(Mat6::Constant(NAN)), std::invalid_argument);
  EXPECT_EQ(c.rectification(), Mat6::Identity());
  EXPECT_EQ(c.step(Pose{}, y, Vec6::Zero()), twin.step(Pose{}, y, Vec6::Zero()));
}

TEST(TrajectoryGenerator, CircleHasTheRadiusAndPeriodAndStartsWithoutAStep) {
  Pose start;
  start.position = Vec3(1e-4, -2e-4, 3e-4);
  TrajectoryGenerator g(start);
  const double r = 3e-3, period = 20.0;  // paper: 6 mm diameter
  g.circle(r, period, 5.0);
  EXPECT_LT((g.at(5.0).as_vector() - start.as_vector()).norm(), 1e-15);
  EXPECT_LT((g.at(4.0).as_vector() - start.as_vector()).norm(), 1e-15);
  const Vec3 centre = start.position - Vec3(r, 0, 0);
  for (double t = 5.0; t < 5.0 + period; t += 0.37)
    EXPECT_NEAR((g.at(t).position - centre).head<2>().norm(), r, 1e-12);
  EXPECT_NEAR(g.at(5.0 + period / 4).position.y() - centre.y(), r, 1e-12);  // counter-clockwise
  EXPECT_LT((g.at(5.0 + period).position - start.position).norm(), 1e-12);
  EXPECT_EQ(g.at(7.0).position.z(), start.position.z());
}

TEST(TrajectoryGenerator, RampInterpolatesAndZeroDurationIsAStep) {
  TrajectoryGenerator g;
  const Vec6 off = (Vec6() << 1e-3, 0, 0, 0, 0, 0.01).finished();
  g.ramp(off, 1.0, 2.0);
  EXPECT_EQ(g.at(0.5).as_vector(), Vec6::Zero());
  EXPECT_LT((g.at(2.0).as_vector() - 0.5 * off).norm(), 1e-15);
  EXPECT_LT((g.at(9.0).as_vector() - off).norm(), 1e-15);
  g.ramp(off, 10.0, 0.0);
  EXPECT_LT((g.at(9.99).as_vector() - off).norm(), 1e-15);
  EXPECT_LT((g.at(10.0).as_vector() - 2.0 * off).norm(), 1e-15);
}

TEST(TrajectoryGenerator, RejectsBadParameters) {
  TrajectoryGenerator g;
  EXPECT_THROW(g.circle(3e-3, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(g.circle(-1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(g.ramp(Vec6::Zero(), 0.0, -1.0), std::invalid_argument);
  EXPECT_EQ(g.at(1.0).as_vector(), Vec6::Zero());  // still holding
}
