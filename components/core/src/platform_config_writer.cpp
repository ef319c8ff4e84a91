// to_yaml: the inverse of parse_platform_config, key for key.
#include <charconv>
#include <sstream>

#include "mvip/core/platform_config_loader.hpp"

namespace mvip::core {
namespace {

// Shortest text that parses back to exactly v.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A double-quoted YAML scalar: only backslash and quote need escaping.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

class Writer {
 public:
  void key(int depth, const std::string& k) { out_ << pad(depth) << k << ":\n"; }
  void value(int depth, const std::string& k, const std::string& v) { out_ << pad(depth) << k << ": " << v << '\n'; }
  void value(int depth, const std::string& k, double v) { value(depth, k, num(v)); }
  template <typename It>
  void list(int depth, const std::string& k, It begin, It end) {
    std::string s = "[";
    for (It it = begin; it != end; ++it) s += (it == begin ? "" : ", ") + num(*it);
    value(depth, k, s + "]");
  }
  void xyz(int depth, const std::string& k, const Vec3& v) {
    value(depth, k, "{x: " + num(v.x()) + ", y: " + num(v.y()) + ", z: " + num(v.z()) + "}");
  }
  void per_axis(int depth, const std::string& k, const Vec6& v) {
    std::string s = "{";
    for (int a = 0; a < kDof; ++a) s += std::string(a ? ", " : "") + kAxisNames[a] + ": " + num(v(a));
    value(depth, k, s + "}");
  }
  std::string str() const { return out_.str(); }

 private:
  static std::string pad(int depth) { return std::string(static_cast<std::size_t>(2 * depth), ' '); }
  std::ostringstream out_;
};

void write_inertia(Writer& w, const Mat3& j) {
  std::string s = "[";
  for (int r = 0; r < 3; ++r) {
    s += std::string(r ? ", " : "") + "[" + num(j(r, 0)) + ", " + num(j(r, 1)) + ", " + num(j(r, 2)) + "]";
  }
  w.value(0, "inertia_kgm2", s + "]");
}

void write_control(Writer& w, const ControlConfig& c) {
  w.key(0, "control");
  w.value(1, "loop_rate_hz", c.loop_rate_hz);
  w.key(1, "axes");
  for (int a = 0; a < kDof; ++a) {
    const AxisGains& g = c.axes[static_cast<std::size_t>(a)];
    w.key(2, kAxisNames[a]);
    w.value(3, "kp", g.kp);
    w.value(3, "ki", g.ki);
    w.value(3, "kd", g.kd);
    w.value(3, "d_filter_hz", g.d_filter_hz);
    w.value(3, "ka", g.ka);
    w.value(3, "wa_center_hz", g.wa_center_hz);
    w.value(3, "wa_xi", g.wa_xi);
    w.value(3, "integrator_limit", g.integrator_limit);
  }
}

void write_sensors(Writer& w, const SensorConfig& s) {
  w.key(0, "sensors");
  w.value(1, "psd_resolution_m", s.psd_resolution_m);
  w.value(1, "psd_angle_resolution_rad", s.psd_angle_resolution_rad);
  w.value(1, "psd_noise_m", s.psd_noise_m);
  w.value(1, "accel_noise_mps2", s.accel_noise_mps2);
  w.value(1, "accel_bias_drift_mps2_per_sqrt_s", s.accel_bias_drift_mps2_per_sqrt_s);
  w.value(1, "accel_range_mps2", s.accel_range_mps2);
  w.value(1, "psd_range_m", s.psd_range_m);
  w.value(1, "adc_bits", std::to_string(s.adc_bits));
  w.value(1, "dac_bits", std::to_string(s.dac_bits));
}

void write_physical(Writer& w, const PlatformConfig& c) {
  w.value(0, "l1_m", c.l1_m);
  w.value(0, "l2_m", c.l2_m);
  w.list(0, "psd_arms_m", c.psd_arms_m.begin(), c.psd_arms_m.end());
  w.value(0, "mass_kg", c.mass_kg);
  write_inertia(w, c.inertia_kgm2);
  w.value(0, "force_constant_npa", c.force_constant_npa);
  w.key(0, "actuators");
  for (int i = 0; i < kCoils; ++i) {
    const auto& g = c.actuators[static_cast<std::size_t>(i)].g;
    w.list(1, "coil" + std::to_string(i + 1), g.begin(), g.end());
  }
  w.value(0, "gravity_on", c.gravity_on ? "true" : "false");
  w.value(0, "gravity_mps2", c.gravity_mps2);
  w.key(0, "cable");
  w.per_axis(1, "stiffness", c.cable.stiffness);
  w.per_axis(1, "damping", c.cable.damping);
}

}  // namespace

std::string to_yaml(const PlatformConfig& c) {
  Writer w;
  w.value(0, "name", quoted(c.name));
  write_physical(w, c);
  w.key(0, "limits");
  w.value(1, "current_limit_a", c.limits.current_limit_a);
  w.xyz(1, "stroke_m", c.limits.stroke_m);
  w.value(1, "rotation_limit_rad", c.limits.rotation_limit_rad);
  write_control(w, c.control);
  write_sensors(w, c.sensors);
  w.key(0, "truth");
  w.value(1, "force_scale", c.truth.force_scale);
  w.value(1, "field_variation", c.truth.field_variation);
  w.xyz(1, "com_offset_m", c.truth.com_offset_m);
  w.value(1, "integrator_rate_hz", c.truth.integrator_rate_hz);
  return w.str();
}

}  // namespace mvip::core
