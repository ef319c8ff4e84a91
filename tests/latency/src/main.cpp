// mvip-latency: loop latency of the running chain and ping-pong baselines
// (seam and bare vendor API) on the same stack, and the benchmark's tables
// (tests/latency/run-benchmark.sh drives it; docs/performance.md).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench_table.hpp"
#include "commands.hpp"
#include "mvip/bus/participant_config.hpp"

namespace {

using namespace mvip::latency;

void add_common(CLI::App& app, ToolOptions& o) {
  app.add_option("--dds", o.dds, "DDS stack: fast or cyclone (default: $MVIP_DDS, else fast)");
  app.add_option("--domain", o.domain, "DDS domain id (default: $MVIP_DDS_DOMAIN, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--duration", o.duration_s, "seconds to measure (each phase)")
      ->capture_default_str()->check(CLI::Range(0.1, 3600.0));
}

// "key=value" tags that label a result in the benchmark's tables.
nlohmann::json tags_of(const std::vector<std::string>& tags) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& t : tags) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--tag '" + t + "': expected KEY=VALUE");
    j[t.substr(0, eq)] = t.substr(eq + 1);
  }
  return j;
}

void print(bool json, nlohmann::json j, const std::string& text, const std::vector<std::string>& tags) {
  if (json) {
    if (!tags.empty()) j["tags"] = tags_of(tags);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << text << "\n";
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_cdf(const std::string& path, const LoopReport& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "# latency_us fraction_at_or_below (" << r.latency.count << " samples)\n";
  for (const auto& p : cdf(r.sorted_ns, 2000)) out << static_cast<double>(p.ns) / 1000.0 << " " << p.fraction << "\n";
}

int tabulate(const std::vector<std::string>& files) {
  std::vector<nlohmann::json> results;
  for (const auto& f : files) {
    try {
      results.push_back(nlohmann::json::parse(read_text(f)));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(f + ": not a JSON result: " + e.what());
    }
  }
  std::cout << markdown_tables(results);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mvip-latency: end-to-end loop latency and the bare-DDS baseline"};
  app.require_subcommand(1);
  ToolOptions o;
  bool json = false;
  std::string layer = "seam", cdf_path, ddsperf_log;
  std::vector<std::string> tags, files;
  auto* loop = app.add_subcommand("loop", "latency SensorFrame stamp -> CoilCurrents arrival of the running chain");
  auto* ping = app.add_subcommand("pingpong", "round trips of the loop's payload to an echo process this tool starts");
  auto* all = app.add_subcommand("all", "loop, then seam and bare ping-pong, and the ratios");
  auto* echo = app.add_subcommand("echo", "(internal) the echo side of pingpong");
  auto* table = app.add_subcommand("table", "Markdown tables of the benchmark from result files (JSON)");
  auto* ddsperf = app.add_subcommand("ddsperf-summary", "JSON summary of a `ddsperf ping` output");
  echo->group("");  // hidden from --help
  for (auto* sub : {loop, ping, all, echo}) {
    add_common(*sub, o);
    sub->add_flag("--json", json, "print JSON instead of text");
  }
  for (auto* sub : {loop, ping, ddsperf}) sub->add_option("--tag", tags, "KEY=VALUE label of the result (JSON)");
  for (auto* sub : {ping, echo}) {
    sub->add_option("--layer", layer, "seam (our bus) or bare (vendor API, same confinement)")->capture_default_str();
  }
  loop->add_option("--watch", o.watch, "NAME=PID: report that process's CPU over the measurement");
  loop->add_option("--cdf", cdf_path, "write the latency CDF (us, fraction) to this file");
  ping->add_option("--payload-bytes", o.payload_bytes, "ping payload size")->capture_default_str();
  table->add_option("results", files, "result files")->required();
  ddsperf->add_option("log", ddsperf_log, "saved output of `ddsperf ping`")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    if (*echo) return serve_echo(o, parse_layer(layer));
    if (*table) return tabulate(files);
    if (*ddsperf) {
      print(true, ddsperf_summary(read_text(ddsperf_log)), "", tags);
    } else if (*loop) {
      const auto r = measure_loop(o);
      if (!cdf_path.empty()) write_cdf(cdf_path, r);
      print(json, to_json(r), format(r), tags);
    } else if (*ping) {
      const auto r = measure_pingpong(o, parse_layer(layer));
      print(json, to_json(r), format(r), tags);
    } else {
      const auto l = measure_loop(o);
      const auto s = measure_pingpong(o, Layer::kSeam);
      const auto b = measure_pingpong(o, Layer::kBare);
      const auto c = compare(l, s, b);
      print(json, {{"loop", to_json(l)}, {"seam", to_json(s)}, {"bare", to_json(b)}, {"comparison", to_json(c)}},
            format(l) + "\n" + format(s) + "\n" + format(b) + "\n" + format(c), {});
    }
    return 0;
  } catch (const mvip::bus::ConfinementError& e) {
    std::cerr << "mvip-latency: refusing to start: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "mvip-latency: " << e.what() << "\n";
    return 2;
  }
}
