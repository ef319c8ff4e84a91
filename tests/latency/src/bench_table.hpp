// The benchmark's tables for docs/performance.md, from the JSON results of
// one run (mvip-latency loop/pingpong --json --tag ..., ddsperf-summary).
// DDS-free; the smoke test under ctest checks exactly this output.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mvip::latency {

// Each result: {"kind": "loop"|"ping"|"ddsperf", "tags": {...}, ...}. A loop
// result carries tags stack, placement, scheduling, transport, and either
// the measurement or "error" (a configuration that measured nothing, e.g.
// no CoilCurrents: its row says so). Returns the
// loop table, then the floor table, in Markdown. Throws
// std::invalid_argument naming the result and the missing field when one is
// incomplete, and when there is no loop result at all.
std::string markdown_tables(const std::vector<nlohmann::json>& results);

// The per-second lines of `ddsperf ping` ("... 50% 16.1us 90% ... 99% 37.9us
// max 2147.1us cnt 27594"): a summary of the round trip in ns whose p50 and
// p99 are the medians of the per-second figures, max the largest maximum,
// count the sum. Throws std::invalid_argument when the text has no such line.
nlohmann::json ddsperf_summary(const std::string& ddsperf_output);

}  // namespace mvip::latency
