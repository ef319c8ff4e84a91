#include "mvip/core/platform_config_loader.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "config_yaml_reader.hpp"

namespace mvip::core {
namespace {

using detail::MapReader;
using detail::Range;

Range below(double hi) { return {0.0, hi, false, true}; }           // [0, hi)
Range open_between(double lo, double hi) { return {lo, hi, true, true}; }

Vec3 read_xyz(MapReader& parent, const std::string& key, const Range& r) {
  MapReader m = parent.map(key);
  const Vec3 v(m.number("x", r), m.number("y", r), m.number("z", r));
  m.reject_unknown_keys();
  return v;
}

Vec6 read_per_axis(MapReader& parent, const std::string& key, const Range& r) {
  MapReader m = parent.map(key);
  Vec6 v;
  for (int a = 0; a < kDof; ++a) v(a) = m.number(kAxisNames[a], r);
  m.reject_unknown_keys();
  return v;
}

Mat3 read_inertia(MapReader& root) {
  const Mat3 j = root.matrix3("inertia_kgm2", Range::any());
  const double scale = j.cwiseAbs().maxCoeff();
  if (((j - j.transpose()).cwiseAbs().array() > 1e-12 * scale).any()) {
    root.fail("inertia_kgm2", "inertia must be symmetric");
  }
  if (!(Eigen::SelfAdjointEigenSolver<Mat3>(j).eigenvalues().minCoeff() > 0.0)) {
    root.fail("inertia_kgm2", "inertia must be positive-definite");
  }
  return j;
}

std::array<ActuatorModel, kCoils> read_actuators(MapReader& root) {
  MapReader m = root.map("actuators");
  std::array<ActuatorModel, kCoils> models;
  for (int i = 0; i < kCoils; ++i) {
    const std::string key = "coil" + std::to_string(i + 1);
    const auto g = m.numbers(key, 10, Range::any());
    // Q at the centred pose is the coil's nominal force constant; the current
    // allocator divides by it.
    if (!(g[0] > 0.0)) m.fail(key, "coefficient [0] (Q at the centred pose) must be > 0");
    std::copy(g.begin(), g.end(), models[static_cast<std::size_t>(i)].g.begin());
  }
  m.reject_unknown_keys();
  return models;
}

CableConfig read_cable(MapReader& root) {
  MapReader m = root.map("cable");
  CableConfig c;
  c.stiffness = read_per_axis(m, "stiffness", Range::non_negative());
  c.damping = read_per_axis(m, "damping", Range::non_negative());
  m.reject_unknown_keys();
  return c;
}

LimitsConfig read_limits(MapReader& root) {
  MapReader m = root.map("limits");
  LimitsConfig l;
  l.current_limit_a = m.number("current_limit_a", Range::positive());
  l.stroke_m = read_xyz(m, "stroke_m", Range::positive());
  // Below pi/2: the Euler angles of eq. 12 are singular at theta = pi/2.
  l.rotation_limit_rad = m.number("rotation_limit_rad", open_between(0.0, std::numbers::pi / 2));
  m.reject_unknown_keys();
  return l;
}

// ka bounds: the acceleration feedback removes ka from the apparent mass
// (inertia), which must stay positive.
AxisGains read_axis(MapReader& axes, int a, double loop_rate_hz, double apparent_mass) {
  MapReader m = axes.map(kAxisNames[a]);
  const Range below_nyquist = open_between(0.0, loop_rate_hz / 2.0);
  AxisGains g;
  g.kp = m.number("kp", Range::non_negative());
  g.ki = m.number("ki", Range::non_negative());
  g.kd = m.number("kd", Range::non_negative());
  g.d_filter_hz = m.number("d_filter_hz", below_nyquist);
  g.ka = m.number("ka", below(apparent_mass));
  g.wa_center_hz = m.number("wa_center_hz", below_nyquist);
  g.wa_xi = m.number("wa_xi", Range::positive());
  g.integrator_limit = m.number("integrator_limit", Range::non_negative());
  m.reject_unknown_keys();
  return g;
}

ControlConfig read_control(MapReader& root, double mass, const Mat3& inertia) {
  MapReader m = root.map("control");
  ControlConfig c;
  c.loop_rate_hz = m.number("loop_rate_hz", Range::positive());
  MapReader axes = m.map("axes");
  for (int a = 0; a < kDof; ++a) {
    const double apparent = a < 3 ? mass : inertia(a - 3, a - 3);
    c.axes[static_cast<std::size_t>(a)] = read_axis(axes, a, c.loop_rate_hz, apparent);
  }
  axes.reject_unknown_keys();
  m.reject_unknown_keys();
  return c;
}

SensorConfig read_sensors(MapReader& root) {
  MapReader m = root.map("sensors");
  SensorConfig s;
  s.psd_resolution_m = m.number("psd_resolution_m", Range::positive());
  s.psd_angle_resolution_rad = m.number("psd_angle_resolution_rad", Range::positive());
  s.psd_noise_m = m.number("psd_noise_m", Range::non_negative());
  s.accel_noise_mps2 = m.number("accel_noise_mps2", Range::non_negative());
  s.accel_bias_drift_mps2_per_sqrt_s = m.number("accel_bias_drift_mps2_per_sqrt_s", Range::non_negative());
  s.accel_range_mps2 = m.number("accel_range_mps2", Range::positive());
  s.psd_range_m = m.number("psd_range_m", Range::positive());
  s.adc_bits = m.integer("adc_bits", 1, 32);
  s.dac_bits = m.integer("dac_bits", 1, 32);
  m.reject_unknown_keys();
  return s;
}

// The plant steps a whole number of times per control cycle.
PlantTruthConfig read_truth(MapReader& root, double loop_rate_hz) {
  MapReader m = root.map("truth");
  PlantTruthConfig t;
  t.force_scale = m.number("force_scale", Range::positive());
  t.field_variation = m.number("field_variation", below(1.0));
  t.com_offset_m = read_xyz(m, "com_offset_m", Range::any());
  t.integrator_rate_hz = m.number("integrator_rate_hz", Range::positive());
  const double ratio = t.integrator_rate_hz / loop_rate_hz;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    m.fail("integrator_rate_hz", "must be an integer multiple of control.loop_rate_hz (" +
                                     std::to_string(loop_rate_hz) + " Hz)");
  }
  m.reject_unknown_keys();
  return t;
}

PlatformConfig read_root(MapReader& r) {
  PlatformConfig c;
  c.name = r.text("name");
  if (c.name.empty()) r.fail("name", "must not be empty");
  c.l1_m = r.number("l1_m", Range::positive());
  c.l2_m = r.number("l2_m", Range::positive());
  const auto arms = r.numbers("psd_arms_m", 3, Range::positive());
  std::copy(arms.begin(), arms.end(), c.psd_arms_m.begin());
  c.mass_kg = r.number("mass_kg", Range::positive());
  c.inertia_kgm2 = read_inertia(r);
  c.force_constant_npa = r.number("force_constant_npa", Range::positive());
  c.actuators = read_actuators(r);
  c.gravity_on = r.boolean("gravity_on");
  c.gravity_mps2 = r.number("gravity_mps2", Range::non_negative());
  c.cable = read_cable(r);
  c.limits = read_limits(r);
  c.control = read_control(r, c.mass_kg, c.inertia_kgm2);
  c.sensors = read_sensors(r);
  c.truth = read_truth(r, c.control.loop_rate_hz);
  r.reject_unknown_keys();
  return c;
}

}  // namespace

ConfigError::ConfigError(const std::string& origin, int line, const std::string& key_path,
                         const std::string& problem)
    : std::runtime_error(origin + ":" + std::to_string(line) + ": " + key_path + ": " + problem),
      origin_(origin),
      line_(line),
      key_path_(key_path) {}

PlatformConfig parse_platform_config(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(origin, e.mark.line + 1, "<syntax>", e.msg);
  }
  try {
    MapReader reader(root, "", origin);
    return read_root(reader);
  } catch (const YAML::Exception& e) {  // e.g. a non-scalar mapping key
    throw ConfigError(origin, e.mark.line + 1, "<structure>", e.msg);
  }
}

PlatformConfig load_platform_config(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ConfigError(path, 0, "<file>", "cannot open platform configuration");
  std::ostringstream text;
  text << f.rdbuf();
  return parse_platform_config(text.str(), path);
}

}  // namespace mvip::core
