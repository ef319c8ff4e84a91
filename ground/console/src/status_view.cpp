#include "mvip/ground/status_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "mvip/ground/mode_command.hpp"

namespace mvip::ground {
namespace {

constexpr std::size_t kStatusAcks = 5;  // the last acks shown by `status`

double age_s(std::uint64_t heard_ns, std::uint64_t now_ns) {
  return now_ns > heard_ns ? static_cast<double>(now_ns - heard_ns) * 1e-9 : 0.0;
}

// The loop's last complete second: what it does now, not since boot.
std::string format_loop(const msg::LoopStatistics& l) {
  if (l.cycles == 0) return "-";
  std::string out = fmt::format("{} cyc, {} miss", l.cycles, l.deadline_misses);
  if (l.last_second_cycles == 0) return out + "; last s: -";
  out += fmt::format("; last s: {} cyc, {} miss, p50 {:.1f} p99 {:.1f} p99.9 {:.1f} max {:.1f} us", l.last_second_cycles,
                     l.last_second_misses, l.last_second_p50_us, l.last_second_p99_us, l.last_second_p999_us,
                     l.last_second_max_us);
  if (l.loop_thread_cpu_percent >= 0.0) out += fmt::format(", loop thread {:.1f} % CPU", l.loop_thread_cpu_percent);
  return out;
}

std::string format_cpu(double percent) { return percent < 0.0 ? "-" : fmt::format("{:.1f} %", percent); }

// Survived failures since the process started: loop exceptions / data
// callback exceptions / samples rejected on arrival.
std::string format_failures(const msg::HealthStatus& s) {
  return fmt::format("{}/{}/{}", s.loop_exceptions, s.callback_exceptions, s.samples_rejected);
}

std::string format_component(const HeardHealth& h, std::uint64_t now_ns) {
  const auto& s = h.status;
  return fmt::format("  {:<12} {:<9} {:>6.1f} s {:>7} {:>7} {:>11}  {:<32}  {}{}\n", s.component_name,
                     msg::to_string(s.state), age_s(h.heard_ns, now_ns), s.heartbeat, format_cpu(s.process_cpu_percent),
                     format_failures(s), s.detail, format_loop(s.loop), h.writer_alive ? "" : "  [writer gone]");
}

nlohmann::json loop_json(const msg::LoopStatistics& l) {
  return {{"cycles", l.cycles},
          {"deadline_misses", l.deadline_misses},
          {"period_jitter_rms_us", l.period_jitter_rms_us},
          {"latency_max_us", l.latency_max_us},
          {"last_second",
           {{"end_ns", l.last_second_end_ns},
            {"cycles", l.last_second_cycles},
            {"deadline_misses", l.last_second_misses},
            {"latency_p50_us", l.last_second_p50_us},
            {"latency_p99_us", l.last_second_p99_us},
            {"latency_p999_us", l.last_second_p999_us},
            {"latency_max_us", l.last_second_max_us},
            {"loop_thread_cpu_percent", l.loop_thread_cpu_percent}}}};
}

nlohmann::json ack_json(const msg::CommandAck& a) {
  return {{"command_id", a.command_id}, {"stage", msg::to_string(a.stage)},
          {"kind", msg::to_string(a.kind)}, {"requested_mode", msg::to_string(a.requested_mode)}, {"current_mode", msg::to_string(a.current_mode)},
          {"stamp_ns", a.stamp_ns}, {"issuer", a.issuer}, {"reason", a.reason}};
}

}  // namespace

std::string format_coil_mask(std::uint8_t mask) {
  std::string out = fmt::format("0x{:02X} ", mask);
  for (int coil = 1; coil <= 8; ++coil) {
    out += fmt::format(" {}:{}", coil, (mask >> (coil - 1)) & 1u ? "ok" : "FAIL");
  }
  return out;
}

std::string format_stage_line(const msg::CommandAck& ack, double since_sent_s) {
  std::string line = fmt::format("+{:.3f} s {:<9} (mode {})", since_sent_s, msg::to_string(ack.stage),
                                 msg::to_string(ack.current_mode));
  if (!ack.reason.empty()) line += ": " + ack.reason;
  return line;
}

std::string format_history(std::vector<msg::CommandAck> acks) {
  if (acks.empty()) return "no commands\n";
  std::stable_sort(acks.begin(), acks.end(), [](const msg::CommandAck& a, const msg::CommandAck& b) {
    return std::tie(a.stamp_ns, a.command_id) < std::tie(b.stamp_ns, b.command_id);
  });
  std::string out = fmt::format("{:>14}  {:>20}  {:<12} {:<9} {:<9} {:<16} {}\n", "stamp s", "command id", "issuer",
                                "requested", "stage", "mode after", "reason");
  for (const auto& a : acks) {
    out += fmt::format("{:>14.3f}  {:>20}  {:<12} {:<9} {:<9} {:<16} {}\n", static_cast<double>(a.stamp_ns) * 1e-9,
                       a.command_id, a.issuer, command_name(a), msg::to_string(a.stage),
                       msg::to_string(a.current_mode), a.reason);
  }
  return out;
}

std::string format_status(const ConsoleState& state, std::uint64_t now_ns) {
  std::string out;
  if (const auto& m = state.mode_state()) {
    out += fmt::format("mode         {}  (epoch {} seq {}, active command {})\n", msg::to_string(m->mode), m->epoch,
                       m->seq, m->active_command_id == 0 ? std::string("none") : std::to_string(m->active_command_id));
    out += "coil health  " + format_coil_mask(m->coil_health_mask) + "\n";
    out += fmt::format("commands     {} received: {} accepted, {} rejected ({} over the rate, {} stale), {} duplicates\n",
                       m->commands_received, m->commands_accepted, m->commands_rejected, m->commands_rate_limited,
                       m->commands_stale, m->commands_duplicate);
  } else {
    out += "mode         unknown (no ModeState heard: is mvip-health running?)\n";
  }
  out += fmt::format("\ncomponents ({})\n  {:<12} {:<9} {:>8} {:>7} {:>7} {:>11}  {:<32}  {}\n",
                     state.components().size(), "name", "state", "heard", "beat", "cpu", "loop/cb/rej", "detail", "loop");
  for (const auto& [name, heard] : state.components()) out += format_component(heard, now_ns);
  auto acks = state.acks();
  if (acks.size() > kStatusAcks) acks.erase(acks.begin(), acks.end() - static_cast<std::ptrdiff_t>(kStatusAcks));
  out += "\nlast commands\n" + format_history(acks);
  return out;
}

nlohmann::json status_json(const ConsoleState& state, std::uint64_t now_ns) {
  nlohmann::json j;
  j["mode"] = nullptr;
  if (const auto& m = state.mode_state()) {
    nlohmann::json coils = nlohmann::json::array();
    for (int c = 0; c < 8; ++c) coils.push_back(((m->coil_health_mask >> c) & 1u) != 0);
    j["mode"] = {{"mode", msg::to_string(m->mode)}, {"epoch", m->epoch}, {"seq", m->seq},
                 {"active_command_id", m->active_command_id}, {"coil_health_mask", m->coil_health_mask},
                 {"coil_healthy", coils},
                 {"commands", {{"received", m->commands_received}, {"accepted", m->commands_accepted},
                               {"rejected", m->commands_rejected}, {"rate_limited", m->commands_rate_limited},
                               {"stale", m->commands_stale}, {"duplicate", m->commands_duplicate}}}};
  }
  j["components"] = nlohmann::json::array();
  for (const auto& [name, h] : state.components()) {
    j["components"].push_back({{"name", name}, {"state", msg::to_string(h.status.state)},
                               {"mode", msg::to_string(h.status.mode)}, {"heartbeat", h.status.heartbeat},
                               {"heard_s_ago", age_s(h.heard_ns, now_ns)}, {"detail", h.status.detail},
                               {"writer_alive", h.writer_alive}, {"process_cpu_percent", h.status.process_cpu_percent},
                               {"loop_exceptions", h.status.loop_exceptions},
                               {"callback_exceptions", h.status.callback_exceptions},
                               {"samples_rejected", h.status.samples_rejected}, {"loop", loop_json(h.status.loop)}});
  }
  j["acks"] = nlohmann::json::array();
  for (const auto& a : state.acks()) j["acks"].push_back(ack_json(a));
  return j;
}

}  // namespace mvip::ground
