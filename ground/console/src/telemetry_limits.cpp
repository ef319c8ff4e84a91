#include "mvip/ground/telemetry_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mvip::ground {
namespace {

constexpr std::array<const char*, 6> kAxes{"x", "y", "z", "rx", "ry", "rz"};
constexpr double kTranslationWarnFraction = 0.2;
constexpr double kTranslationAlarmFraction = 0.8;  // = FaultMonitor's near-stroke bound
constexpr double kAngleWarnFraction = 0.1;
constexpr double kAngleAlarmFraction = 0.4;

void require_bounds(double warn, double alarm, const std::string& name) {
  if (!(std::isfinite(warn) && std::isfinite(alarm) && warn > 0.0 && warn < alarm)) {
    throw std::invalid_argument(fmt::format("TelemetryLimitsConfig.{}: need 0 < warn < alarm, finite (got {} / {})",
                                            name, warn, alarm));
  }
}

Level level_of(double magnitude, double warn, double alarm) {
  if (magnitude >= alarm) return Level::kAlarm;
  if (magnitude > warn) return Level::kWarn;
  return Level::kOk;
}

void flag(LimitAssessment& a, Level level, std::string quantity, std::string text) {
  if (level != Level::kOk) a.flags.push_back({std::move(quantity), level, std::move(text)});
}

}  // namespace

const char* to_string(Level level) {
  switch (level) {
    case Level::kOk: return "ok";
    case Level::kWarn: return "WARN";
    default: return "ALARM";
  }
}

Level LimitAssessment::worst() const {
  Level w = Level::kOk;
  for (const auto& f : flags) w = std::max(w, f.level);
  return w;
}

TelemetryLimitsConfig limits_for(const core::PlatformConfig& platform) {
  TelemetryLimitsConfig c;
  for (int i = 0; i < 3; ++i) {
    c.translation_warn_m[i] = kTranslationWarnFraction * platform.limits.stroke_m[i];
    c.translation_alarm_m[i] = kTranslationAlarmFraction * platform.limits.stroke_m[i];
  }
  c.angle_warn_rad = kAngleWarnFraction * platform.limits.rotation_limit_rad;
  c.angle_alarm_rad = kAngleAlarmFraction * platform.limits.rotation_limit_rad;
  c.current_limit_a = platform.limits.current_limit_a;
  return c;
}

TelemetryLimits::TelemetryLimits(TelemetryLimitsConfig config) : config_(config) {
  for (int i = 0; i < 3; ++i) {
    require_bounds(config.translation_warn_m[i], config.translation_alarm_m[i],
                   fmt::format("translation[{}]", kAxes[i]));
  }
  require_bounds(config.angle_warn_rad, config.angle_alarm_rad, "angle");
  require_bounds(config.current_warn_fraction * config.current_limit_a, config.current_limit_a, "current");
  require_bounds(config.miss_rate_warn, config.miss_rate_alarm, "miss_rate");
  if (!(config.stale_after_s > 0.0 && std::isfinite(config.stale_after_s))) {
    throw std::invalid_argument(fmt::format("TelemetryLimitsConfig.stale_after_s must be positive (got {})",
                                            config.stale_after_s));
  }
}

LimitAssessment TelemetryLimits::assess(const msg::PlatformTelemetry& t, double age_s) const {
  LimitAssessment a;
  for (int i = 0; i < 3; ++i) {
    const double v = std::abs(t.pose[i]);
    a.pose[i] = level_of(v, config_.translation_warn_m[i], config_.translation_alarm_m[i]);
    const double bound = a.pose[i] == Level::kAlarm ? config_.translation_alarm_m[i] : config_.translation_warn_m[i];
    flag(a, a.pose[i], kAxes[i], fmt::format("|{}| {:.3f} mm > {:.3f} mm", kAxes[i], v * 1e3, bound * 1e3));
  }
  for (int i = 3; i < 6; ++i) {
    const double v = std::abs(t.pose[i]);
    a.pose[i] = level_of(v, config_.angle_warn_rad, config_.angle_alarm_rad);
    const double bound = a.pose[i] == Level::kAlarm ? config_.angle_alarm_rad : config_.angle_warn_rad;
    flag(a, a.pose[i], kAxes[i], fmt::format("|{}| {:.1f} mrad > {:.1f} mrad", kAxes[i], v * 1e3, bound * 1e3));
  }
  const double warn_a = config_.current_warn_fraction * config_.current_limit_a;
  for (int c = 0; c < 8; ++c) {
    const double v = std::abs(t.current[c]);
    a.current[c] = level_of(v, warn_a, config_.current_limit_a);
    flag(a, a.current[c], fmt::format("coil {}", c + 1),
         fmt::format("|I{}| {:.3f} A = {:.0f} % of {:.2f} A", c + 1, v, 100.0 * v / config_.current_limit_a,
                     config_.current_limit_a));
  }
  const auto& l = t.loop;
  const double miss_rate = l.last_second_cycles > 0 ? static_cast<double>(l.last_second_misses) / l.last_second_cycles : 0.0;
  a.loop = miss_rate > config_.miss_rate_alarm ? Level::kAlarm : miss_rate > config_.miss_rate_warn ? Level::kWarn : Level::kOk;
  flag(a, a.loop, "deadline misses",
       fmt::format("{} of {} cycles late in the last second ({:.2g} > {:.2g})", l.last_second_misses,
                   l.last_second_cycles, miss_rate, a.loop == Level::kAlarm ? config_.miss_rate_alarm : config_.miss_rate_warn));
  a.stale = age_s > config_.stale_after_s ? Level::kAlarm : Level::kOk;
  flag(a, a.stale, "telemetry", fmt::format("stale: last heard {:.1f} s ago (> {:.1f} s)", age_s, config_.stale_after_s));
  return a;
}

}  // namespace mvip::ground
