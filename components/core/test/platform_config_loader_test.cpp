#include "mvip/core/platform_config_loader.hpp"
#include "mvip/core/platform_controller.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mvip/core/actuator_model.hpp"

namespace mvip::core {
namespace {

const std::string kDefaultFile = MVIP_DEFAULT_PLATFORM_FILE;

std::string ground_test_file() {
  return kDefaultFile.substr(0, kDefaultFile.rfind('/')) + "/ground-test.yaml";
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test fixture: '" << from << "' not in default.yaml";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

int line_containing(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

ConfigError expect_rejected(const std::string& text) {
  try {
    parse_platform_config(text, "bad.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "configuration was accepted";
  return ConfigError("", 0, "", "");
}

class PlatformConfigLoader : public ::testing::Test {
 protected:
  std::string text_ = read_text(kDefaultFile);
};

void expect_near_rel(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected));
}

TEST_F(PlatformConfigLoader, DefaultFileEqualsStructDefaultsExceptCalibratedParts) {
  const PlatformConfig c = load_platform_config(kDefaultFile);
  const PlatformConfig d{};
  EXPECT_EQ(c.name, d.name);
  EXPECT_EQ(c.l1_m, d.l1_m);
  EXPECT_EQ(c.l2_m, d.l2_m);
  EXPECT_EQ(c.psd_arms_m, d.psd_arms_m);
  EXPECT_EQ(c.mass_kg, d.mass_kg);
  EXPECT_EQ(c.inertia_kgm2, d.inertia_kgm2);
  expect_near_rel(c.force_constant_npa, d.force_constant_npa);
  EXPECT_EQ(c.gravity_on, d.gravity_on);
  EXPECT_EQ(c.gravity_mps2, d.gravity_mps2);
  EXPECT_EQ(c.limits.current_limit_a, d.limits.current_limit_a);
  EXPECT_EQ(c.limits.stroke_m, d.limits.stroke_m);
  EXPECT_EQ(c.limits.rotation_limit_rad, d.limits.rotation_limit_rad);
  EXPECT_EQ(c.control.loop_rate_hz, d.control.loop_rate_hz);
  EXPECT_EQ(c.sensors.psd_resolution_m, d.sensors.psd_resolution_m);
  EXPECT_EQ(c.sensors.psd_angle_resolution_rad, d.sensors.psd_angle_resolution_rad);
  EXPECT_EQ(c.sensors.psd_noise_m, d.sensors.psd_noise_m);
  expect_near_rel(c.sensors.accel_noise_mps2, d.sensors.accel_noise_mps2);
  EXPECT_EQ(c.sensors.accel_bias_drift_mps2_per_sqrt_s, d.sensors.accel_bias_drift_mps2_per_sqrt_s);
  EXPECT_EQ(c.sensors.accel_range_mps2, d.sensors.accel_range_mps2);
  EXPECT_EQ(c.sensors.psd_range_m, d.sensors.psd_range_m);
  EXPECT_EQ(c.sensors.adc_bits, d.sensors.adc_bits);
  EXPECT_EQ(c.sensors.dac_bits, d.sensors.dac_bits);
  EXPECT_EQ(c.truth.force_scale, d.truth.force_scale);
  EXPECT_EQ(c.truth.field_variation, d.truth.field_variation);
  EXPECT_EQ(c.truth.com_offset_m, d.truth.com_offset_m);
  EXPECT_EQ(c.truth.integrator_rate_hz, d.truth.integrator_rate_hz);
}

TEST_F(PlatformConfigLoader, DefaultFileShipsTheCalibratedActuatorFit) {
  const PlatformConfig c = load_platform_config(kDefaultFile);
  const ActuatorModel fit = calibrated_fem_model(PlatformConfig{}.force_constant_npa);
  for (const auto& model : c.actuators) {
    for (std::size_t k = 0; k < fit.g.size(); ++k) expect_near_rel(model.g[k], fit.g[k]);
  }
}

TEST_F(PlatformConfigLoader, DefaultFileShipsTheCableModelAndTheTunedGains) {
  const PlatformConfig c = load_platform_config(kDefaultFile);
  EXPECT_EQ(c.cable.stiffness, (Vec6() << 20, 20, 20, 0.2, 0.2, 0.2).finished());
  EXPECT_EQ(c.cable.damping, (Vec6() << 0.5, 0.5, 0.5, 0.005, 0.005, 0.005).finished());
  // The file carries the tuned values rounded to 10 significant digits.
  const ControlConfig tuned = default_tuned_control();
  for (std::size_t a = 0; a < kDof; ++a) {
    const AxisGains& g = c.control.axes[a];
    const AxisGains& t = tuned.axes[a];
    expect_near_rel(g.kp, t.kp);
    expect_near_rel(g.ki, t.ki);
    expect_near_rel(g.kd, t.kd);
    expect_near_rel(g.d_filter_hz, t.d_filter_hz);
    expect_near_rel(g.ka, t.ka);
    expect_near_rel(g.wa_center_hz, t.wa_center_hz);
    expect_near_rel(g.wa_xi, t.wa_xi);
    expect_near_rel(g.integrator_limit, t.integrator_limit);
  }
}

TEST_F(PlatformConfigLoader, GroundTestFileIsDefaultWithGravityOn) {
  const PlatformConfig g = load_platform_config(ground_test_file());
  PlatformConfig expected = load_platform_config(kDefaultFile);
  expected.name = "ground-test";
  expected.gravity_on = true;
  EXPECT_EQ(to_yaml(g), to_yaml(expected));
}

TEST_F(PlatformConfigLoader, ToYamlRoundTripsExactly) {
  PlatformConfig c = load_platform_config(kDefaultFile);
  c.inertia_kgm2(0, 1) = c.inertia_kgm2(1, 0) = 1.0 / 3.0 * 1e-3;  // not a short decimal
  c.truth.com_offset_m = Vec3(1e-4 / 7.0, -2e-3, 0.0);
  c.name = "bench \"B\" #2: C:\\tmp";
  const PlatformConfig back = parse_platform_config(to_yaml(c), "round-trip");
  EXPECT_EQ(back.name, c.name);
  EXPECT_EQ(back.inertia_kgm2, c.inertia_kgm2);
  EXPECT_EQ(back.truth.com_offset_m, c.truth.com_offset_m);
  EXPECT_EQ(back.actuators[3].g, c.actuators[3].g);
  EXPECT_EQ(to_yaml(back), to_yaml(c));
}

TEST_F(PlatformConfigLoader, UnknownKeyIsRejectedWithPathAndLine) {
  const auto bad = replace_once(text_, "ki: 40.28, kd: 26, d_filter_hz: 1.365",
                                "ki: 40.28, kd: 26, kdd: 1.0, d_filter_hz: 1.365");
  const auto e = expect_rejected(bad);
  EXPECT_EQ(e.key_path(), "control.axes.x.kdd");
  EXPECT_EQ(e.line(), line_containing(bad, "kdd"));
  EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
}

TEST_F(PlatformConfigLoader, MisspelledKeyIsReportedAsTheMissingOne) {
  const auto e = expect_rejected(replace_once(text_, "psd_range_m:", "psd_rnage_m:"));
  EXPECT_EQ(e.key_path(), "sensors.psd_range_m");
}

TEST_F(PlatformConfigLoader, MissingRequiredKeyIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "  current_limit_a: 2.0", ""));
  EXPECT_EQ(e.key_path(), "limits.current_limit_a");
  EXPECT_NE(std::string(e.what()).find("missing required key"), std::string::npos);
}

TEST_F(PlatformConfigLoader, WrongScalarTypeIsRejected) {
  const auto bad = replace_once(text_, "mass_kg: 8.0", "mass_kg: heavy");
  const auto e = expect_rejected(bad);
  EXPECT_EQ(e.key_path(), "mass_kg");
  EXPECT_EQ(e.line(), line_containing(bad, "mass_kg: heavy"));
}

TEST_F(PlatformConfigLoader, MappingWhereNumberExpectedIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "loop_rate_hz: 2000.0", "loop_rate_hz: {hz: 2000}"));
  EXPECT_EQ(e.key_path(), "control.loop_rate_hz");
}

