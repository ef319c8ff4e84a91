// Text and JSON forms of the measurements (DDS-free). Times are printed in
// microseconds; JSON carries nanoseconds.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "loop_matcher.hpp"
#include "pingpong.hpp"
#include "process_cpu.hpp"

namespace mvip::latency {

struct LoopReport {
  std::string stack;
  double seconds = 0.0;
  LatencySummary latency;
  LoopCounts counts;
  std::vector<ProcessCpu> cpu;           // of the watched processes, over `seconds`
  std::vector<std::uint64_t> sorted_ns;  // every latency (not printed; for the CDF)
};

struct PingReport {
  std::string stack;
  std::string layer;  // seam | bare
  std::size_t payload_bytes = 0;
  LatencySummary round_trip;
  LatencySummary one_way() const;  // round trip / 2
  std::uint64_t sent = 0, lost = 0;
};

// The figures the issue asks for, derived from one run.
struct Comparison {
  double overhead_p50 = 0.0, overhead_p99 = 0.0;  // seam one-way / bare one-way
  double loop_vs_hops_p50 = 0.0, loop_vs_hops_p99 = 0.0;  // loop / (hops x bare one-way)
  int hops = 4;  // plant -> sensing -> control -> allocation -> plant
};
Comparison compare(const LoopReport& loop, const PingReport& seam, const PingReport& bare);

std::string format_summary(const std::string& label, const LatencySummary& s);
std::string format(const LoopReport& r);
std::string format(const PingReport& r);
std::string format(const Comparison& c);

nlohmann::json to_json(const LatencySummary& s);
nlohmann::json to_json(const LoopReport& r);
nlohmann::json to_json(const PingReport& r);
nlohmann::json to_json(const Comparison& c);

}  // namespace mvip::latency
