// The operator's limit flags on PlatformTelemetry (docs/operations.md,
// "Ground console"): where a quantity stops being normal (WARN) and where it
// is about to trip FDIR or the hardware (ALARM). DDS-free.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::ground {

enum class Level { kOk, kWarn, kAlarm };
const char* to_string(Level level);  // "ok", "WARN", "ALARM"

struct TelemetryLimitsConfig {
  std::array<double, 3> translation_warn_m{1e-3, 1e-3, 0.8e-3};   // 20 % of the stroke per axis
  std::array<double, 3> translation_alarm_m{4e-3, 4e-3, 3.2e-3};  // 80 %: FDIR's near-stroke emergency lock
  double angle_warn_rad = 10e-3;                      // 10 % of the 0.1 rad rotation limit
  double angle_alarm_rad = 40e-3;
  double current_limit_a = 2.0;        // the allocator clamps here (saturation)
  double current_warn_fraction = 0.8;  // WARN above 80 %, ALARM at 100 %
  double stale_after_s = 0.5;          // 25 periods of the 50 Hz telemetry
  // Control's deadline misses over the last complete second, as a fraction
  // of its cycles: WARN above the loop's design target, ALARM above health's
  // FDIR threshold (FaultMonitorConfig::miss_rate_threshold: DEGRADED, event 310).
  double miss_rate_warn = 1e-4;
  double miss_rate_alarm = 1e-2;
};

// The limits of a platform: stroke and rotation fractions, its current limit.
TelemetryLimitsConfig limits_for(const core::PlatformConfig& platform);

struct LimitFlag {
  std::string quantity;  // "x", "rz", "coil 3", "deadline misses", "telemetry"
  Level level = Level::kOk;
  std::string text;      // e.g. "|x| 1.203 mm > 1.000 mm"
};

struct LimitAssessment {
  std::array<Level, 6> pose{};     // x y z rx ry rz
  std::array<Level, 8> current{};  // coils 1..8
  Level loop = Level::kOk;         // last second's deadline-miss rate
  Level stale = Level::kOk;        // telemetry age
  std::vector<LimitFlag> flags;    // every level above ok, in row order
  Level worst() const;
};

class TelemetryLimits {
 public:
  // Throws std::invalid_argument naming the field if a bound is not positive
  // and finite, or a warn bound is not below its alarm bound.
  explicit TelemetryLimits(TelemetryLimitsConfig config);

  // `age_s`: how long ago the console heard `sample`.
  LimitAssessment assess(const msg::PlatformTelemetry& sample, double age_s) const;
  const TelemetryLimitsConfig& config() const { return config_; }

 private:
  TelemetryLimitsConfig config_;
};

}  // namespace mvip::ground
