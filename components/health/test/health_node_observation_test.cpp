// The DDS-free decisions of the health process (src/health_node.hpp): the
// plant's clamp report, the PlatformObservation and calibration runs (the
// command intake's own tests: command_intake_test.cpp).
#include <gtest/gtest.h>

#include "../src/health_node.hpp"

namespace mvip::health {
namespace {

using msg::Mode;

msg::HealthStatus reporter(const std::string& name, const std::string& detail,
                           msg::ComponentState state = msg::ComponentState::kNominal) {
  msg::HealthStatus s;
  s.component_name = name;
  s.state = state;
  s.detail = detail;
  return s;
}

msg::StateEstimate centred_estimate() {
  msg::StateEstimate e;
  e.seq = 1;
  e.valid_mask = 0x01FF;  // six PSD bits and the accelerometers
  return e;
}

TEST(PlantReport, ReadsClampAndCoilTokensAndIgnoresTheRest) {
  const auto r = parse_plant_report("nominal, clamps=engaged coils=off; t=3.2");
  ASSERT_TRUE(r.clamps_engaged && r.coils_off);
  EXPECT_TRUE(*r.clamps_engaged);
  EXPECT_TRUE(*r.coils_off);
  const auto open = parse_plant_report("clamps=open,coils=on");
  EXPECT_FALSE(*open.clamps_engaged);
  EXPECT_FALSE(*open.coils_off);
  const auto sim = parse_plant_report("free lift=1 c=0 t=3.210 pose=1.00e-06,0.00e+00");  // plant simulator summary
  EXPECT_FALSE(*sim.clamps_engaged);
  EXPECT_TRUE(*sim.lifted_off);
  EXPECT_FALSE(sim.coils_off.has_value());
  const auto held = parse_plant_report("locked lift=0 c=0 t=0.000 pose=0");
  EXPECT_TRUE(*held.clamps_engaged);
  EXPECT_FALSE(*held.lifted_off);
  const auto none = parse_plant_report("clamps engaged");  // not the token form
  EXPECT_FALSE(none.clamps_engaged.has_value());
  EXPECT_FALSE(none.coils_off.has_value());
}

TEST(PlantReport, FirstListedReporterPastStartingThatSaysSomethingWins) {
  const std::vector<std::string> order{"plant", "coil_drivers"};
  std::map<std::string, msg::HealthStatus> latest;
  latest["control"] = reporter("control", "clamps=engaged");  // not a reporter
  EXPECT_FALSE(select_plant_report(order, latest).clamps_engaged.has_value());
  latest["plant"] = reporter("plant", "clamps=engaged", msg::ComponentState::kStarting);
  latest["coil_drivers"] = reporter("coil_drivers", "clamps=open");
  EXPECT_FALSE(*select_plant_report(order, latest).clamps_engaged);  // plant still STARTING
  latest["plant"].state = msg::ComponentState::kNominal;
  EXPECT_TRUE(*select_plant_report(order, latest).clamps_engaged);
}

TEST(Observation, WithoutAPlantReportClampsFollowTheModeAndCoilsTheCurrents) {
  ObservationInputs in;
  FdirAssessment fdir;
  in.mode = Mode::kLocked;
  auto o = build_observation(in, fdir);
  EXPECT_TRUE(o.clamped);
  EXPECT_TRUE(o.coils_off);  // no CoilCurrents heard: nothing drives the coils
  EXPECT_FALSE(o.lifted_off);
  in.mode = Mode::kLevitate;
  in.currents = msg::CoilCurrents{};
  in.currents->current(6) = 1e-9;
  in.estimate = centred_estimate();
  o = build_observation(in, fdir);
  EXPECT_FALSE(o.clamped);
  EXPECT_FALSE(o.coils_off);
  EXPECT_TRUE(o.lifted_off);
  in.currents->current.setZero();
  EXPECT_TRUE(build_observation(in, fdir).coils_off);
}

TEST(Observation, ThePlantReportOverridesTheModeInference) {
  ObservationInputs in;
  in.mode = Mode::kLocking;
  in.currents = msg::CoilCurrents{};
  in.currents->current.setConstant(0.3);  // allocation still drives them...
  in.plant = parse_plant_report("clamps=engaged coils=off");  // ...but the drivers are cut
  const auto o = build_observation(in, FdirAssessment{});
  EXPECT_TRUE(o.clamped);
  EXPECT_TRUE(o.coils_off);
  in.mode = Mode::kLevitate;
  in.estimate = centred_estimate();
  EXPECT_FALSE(build_observation(in, FdirAssessment{}).lifted_off);  // still clamped
}

TEST(Observation, LiftedOffNeedsAValidEstimateAndAFloatingMode) {
  ObservationInputs in;
  in.mode = Mode::kLevitate;
  in.plant.clamps_engaged = false;
  in.estimate = centred_estimate();
  in.estimate->valid_mask = 0x01DF;  // one PSD channel invalid
  auto o = build_observation(in, FdirAssessment{});
  EXPECT_FALSE(o.estimate_valid);
  EXPECT_FALSE(o.lifted_off);
  in.estimate->valid_mask = 0x3F;
  in.estimate->pose(0) = 2e-5;
  o = build_observation(in, FdirAssessment{});
  EXPECT_TRUE(o.lifted_off);
  EXPECT_EQ(o.pose(0), 2e-5);
  in.plant.lifted_off = false;  // released, but still resting on the clamps
  EXPECT_FALSE(build_observation(in, FdirAssessment{}).lifted_off);
  in.plant.lifted_off.reset();
  in.mode = Mode::kLocked;  // clamps reported open but the mode does not float
  EXPECT_FALSE(build_observation(in, FdirAssessment{}).lifted_off);
}

TEST(Observation, ThePlatformsClockIsTheEstimatesFrameCount) {
  ObservationInputs in;
  EXPECT_LT(build_observation(in, FdirAssessment{}).platform_s, 0.0) << "no estimate: unknown";
  in.estimate = centred_estimate();
  in.estimate->sensor_seq = 7000;
  in.loop_rate_hz = 2000.0;
  EXPECT_DOUBLE_EQ(build_observation(in, FdirAssessment{}).platform_s, 3.5);
}

TEST(Observation, CompensationIsActiveOnlyWhenControlCommandedInIsolate) {
  ObservationInputs in;
  in.mode = Mode::kIsolate;
  EXPECT_FALSE(build_observation(in, FdirAssessment{}).compensation_active);  // nothing heard
  in.wrench = msg::WrenchCommand{};
  in.wrench->mode = Mode::kLevitate;  // control has not switched yet
  EXPECT_FALSE(build_observation(in, FdirAssessment{}).compensation_active);
  in.wrench->mode = Mode::kIsolate;
  EXPECT_TRUE(build_observation(in, FdirAssessment{}).compensation_active);
}

TEST(Observation, FaultAndControllabilityComeFromTheAssessment) {
  FdirAssessment fdir;
  fdir.controllable = false;
  fdir.emergency_lock_reason = "control: never reported";
  const auto o = build_observation(ObservationInputs{}, fdir);
  EXPECT_FALSE(o.controllable);
  EXPECT_TRUE(o.fault_active);
  EXPECT_EQ(o.fault_reason, "control: never reported");
  EXPECT_FALSE(build_observation(ObservationInputs{}, FdirAssessment{}).fault_active);
}

TEST(CalibrationRun, OnlyAResultStampedAfterTheRunStartEndsIt) {
  CalibrationRunTracker t;
  t.on_mode(Mode::kLevitate, 100);
  msg::CalibrationResult old;
  old.stamp_ns = 150;
  old.converged = true;
  t.on_result(old);
  EXPECT_EQ(t.progress(), CalibrationProgress::kIdle);  // no run
  t.on_mode(Mode::kCalibrate, 200);
  EXPECT_EQ(t.progress(), CalibrationProgress::kRunning);
  t.on_result(old);  // the transient-local result of a previous run
  EXPECT_EQ(t.progress(), CalibrationProgress::kRunning);
  msg::CalibrationResult failed;
  failed.run_id = 3;
  failed.stamp_ns = 250;
  failed.convergence = 0.4;
  t.on_result(failed);
  EXPECT_EQ(t.progress(), CalibrationProgress::kAborted);
  EXPECT_NE(t.detail().find("run 3"), std::string::npos) << t.detail();
  t.on_mode(Mode::kLevitate, 300);
  EXPECT_EQ(t.progress(), CalibrationProgress::kIdle);
  t.on_mode(Mode::kCalibrate, 400);
  msg::CalibrationResult good;
  good.stamp_ns = 500;
  good.converged = true;
  t.on_result(good);
  EXPECT_EQ(t.progress(), CalibrationProgress::kConverged);
}

msg::ModeCommand command(std::uint64_t id, Mode requested) {
  msg::ModeCommand c;
  c.command_id = id;
  c.requested_mode = requested;
  c.issuer = "console";
  return c;
}

// The helpers drive the real mode manager through lift-off and lock.
TEST(Observation, PlantReportsCarryLevitateAndLockToCompletion) {
  ModeManager manager;
  CommandIntake intake;
  ObservationInputs in;
  FdirAssessment fdir;
  std::uint64_t t = 0;
  manager.update(build_observation(in, fdir), t);
  ASSERT_EQ(intake.handle(manager, command(1, Mode::kLevitate), t).acks.size(), 2u);
  in.estimate = centred_estimate();
  in.plant = parse_plant_report("clamps=open coils=on");
  std::vector<msg::CommandAck> acks;
  for (; t <= 5'000'000'000ull && acks.empty(); t += 10'000'000ull) {  // 3 s lift-off following, 0.5 s hold
    in.estimate->sensor_seq = t / 500'000;  // the platform in real time, 2 kHz frames
    in.mode = manager.mode();
    acks = manager.update(build_observation(in, fdir), t);
  }
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, msg::AckStage::kCompleted);
  ASSERT_EQ(intake.handle(manager, command(2, Mode::kLocked), t).acks.size(), 2u);
  EXPECT_EQ(manager.mode(), Mode::kLocking);
  in.plant = parse_plant_report("clamps=engaged coils=off");
  in.mode = manager.mode();
  acks = manager.update(build_observation(in, fdir), t + 10'000'000ull);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].stage, msg::AckStage::kCompleted);
  EXPECT_EQ(manager.mode(), Mode::kLocked);
}

// What HealthNode relies on for its start-up grace: a later start_ns.
TEST(StartupGrace, NeverHeardComponentsAreNotLostBeforeGracePlusTimeout) {
  core::PlatformConfig platform;
  const std::uint64_t boot = 1'000'000'000ull, grace = 10'000'000'000ull;
  FaultMonitor monitor(platform, {}, boot + grace);
  EXPECT_FALSE(monitor.assess(Mode::kLocked, boot + 12'000'000'000ull).emergency_lock_reason.has_value());
  EXPECT_TRUE(monitor.assess(Mode::kLocked, boot + 13'500'000'000ull).emergency_lock_reason.has_value());
}

}  // namespace
}  // namespace mvip::health
