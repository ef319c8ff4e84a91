#include "mvip/ground/web/web_feed.hpp"

#include <array>

namespace mvip::ground::web {
namespace {

using nlohmann::json;

// The unit of a dictionary key, from the field it names (docs/icd.md).
std::string unit_of(const std::string& key) {
  const auto has = [&](const char* s) { return key.find(s) != std::string::npos; };
  const auto axis = [&]() -> int {
    const auto open = key.rfind('[');
    return open == std::string::npos ? -1 : std::stoi(key.substr(open + 1));
  };
  if (has(".pose[")) return axis() < 3 ? "m" : "rad";
  if (has(".velocity[")) return axis() < 3 ? "m/s" : "rad/s";
  if (has("_accel[")) return "m/s^2";
  if (has(".wrench[")) return axis() < 3 ? "N" : "N m";
  if (has(".current[") || has(".currents[")) return "A";
  if (has("power_w")) return "W";
  if (has("_us")) return "us";
  if (has("cpu_percent")) return "%";
  if (has("_ns")) return "ns";
  return "";
}

std::string name_of(const std::string& key) {
  std::string n = key;
  for (char& c : n) c = c == '.' ? ' ' : c;
  return n;
}

void add_measurements(json& out, const NumericFields& fields, const std::string& source) {
  for (const auto& [key, value] : fields) {
    (void)value;
    out.push_back({{"key", key}, {"name", name_of(key)}, {"unit", unit_of(key)}, {"source", source}});
  }
}

json limit(double warn, double alarm) { return {{"warn", warn}, {"alarm", alarm}}; }

// The console's limit table (TelemetryLimitsConfig) on the keys it covers:
// |value| above warn is yellow, above alarm red, as `mvip-ground watch` flags.
void attach_limits(json& measurements, const TelemetryLimitsConfig& c) {
  for (auto& m : measurements) {
    const std::string key = m["key"];
    for (int i = 0; i < 6; ++i) {
      if (key != "telemetry.pose[" + std::to_string(i) + "]") continue;
      m["limits"] = i < 3 ? limit(c.translation_warn_m[i], c.translation_alarm_m[i]) : limit(c.angle_warn_rad, c.angle_alarm_rad);
    }
    if (key.rfind("telemetry.current[", 0) == 0) {
      m["limits"] = limit(c.current_limit_a * c.current_warn_fraction, c.current_limit_a);
    }
  }
}

json point(const std::string& key, double t_ms, double value) {
  return {{"id", key}, {"timestamp", t_ms}, {"value", value}};
}

}  // namespace

WebFeed::WebFeed(TelemetryLimitsConfig limits, double history_window_s)
    : limits_(limits), history_(history_window_s * 1e3) {
  json m = json::array();
  add_measurements(m, numeric_fields(msg::PlatformTelemetry{}, "telemetry"), "mvip/platform_telemetry");
  add_measurements(m, numeric_fields(msg::ModeState{}, "mode_state"), "mvip/mode_state");
  add_measurements(m, numeric_fields(msg::CoilCurrents{}, "coil_currents"), "mvip/monitor/coil_currents");
  for (const auto& c : kDictionaryComponents) add_measurements(m, numeric_fields(msg::HealthStatus{}, "health." + c), "mvip/health_status");
  attach_limits(m, limits_.config());
  dictionary_ = {{"name", "MVIP"}, {"key", "mvip"}, {"measurements", std::move(m)}};
}

json WebFeed::points(const NumericFields& fields, double now_ms) {
  json out = json::array();
  for (const auto& [key, value] : fields) {
    history_.add(key, {now_ms, value});
    out.push_back(point(key, now_ms, value));
  }
  return out;
}

json WebFeed::on_telemetry(const msg::PlatformTelemetry& t, double now_ms) { return points(numeric_fields(t, "telemetry"), now_ms); }
json WebFeed::on_mode_state(const msg::ModeState& s, double now_ms) { return points(numeric_fields(s, "mode_state"), now_ms); }

json WebFeed::on_health(const msg::HealthStatus& h, double now_ms) {
  if (std::find(kDictionaryComponents.begin(), kDictionaryComponents.end(), h.component_name) == kDictionaryComponents.end()) {
    return json::array();  // not in the dictionary: a page could not ask for it
  }
  return points(numeric_fields(h, "health." + h.component_name), now_ms);
}

json WebFeed::on_coil_currents(const msg::CoilCurrents& c, double now_ms) {
  if (coil_samples_++ % kCoilCurrentsEvery != 0) return json::array();
  return points(numeric_fields(c, "coil_currents"), now_ms);
}

bool WebFeed::knows(const std::string& key) const {
  for (const auto& m : dictionary_["measurements"]) {
    if (m["key"] == key) return true;
  }
  return false;
}

json WebFeed::history(const std::string& key, double start_ms, double end_ms, std::size_t size) const {
  json out = json::array();
  for (const auto& p : history_.query(key, start_ms, end_ms, size)) out.push_back(point(key, p.t_ms, p.value));
  return out;
}

json WebFeed::panel(const ConsoleState& state, std::uint64_t now_ns) const {
  json p;
  const auto& ms = state.mode_state();
  p["mode"] = ms ? json(msg::to_string(ms->mode)) : json(nullptr);
  p["coil_health_mask"] = ms ? json(ms->coil_health_mask) : json(nullptr);
  p["components"] = json::array();
  for (const auto& [name, heard] : state.components()) {
    const double age = now_ns > heard.heard_ns ? static_cast<double>(now_ns - heard.heard_ns) * 1e-9 : 0.0;
    p["components"].push_back({{"name", name}, {"state", msg::to_string(heard.status.state)},
                               {"detail", heard.status.detail}, {"cpu_percent", heard.status.process_cpu_percent},
                               {"fault_bits", heard.status.fault_bits},
                               {"alive", heard.writer_alive}, {"age_s", age}});
  }
  p["acks"] = json::array();
  for (const auto& a : state.acks()) {
    p["acks"].push_back({{"command_id", std::to_string(a.command_id)}, {"kind", msg::to_string(a.kind)},
                         {"requested_mode", msg::to_string(a.requested_mode)}, {"stage", msg::to_string(a.stage)},
                         {"reason", a.reason}, {"issuer", a.issuer}});
  }
  p["events"] = json::array();
  for (const auto& e : state.events()) {
    p["events"].push_back({{"seq", e.seq}, {"severity", msg::to_string(e.severity)}, {"source", e.source},
                           {"code", e.code}, {"text", e.text}});
  }
  json flags = json::array();
  std::string worst = "ok";
  if (const auto& t = state.telemetry()) {
    const double age = now_ns > t->heard_ns ? static_cast<double>(now_ns - t->heard_ns) * 1e-9 : 0.0;
    const auto a = limits_.assess(t->sample, age);
    worst = to_string(a.worst());
    for (const auto& f : a.flags) flags.push_back({{"quantity", f.quantity}, {"level", to_string(f.level)}, {"text", f.text}});
  }
  p["limits"] = {{"worst", worst}, {"flags", std::move(flags)}};
  return p;
}

}  // namespace mvip::ground::web
