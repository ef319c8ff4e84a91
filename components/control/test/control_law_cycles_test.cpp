// Mode cycling in the control law: every locked step clears the running state
// (loops, setpoint program, sweep, stator following), so a LEVITATE after any
// number of LEVITATE / ISOLATE / CALIBRATE / LOCKING cycles commands exactly
// what the first did; the rectification, calibration data, is kept. A
// lift-off starts following the stator and fades that out over 3 s; LOCKING
// fades it back in (LockApproach); ISOLATE flies free of the stator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "law_fixture.hpp"
#include "mvip/control/control_law.hpp"

namespace mvip::control {
namespace {

using msg::Mode;
using test::mode_state;
using test::tuned_platform;

// Estimate k (seq k + 1) of a floater off centre and moving, optionally on a
// shaking stator, repeating every 10 s (20000 frames): every loop state is non-trivial.
msg::StateEstimate busy_estimate(std::uint64_t k, bool shaking = true) {
  msg::StateEstimate e = test::estimate(k);
  const double t = static_cast<double>(k % 20000) / 2000.0;
  e.pose << 30e-6 * std::sin(7 * t), -20e-6, 10e-6 * std::cos(3 * t), 1e-4, -2e-4 * std::sin(t), 0.0;
  e.velocity << 1e-5, 0.0, -1e-5, 0.0, 1e-4, 0.0;
  e.floater_accel << 0.01 * std::sin(40 * t), 0.0, 0.0;
  if (shaking) e.stator_accel << 0.5 * std::sin(2 * std::numbers::pi * 3 * t), 0.0, 0.0;
  return e;
}

struct Driver {
  ControlLaw law;
  std::uint64_t k = 0;
  bool shaking = true;
  explicit Driver(const ControlLawConfig& c = {}) : law(tuned_platform(), c) {}
  // `n` steps in `mode`; the wrenches commanded.
  std::vector<core::Vec6> run(Mode mode, int n) {
    law.set_mode_state(mode_state(mode));
    std::vector<core::Vec6> out;
    msg::WrenchCommand cmd;
    for (int i = 0; i < n; ++i, ++k) {
      law.step(busy_estimate(k, shaking), 5, cmd);
      out.push_back(cmd.wrench);
    }
    return out;
  }
};

ControlLawConfig with_offset_program() {
  ControlLawConfig c;
  c.setpoint = parse_setpoint_spec("offset:0.001,0,0");
  c.setpoint.start_s = 0.1;
  return c;
}

// Without stator motion: the stator filter is a sensor filter that runs in
// every mode (not running state), and its input differs between cycles.
TEST(ControlLawCycles, LevitateAfterAnyNumberOfCyclesCommandsWhatTheFirstDid) {
  Driver d(with_offset_program());
  d.shaking = false;
  d.run(Mode::kLocked, 20000);  // each LEVITATE starts at the same estimate of the 10 s pattern
  const auto first = d.run(Mode::kLevitate, 3000);
  d.run(Mode::kIsolate, 4000);  // the offset program runs
  d.run(Mode::kLocking, 3000);
  for (int cycle = 0; cycle < 3; ++cycle) {
    d.run(Mode::kLocked, 20000 - static_cast<int>(d.k % 20000));
    const auto again = d.run(Mode::kLevitate, 3000);
    for (std::size_t i = 0; i < first.size(); ++i) {
      ASSERT_LE((again[i] - first[i]).norm(), 1e-12 * (1.0 + first[i].norm())) << "cycle " << cycle << " step " << i << ": "
                                                      << again[i].transpose() << " vs " << first[i].transpose();
    }
    d.run(cycle == 1 ? Mode::kCalibrate : Mode::kIsolate, 5000);
    d.run(cycle == 2 ? Mode::kEmergencyLocked : Mode::kLocking, 2000);
  }
}

TEST(ControlLawCycles, AnAppliedRectificationIsKeptAcrossCycles) {
  Driver d;
  msg::CalibrationResult r;
  r.run_id = 1;
  r.converged = true;
  r.rectification = core::Mat6::Identity() * 1.02;
  ASSERT_TRUE(d.law.apply_calibration(r).applied);
  d.run(Mode::kLevitate, 100);
  d.run(Mode::kLocked, 100);
  d.run(Mode::kLevitate, 1);
  EXPECT_TRUE(d.law.controller().rectification().isApprox(r.rectification));
}

TEST(ControlLawCycles, ALiftOffFollowsTheShakenStatorThenFadesOutBeforeIsolate) {
  Driver d;
  d.run(Mode::kLocked, 20250);  // 10 s clamped on the shaken stator
  d.run(Mode::kLevitate, 1);
  EXPECT_GT(d.law.approach().weight(), 0.999) << "released following the stator";
  d.run(Mode::kLevitate, 5999);
  EXPECT_EQ(d.law.approach().weight(), 0.0) << "3 s later free of it";
  d.run(Mode::kIsolate, 2000);
  EXPECT_EQ(d.law.approach().weight(), 0.0) << "isolating: inertially free of the stator";
}

TEST(ControlLawCycles, TheLiftOffFeedsTheStatorAccelerationForward) {
  Driver with_shake, quiet;
  quiet.shaking = false;
  with_shake.run(Mode::kLocked, 20250);
  quiet.run(Mode::kLocked, 20250);  // same estimates but the stator's
  const core::Vec6 a = with_shake.run(Mode::kLevitate, 1).back();
  const core::Vec6 b = quiet.run(Mode::kLevitate, 1).back();
  // busy_estimate(20250): the stator at 0.5 sin(2 pi 3 t), t = 0.125 s (the 0.01 Hz
  // high-pass passes it almost whole); the floater is 8 kg: m * a_stator, whole.
  const double expected = 8.0 * 0.5 * std::sin(2 * std::numbers::pi * 3 * 0.125);
  EXPECT_NEAR(a(0) - b(0), expected, std::abs(expected) * 0.02);
}

TEST(ControlLawCycles, LockingFadesTheStatorFollowingBackIn) {
  Driver d;
  d.run(Mode::kLevitate, 6000);  // the lift-off's following faded out
  d.run(Mode::kIsolate, 5000);
  ASSERT_EQ(d.law.approach().weight(), 0.0);
  d.run(Mode::kLocking, 2000);
  EXPECT_NEAR(d.law.approach().weight(), 0.5, 1e-9);
  d.run(Mode::kLocking, 2000);
  EXPECT_EQ(d.law.approach().weight(), 1.0);
  EXPECT_TRUE(d.law.approach().returning());
}

}  // namespace
}  // namespace mvip::control