TEST_F(PlatformConfigLoader, NonBooleanGravitySwitchIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "gravity_on: false", "gravity_on: 0.5"));
  EXPECT_EQ(e.key_path(), "gravity_on");
}

TEST_F(PlatformConfigLoader, NonIntegerBitCountIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "adc_bits: 18", "adc_bits: 18.5"));
  EXPECT_EQ(e.key_path(), "sensors.adc_bits");
}

TEST_F(PlatformConfigLoader, WrongSequenceLengthIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "[0.10, 0.10, 0.10]", "[0.10, 0.10]"));
  EXPECT_EQ(e.key_path(), "psd_arms_m");
}

TEST_F(PlatformConfigLoader, NonPositiveMassIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "mass_kg: 8.0", "mass_kg: -8.0"));
  EXPECT_EQ(e.key_path(), "mass_kg");
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
}

TEST_F(PlatformConfigLoader, NotANumberIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "l1_m: 0.12", "l1_m: .nan"));
  EXPECT_EQ(e.key_path(), "l1_m");
}

TEST_F(PlatformConfigLoader, NonPositiveMomentArmIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "l2_m: 0.10", "l2_m: 0"));
  EXPECT_EQ(e.key_path(), "l2_m");
}

TEST_F(PlatformConfigLoader, NonPositivePsdArmIsRejectedWithIndex) {
  const auto e = expect_rejected(replace_once(text_, "[0.10, 0.10, 0.10]", "[0.10, -0.10, 0.10]"));
  EXPECT_EQ(e.key_path(), "psd_arms_m[1]");
}

