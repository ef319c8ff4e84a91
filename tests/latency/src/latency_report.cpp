#include "latency_report.hpp"

#include <fmt/format.h>

namespace mvip::latency {

namespace {

double us(std::uint64_t ns) { return static_cast<double>(ns) / 1000.0; }
double ratio(std::uint64_t a, std::uint64_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }

}  // namespace

LatencySummary PingReport::one_way() const {
  LatencySummary s = round_trip;
  for (auto* v : {&s.p50, &s.p90, &s.p99, &s.p999, &s.max}) *v /= 2;
  s.mean /= 2.0;
  return s;
}

Comparison compare(const LoopReport& loop, const PingReport& seam, const PingReport& bare) {
  Comparison c;
  const LatencySummary s = seam.one_way(), b = bare.one_way();
  c.overhead_p50 = ratio(s.p50, b.p50);
  c.overhead_p99 = ratio(s.p99, b.p99);
  c.loop_vs_hops_p50 = ratio(loop.latency.p50, static_cast<std::uint64_t>(c.hops) * b.p50);
  c.loop_vs_hops_p99 = ratio(loop.latency.p99, static_cast<std::uint64_t>(c.hops) * b.p99);
  return c;
}

std::string format_summary(const std::string& label, const LatencySummary& s) {
  return fmt::format("{:<28} n={:<7} p50={:8.1f} p90={:8.1f} p99={:8.1f} p99.9={:8.1f} max={:9.1f} us", label, s.count,
                     us(s.p50), us(s.p90), us(s.p99), us(s.p999), us(s.max));
}

std::string format(const LoopReport& r) {
  const auto& c = r.counts;
  std::string cpu;
  for (const auto& p : r.cpu) cpu += fmt::format("{}{} {:.1f} %", cpu.empty() ? "\n  CPU of one core: " : ", ", p.name, p.percent_of_one_core);
  return format_summary("loop " + r.stack + " sensor->currents", r.latency) + cpu + "\n" +
         fmt::format("  {:.1f} s: {} frames, {} on time, {} late, {} unanswered -> deadline misses {} "
                     "(ratio {:.2e}); {} answers to unseen frames, {} duplicate frames, {} duplicate answers",
                     r.seconds, c.frames(), c.on_time, c.late, c.unanswered, c.misses(), c.miss_ratio(),
                     c.answers_without_frame, c.duplicate_frames, c.duplicate_answers);
}

std::string format(const PingReport& r) {
  const std::string label = "ping " + r.stack + " " + r.layer + " " + std::to_string(r.payload_bytes) + " B";
  return format_summary(label + " rtt", r.round_trip) + "\n" + format_summary(label + " 1-way", r.one_way()) + "\n" +
         fmt::format("  {} pings, {} lost", r.sent, r.lost);
}

std::string format(const Comparison& c) {
  return fmt::format("overhead of our layer (seam/bare one-way): p50 {:.2f}x, p99 {:.2f}x\n"
                     "loop / ({} hops x bare one-way): p50 {:.2f}x, p99 {:.2f}x",
                     c.overhead_p50, c.overhead_p99, c.hops, c.loop_vs_hops_p50, c.loop_vs_hops_p99);
}

nlohmann::json to_json(const LatencySummary& s) {
  return {{"count", s.count}, {"p50_ns", s.p50}, {"p90_ns", s.p90}, {"p99_ns", s.p99},
          {"p99_9_ns", s.p999}, {"max_ns", s.max}, {"mean_ns", s.mean}};
}

nlohmann::json to_json(const LoopReport& r) {
  const auto& c = r.counts;
  nlohmann::json cpu = nlohmann::json::array();
  for (const auto& p : r.cpu) cpu.push_back({{"name", p.name}, {"pid", p.pid}, {"percent", p.percent_of_one_core}});
  return {{"kind", "loop"}, {"stack", r.stack}, {"seconds", r.seconds}, {"latency", to_json(r.latency)}, {"cpu", cpu},
          {"frames", c.frames()}, {"on_time", c.on_time}, {"late", c.late}, {"unanswered", c.unanswered},
          {"deadline_misses", c.misses()}, {"miss_ratio", c.miss_ratio()},
          {"answers_without_frame", c.answers_without_frame}, {"duplicate_frames", c.duplicate_frames},
          {"duplicate_answers", c.duplicate_answers}, {"in_flight_at_end", c.in_flight_at_end}};
}

nlohmann::json to_json(const PingReport& r) {
  return {{"kind", "ping"}, {"stack", r.stack}, {"layer", r.layer}, {"payload_bytes", r.payload_bytes},
          {"round_trip", to_json(r.round_trip)}, {"one_way", to_json(r.one_way())},
          {"sent", r.sent}, {"lost", r.lost}};
}

nlohmann::json to_json(const Comparison& c) {
  return {{"overhead_p50", c.overhead_p50}, {"overhead_p99", c.overhead_p99}, {"hops", c.hops},
          {"loop_vs_hops_p50", c.loop_vs_hops_p50}, {"loop_vs_hops_p99", c.loop_vs_hops_p99}};
}

}  // namespace mvip::latency
