// --fault and --excitation specs: the accepted forms parse to what they say;
// a bad spec is refused with a message naming the spec and the bad field,
// by the parser, the simulator and the command line alike.
#include <gtest/gtest.h>

#include <string>

#include "mvip/plant/plant_options.hpp"

namespace mvip::plant {
namespace {

void expect_refused(const std::string& spec, const std::string& mentions) {
  try {
    parse_fault_spec(spec);
    ADD_FAILURE() << "accepted '" << spec << "'";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'" + spec + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(mentions), std::string::npos) << what;
  }
}

TEST(FaultSpec, ParsesEveryForm) {
  const auto open = parse_fault_spec("coil-open:3@2.5");
  EXPECT_EQ(open.target, ScheduledFault::Target::kCoil);
  EXPECT_EQ(open.index, 2);
  EXPECT_EQ(open.coil.kind, core::CoilFault::Kind::open);
  EXPECT_DOUBLE_EQ(open.at_s, 2.5);

  const auto stuck = parse_fault_spec("coil-stuck:2:0.5@1");
  EXPECT_EQ(stuck.index, 1);
  EXPECT_EQ(stuck.coil.kind, core::CoilFault::Kind::stuck);
  EXPECT_DOUBLE_EQ(stuck.coil.stuck_current_a, 0.5);
  EXPECT_DOUBLE_EQ(stuck.at_s, 1.0);

  const auto frozen = parse_fault_spec("psd-frozen:4@3");
  EXPECT_EQ(frozen.target, ScheduledFault::Target::kSensor);
  EXPECT_EQ(frozen.index, 3);
  EXPECT_EQ(frozen.sensor.kind, core::SensorChannelFault::Kind::frozen);

  const auto noise = parse_fault_spec("psd-noise:2:1e-6@3");
  EXPECT_EQ(noise.index, 1);
  EXPECT_DOUBLE_EQ(noise.sensor.extra_sigma, 1e-6);

  EXPECT_DOUBLE_EQ(parse_fault_spec("coil-open:8").at_s, 0.0);  // "@t" is optional
}

TEST(FaultSpec, RefusesBadSpecsNamingTheField) {
  expect_refused("coil-open:9@1", "coil must be an integer 1..8");
  expect_refused("coil-open:0", "coil must be an integer 1..8");
  expect_refused("coil-open:2.5", "coil must be an integer 1..8");
  expect_refused("coil-open", "coil-open:<coil 1-8>");
  expect_refused("coil-stuck:2@1", "coil-stuck:<coil 1-8>:<current A>");
  expect_refused("coil-stuck:2:lots@1", "current 'lots' is not a finite number");
  expect_refused("psd-frozen:7@3", "channel must be an integer 1..6");
  expect_refused("psd-noise:2:-1e-6@3", "sigma must be >= 0");
  expect_refused("coil-open:3@soon", "time 'soon' is not a finite number");
  expect_refused("coil-open:3@-1", "time must be >= 0");
  expect_refused("coil-open:3@", "time is empty");
  expect_refused("coil-melt:3@1", "unknown fault kind 'coil-melt'");
  expect_refused("", "unknown fault kind ''");
}

TEST(PlantSpecs, SimulatorRefusesABadExcitation) {
  PlantSimulatorConfig c;
  c.excitation = "sine:q:0.98:3";
  try {
    PlantSimulator sim(core::PlatformConfig{}, c);
    FAIL() << "accepted a bad excitation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("excitation"), std::string::npos) << e.what();
  }
}

class PlantCommandLine : public ::testing::Test {
 protected:
  PlantCommandLine() { options.add_to(app); }
  std::string refusal(std::vector<std::string> args) {
    std::reverse(args.begin(), args.end());  // CLI11 takes the vector form reversed
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      return e.what();
    }
    return {};
  }
  CLI::App app;
  PlantOptions options;
};

TEST_F(PlantCommandLine, AcceptsTheDocumentedForms) {
  EXPECT_EQ(refusal({"--pacing", "lockstep", "--fault", "coil-open:3@2.5", "--fault", "psd-noise:2:1e-6@3",
                     "--excitation", "sine:x:0.98:3", "--gravity", "on", "--duration", "2"}),
            "");
  const auto config = options.simulator_config();
  EXPECT_EQ(config.faults.size(), 2u);
  EXPECT_EQ(config.gravity, std::optional<bool>(true));
  EXPECT_EQ(config.excitation, "sine:x:0.98:3");
  EXPECT_EQ(options.pacing, "lockstep");
  EXPECT_EQ(options.lockstep_config(500'000).resend_after_ns, 50'000'000u);
  EXPECT_EQ(options.lockstep_config(500'000).min_frame_interval_ns, 0u);  // no cap unless asked
}

TEST_F(PlantCommandLine, ACapOnTheLockstepClockIsAnIntervalBetweenFrames) {
  EXPECT_EQ(refusal({"--pacing", "lockstep", "--lockstep-max-speed", "1"}), "");
  EXPECT_EQ(options.lockstep_config(500'000).min_frame_interval_ns, 500'000u);  // real time: one period
  options.max_speed = 2.0;
  EXPECT_EQ(options.lockstep_config(500'000).min_frame_interval_ns, 250'000u);
}

TEST_F(PlantCommandLine, RefusesACapItCannotKeep) {
  EXPECT_NE(refusal({"--pacing", "lockstep", "--lockstep-max-speed", "-1"}), "");
  EXPECT_NE(refusal({"--pacing", "lockstep", "--lockstep-max-speed", "fast"}), "");
  ASSERT_EQ(refusal({"--pacing", "realtime", "--lockstep-max-speed", "1"}), "");
  try {
    options.lockstep_config(500'000);
    ADD_FAILURE() << "a cap on real-time pacing was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs --pacing lockstep"), std::string::npos) << e.what();
  }
}

TEST_F(PlantCommandLine, RefusesBadSpecsWithTheParsersMessage) {
  EXPECT_NE(refusal({"--fault", "coil-open:9@1"}).find("coil must be an integer 1..8"), std::string::npos);
  EXPECT_NE(refusal({"--excitation", "sine:x:0.98"}).find("sine:<axis>"), std::string::npos)
      << refusal({"--excitation", "sine:x:0.98"});
  EXPECT_NE(refusal({"--pacing", "fast"}), "");
  EXPECT_NE(refusal({"--gravity", "maybe"}), "");
}

}  // namespace
}  // namespace mvip::plant
