// mvip-latency: loop latency of the running chain and ping-pong baselines
// (seam and bare vendor API) on the same stack; see tests/latency/README.md.
#include <CLI/CLI.hpp>
#include <iostream>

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

void print(bool json, const nlohmann::json& j, const std::string& text) {
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << text << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mvip-latency: end-to-end loop latency and the bare-DDS baseline"};
  app.require_subcommand(1);
  ToolOptions o;
  bool json = false;
  std::string layer = "seam";
  auto* loop = app.add_subcommand("loop", "latency SensorFrame stamp -> CoilCurrents arrival of the running chain");
  auto* ping = app.add_subcommand("pingpong", "round trips of the loop's payload to an echo process this tool starts");
  auto* all = app.add_subcommand("all", "loop, then seam and bare ping-pong, and the ratios");
  auto* echo = app.add_subcommand("echo", "(internal) the echo side of pingpong");
  echo->group("");  // hidden from --help
  for (auto* sub : {loop, ping, all, echo}) {
    add_common(*sub, o);
    sub->add_flag("--json", json, "print JSON instead of text");
  }
  for (auto* sub : {ping, echo}) {
    sub->add_option("--layer", layer, "seam (our bus) or bare (vendor API, same confinement)")->capture_default_str();
  }
  ping->add_option("--payload-bytes", o.payload_bytes, "ping payload size")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (*echo) return serve_echo(o, parse_layer(layer));
    if (*loop) {
      const auto r = measure_loop(o);
      print(json, to_json(r), format(r));
    } else if (*ping) {
      const auto r = measure_pingpong(o, parse_layer(layer));
      print(json, to_json(r), format(r));
    } else {
      const auto l = measure_loop(o);
      const auto s = measure_pingpong(o, Layer::kSeam);
      const auto b = measure_pingpong(o, Layer::kBare);
      const auto c = compare(l, s, b);
      print(json, {{"loop", to_json(l)}, {"seam", to_json(s)}, {"bare", to_json(b)}, {"comparison", to_json(c)}},
            format(l) + "\n" + format(s) + "\n" + format(b) + "\n" + format(c));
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
