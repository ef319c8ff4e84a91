// SetpointProgram: the centre outside ISOLATE; in ISOLATE, after start_s, an
// offset or the 6 mm circle; back to the centre without a step on leaving.
#include "mvip/control/setpoint_program.hpp"

#include "law_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mvip::control {
namespace {

using msg::Mode;

TEST(SetpointProgram, HoldsTheCentreOutsideIsolateAndUntilTheStart) {
  SetpointProgram p(parse_setpoint_spec("offset:0.001,0,0"));
  EXPECT_EQ(p.at(Mode::kLevitate, 10.0).as_vector(), core::Vec6::Zero());
  EXPECT_EQ(p.at(Mode::kIsolate, 11.0).as_vector(), core::Vec6::Zero());
  EXPECT_EQ(p.at(Mode::kIsolate, 12.9).as_vector(), core::Vec6::Zero()) << "starts 2 s after entering ISOLATE";
  EXPECT_FALSE(p.running());
}

TEST(SetpointProgram, GoesToTheOffsetOverTheRampAndBackToTheCentreOnLeaving) {
  SetpointProgram p(parse_setpoint_spec("offset:0.001,-0.0005,0.0002"));
  p.at(Mode::kIsolate, 0.0);
  p.at(Mode::kIsolate, 2.0);  // starts
  EXPECT_NEAR(p.at(Mode::kIsolate, 2.5).position.x(), 0.0005, 1e-12);
  EXPECT_NEAR(p.at(Mode::kIsolate, 3.5).position.y(), -0.0005, 1e-12);
  EXPECT_NEAR(p.at(Mode::kLocking, 10.0).position.x(), 0.001, 1e-12) << "no step when ISOLATE ends";
  EXPECT_NEAR(p.at(Mode::kLocking, 10.5).position.x(), 0.0005, 1e-12);
  EXPECT_NEAR(p.at(Mode::kLocking, 11.5).as_vector().norm(), 0.0, 1e-12);
}

TEST(SetpointProgram, CircleOfSixMillimetresStaysInsideTheStrokeAroundTheCentre) {
  SetpointProgram p(parse_setpoint_spec("circle:0.006:10"));
  p.at(Mode::kIsolate, 0.0);
  double max_r = 0.0;
  double last_x = 0.0;
  for (double t = 2.0; t < 40.0; t += 0.01) {
    const auto s = p.at(Mode::kIsolate, t);
    EXPECT_LE(std::abs(s.position.x() - last_x), 0.003 * 2 * M_PI * 0.01 / 10 + 0.003 * 0.01 + 1e-9) << "step at " << t;
    last_x = s.position.x();
    if (t > 3.0) {
      EXPECT_NEAR(std::hypot(s.position.x(), s.position.y()), 0.003, 1e-9) << t;
      max_r = std::max(max_r, s.position.head<2>().cwiseAbs().maxCoeff());
    }
  }
  EXPECT_NEAR(max_r, 0.003, 1e-6);
  EXPECT_TRUE(p.running());
}

TEST(SetpointProgram, SpecErrorsNameTheField) {
  for (const auto& [spec, what] : std::vector<std::pair<std::string, std::string>>{
           {"offset:1,2", "3 (x,y,z) or 6 values"},
           {"offset:1,x,2", "offset 'x'"},
           {"circle:0.006", "expected centre"},
           {"circle:-0.006:10", "diameter must be > 0"},
           {"circle:0.006:0", "period must be > 0"},
           {"square:1", "expected centre"}}) {
    try {
      parse_setpoint_spec(spec);
      FAIL() << spec << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parse_setpoint_spec("centre").kind, SetpointSpec::Kind::kCentre);
}

}  // namespace
}  // namespace mvip::control

namespace mvip::control {
namespace {

// Lock-step stamps are wall time at the machine's speed: the CALIBRATE sweep
// and the ISOLATE programs must follow the frames, or the physics would see
// a different excitation on every run.
TEST(ControlLawSetpoints, FollowTheFrameCountNotTheStamps) {
  ControlLaw steady(test::tuned_platform());
  ControlLaw jittery(test::tuned_platform());
  for (ControlLaw* law : {&steady, &jittery}) law->set_mode_state(test::mode_state(Mode::kCalibrate));
  msg::WrenchCommand a, b;
  for (std::uint64_t k = 0; k < 4000; ++k) {
    auto e = test::estimate(k);
    steady.step(e, 0, a);
    e.stamp_ns = 1'000'000'000ull + k * test::kPeriodNs * 3 + (k % 7) * 200'000;  // a slow, uneven machine
    jittery.step(e, 0, b);
    ASSERT_EQ(a.wrench, b.wrench) << "frame " << k;
  }
  EXPECT_GT(a.wrench.norm(), 0.0) << "the sweep commanded nothing";
}

}  // namespace
}  // namespace mvip::control

namespace mvip::control {
namespace {

TEST(SetpointProgramStep, JumpsToTheOffsetWithoutARampAndNamesBadValues) {
  SetpointProgram p(parse_setpoint_spec("step:0.0005,0,0"));
  p.at(msg::Mode::kIsolate, 10.0);
  EXPECT_EQ(p.at(msg::Mode::kIsolate, 11.9995).position.x(), 0.0);
  EXPECT_EQ(p.at(msg::Mode::kIsolate, 12.0).position.x(), 0.0005) << "a true step at the start";
  EXPECT_EQ(p.at(msg::Mode::kLocking, 20.0).position.x(), 0.0005) << "no step on leaving";
  EXPECT_NEAR(p.at(msg::Mode::kLocking, 20.5).position.x(), 0.00025, 1e-12) << "leaving still ramps back";
  try {
    parse_setpoint_spec("step:1,2");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step needs 3"), std::string::npos) << e.what();
  }
}

TEST(SetpointProgramStartAt, StartsAtThePlatformTimeWhateverWhenIsolateBegan) {
  SetpointSpec spec = parse_setpoint_spec("step:0,0.001,0");
  spec.start_at_s = 15.0;
  SetpointProgram early(spec), late(spec);
  early.at(msg::Mode::kIsolate, 9.0);
  late.at(msg::Mode::kIsolate, 13.5);
  for (auto* p : {&early, &late}) {
    EXPECT_EQ(p->at(msg::Mode::kIsolate, 14.9995).position.y(), 0.0);
    EXPECT_EQ(p->at(msg::Mode::kIsolate, 15.0).position.y(), 0.001);
  }
  SetpointProgram not_isolating(spec);
  EXPECT_EQ(not_isolating.at(msg::Mode::kLevitate, 16.0).position.y(), 0.0) << "only in ISOLATE";
  spec.start_at_s = -1.0;
  EXPECT_THROW(SetpointProgram{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace mvip::control
