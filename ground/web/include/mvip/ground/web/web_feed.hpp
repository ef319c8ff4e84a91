// What the web console's pages are told, built from the messages the console
// hears: the telemetry dictionary (every point a page can plot, with unit
// and limits), the points of each new sample (for the live WebSocket feed,
// kept in a PointHistory for historical queries) and the panel state (mode,
// coil health, components, command stages, events, limit flags). DDS-free:
// the server only moves its JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mvip/ground/console_state.hpp"
#include "mvip/ground/telemetry_limits.hpp"
#include "mvip/ground/web/telemetry_points.hpp"

namespace mvip::ground::web {

// The components whose HealthStatus fields are in the dictionary.
inline const std::vector<std::string> kDictionaryComponents{"plant", "sensing", "control", "allocation", "health",
                                                            "calibration"};
// CoilCurrents points come from the 100 Hz monitor topic, one in every 10:
// a page needs no more to follow the coils, and the console reads no 2 kHz topic.
inline constexpr int kCoilCurrentsEvery = 10;

class WebFeed {
 public:
  WebFeed(TelemetryLimitsConfig limits, double history_window_s);

  // Open MCT's dictionary: {"name", "key", "measurements": [{"key", "name",
  // "unit", "source", "limits"?}]}.
  const nlohmann::json& dictionary() const { return dictionary_; }

  // Each returns the new points as {"id", "timestamp", "value"} objects and
  // keeps them for history. Times are the console's arrival time, Unix ms.
  nlohmann::json on_telemetry(const msg::PlatformTelemetry& t, double now_ms);
  nlohmann::json on_mode_state(const msg::ModeState& s, double now_ms);
  nlohmann::json on_health(const msg::HealthStatus& h, double now_ms);
  nlohmann::json on_coil_currents(const msg::CoilCurrents& c, double now_ms);  // every kCoilCurrentsEvery-th

  // The points of `key` in [start_ms, end_ms], at most `size`, as a JSON array.
  nlohmann::json history(const std::string& key, double start_ms, double end_ms, std::size_t size) const;
  bool knows(const std::string& key) const;

  // The command panel's view of `state` at `now_ns` (console clock).
  nlohmann::json panel(const ConsoleState& state, std::uint64_t now_ns) const;

 private:
  nlohmann::json points(const NumericFields& fields, double now_ms);

  TelemetryLimits limits_;
  PointHistory history_;
  nlohmann::json dictionary_;
  std::uint64_t coil_samples_ = 0;
};

}  // namespace mvip::ground::web