TEST_F(PlatformConfigLoader, NonPositiveCurrentLimitIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "current_limit_a: 2.0", "current_limit_a: 0.0"));
  EXPECT_EQ(e.key_path(), "limits.current_limit_a");
}

TEST_F(PlatformConfigLoader, NegativeCableStiffnessIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "stiffness: {x: 20.0", "stiffness: {x: -20.0"));
  EXPECT_EQ(e.key_path(), "cable.stiffness.x");
}

TEST_F(PlatformConfigLoader, AsymmetricInertiaIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "[0.001, 0.062, 0.0008]", "[0.002, 0.062, 0.0008]"));
  EXPECT_EQ(e.key_path(), "inertia_kgm2");
  EXPECT_NE(std::string(e.what()).find("symmetric"), std::string::npos);
}

TEST_F(PlatformConfigLoader, IndefiniteInertiaIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "[0.0005, 0.0008, 0.085]", "[0.0005, 0.0008, -0.085]"));
  EXPECT_EQ(e.key_path(), "inertia_kgm2");
  EXPECT_NE(std::string(e.what()).find("positive-definite"), std::string::npos);
}

TEST_F(PlatformConfigLoader, AccelerationGainNotBelowMassIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "kd: 26, d_filter_hz: 1.365, ka: 4,",
                                              "kd: 26, d_filter_hz: 1.365, ka: 8,"));
  EXPECT_EQ(e.key_path(), "control.axes.x.ka");
}

TEST_F(PlatformConfigLoader, AccelerationGainNotBelowInertiaIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "kd: 0.27625, d_filter_hz: 1.365, ka: 0.0425,",
                                              "kd: 0.27625, d_filter_hz: 1.365, ka: 0.1,"));
  EXPECT_EQ(e.key_path(), "control.axes.rz.ka");
}

TEST_F(PlatformConfigLoader, DerivativePoleAboveNyquistIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "kd: 26, d_filter_hz: 1.365",
                                              "kd: 26, d_filter_hz: 1500.0"));
  EXPECT_EQ(e.key_path(), "control.axes.x.d_filter_hz");
}

TEST_F(PlatformConfigLoader, IntegratorRateNotAMultipleOfLoopRateIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "integrator_rate_hz: 10000.0", "integrator_rate_hz: 5000.0"));
  EXPECT_EQ(e.key_path(), "truth.integrator_rate_hz");
  EXPECT_NE(std::string(e.what()).find("integer multiple"), std::string::npos);
}

TEST_F(PlatformConfigLoader, ActuatorModelWithoutCentreForceIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "coil5: [11.32704", "coil5: [0.0"));
  EXPECT_EQ(e.key_path(), "actuators.coil5");
}

TEST_F(PlatformConfigLoader, DuplicateKeyIsRejected) {
  const auto e = expect_rejected(replace_once(text_, "mass_kg: 8.0", "mass_kg: 8.0\nmass_kg: 9.0"));
  EXPECT_EQ(e.key_path(), "mass_kg");
  EXPECT_NE(std::string(e.what()).find("duplicate"), std::string::npos);
}

TEST_F(PlatformConfigLoader, YamlSyntaxErrorReportsTheLine) {
  const auto bad = replace_once(text_, "mass_kg: 8.0", "mass_kg: [8.0");
  const auto e = expect_rejected(bad);
  EXPECT_GE(e.line(), line_containing(bad, "mass_kg: [8.0"));
}

TEST_F(PlatformConfigLoader, NonMappingDocumentIsRejected) {
  EXPECT_EQ(expect_rejected("- just\n- a list\n").key_path(), "<root>");
}

TEST_F(PlatformConfigLoader, MissingFileIsRejectedNamingThePath) {
  try {
    load_platform_config("/nonexistent/platform.yaml");
    FAIL() << "missing file accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.origin(), "/nonexistent/platform.yaml");
    EXPECT_NE(std::string(e.what()).find("/nonexistent/platform.yaml"), std::string::npos);
  }
}

TEST_F(PlatformConfigLoader, FailedLoadLeavesThePreviousConfigUntouched) {
  PlatformConfig live = load_platform_config(kDefaultFile);
  const std::string before = to_yaml(live);
  const auto bad = replace_once(text_, "integrator_rate_hz: 10000.0", "integrator_rate_hz: 3000.0");
  EXPECT_THROW(live = parse_platform_config(bad, "bad.yaml"), ConfigError);
  EXPECT_EQ(to_yaml(live), before);
}

}  // namespace
}  // namespace mvip::core
