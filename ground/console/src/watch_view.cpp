#include "mvip/ground/watch_view.hpp"

#include <fmt/format.h>

#include <array>

#include "mvip/ground/status_view.hpp"

namespace mvip::ground {
namespace {

constexpr std::array<const char*, 6> kAxes{"x", "y", "z", "rx", "ry", "rz"};

std::string marker(Level level) { return level == Level::kOk ? "" : std::string("  << ") + to_string(level); }

// One row of a table: padded columns, then its marker, no trailing blanks.
std::string row(std::string text, Level level) {
  text += marker(level);
  text.erase(text.find_last_not_of(' ') + 1);
  return text + "\n";
}

std::string pose_rows(const msg::PlatformTelemetry& t, const LimitAssessment& a) {
  std::string out = fmt::format("{:<6} {:>14} {:>16}\n", "axis", "pose", "velocity");
  for (int i = 0; i < 6; ++i) {
    const bool linear = i < 3;
    const char* unit = linear ? "um" : "urad";
    out += row(fmt::format("{:<6} {:>+11.1f} {:<4} {:>+11.1f} {:<6}", kAxes[i], t.pose[i] * 1e6, unit,
                           t.velocity[i] * 1e6, linear ? "um/s" : "urad/s"),
               a.pose[i]);
  }
  return out;
}

std::string current_rows(const msg::PlatformTelemetry& t, const LimitAssessment& a) {
  std::string out = fmt::format("{:<6} {:>10}\n", "coil", "current");
  for (int c = 0; c < 8; ++c) {
    const bool healthy = (t.coil_health_mask >> c) & 1u;
    out += row(fmt::format("{:<6} {:>+8.3f} A{}", c + 1, t.current[c], healthy ? "" : "  (unhealthy)"), a.current[c]);
  }
  return out;
}

std::string telemetry_block(const HeardTelemetry& heard, const TelemetryLimits& limits, std::uint64_t now_ns) {
  const auto& t = heard.sample;
  const double age = now_ns > heard.heard_ns ? static_cast<double>(now_ns - heard.heard_ns) * 1e-9 : 0.0;
  const auto a = limits.assess(t, age);
  const auto& l = t.loop;
  std::string out = fmt::format("mode {}   telemetry seq {}   heard {:.2f} s ago{}\n\n", msg::to_string(t.mode), t.seq,
                                age, marker(a.stale));
  out += pose_rows(t, a) + "\n" + current_rows(t, a);
  out += fmt::format("power  {:.2f} W\n", t.power_w);
  out += fmt::format("loop   {} cycles, {} deadline misses, jitter {:.1f} us since start; last second {} cycles, "
                     "{} late, latency p50 {:.1f} p99 {:.1f} p99.9 {:.1f} max {:.1f} us{}\n",
                     l.cycles, l.deadline_misses, l.period_jitter_rms_us, l.last_second_cycles, l.last_second_misses,
                     l.last_second_p50_us, l.last_second_p99_us, l.last_second_p999_us, l.last_second_max_us,
                     marker(a.loop));
  out += fmt::format("\nlimits: {}\n", a.flags.empty() ? "all ok" : std::to_string(a.flags.size()) + " flagged");
  for (const auto& f : a.flags) out += fmt::format("  {:<5} {:<16} {}\n", to_string(f.level), f.quantity, f.text);
  return out;
}

std::string event_rows(const ConsoleState& state) {
  const auto& events = state.events();
  std::string out = fmt::format("\nevents (last {} of {})\n", std::min(kWatchEvents, events.size()), events.size());
  const std::size_t first = events.size() > kWatchEvents ? events.size() - kWatchEvents : 0;
  for (std::size_t i = first; i < events.size(); ++i) {
    const auto& e = events[i];
    out += fmt::format("  {:<8} {:<10} {:>3}  {}\n", msg::to_string(e.severity), e.source, e.code, e.text);
  }
  return out;
}

}  // namespace

std::string format_watch_frame(const ConsoleState& state, const TelemetryLimits& limits, std::uint64_t now_ns) {
  std::string out = "MVIP watch\n";
  if (const auto& heard = state.telemetry()) {
    out += telemetry_block(*heard, limits, now_ns);
  } else {
    out += "no telemetry heard (is mvip-control running?)\n";
  }
  if (const auto& m = state.mode_state()) out += "coil health  " + format_coil_mask(m->coil_health_mask) + "\n";
  return out + event_rows(state);
}

}  // namespace mvip::ground
