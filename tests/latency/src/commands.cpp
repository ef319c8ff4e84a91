#include "commands.hpp"

#include <unistd.h>

#include <stdexcept>
#include <vector>

#include "mvip/runtime/child_process.hpp"
#include "loop_probe.hpp"
#include "mvip/bus/participant.hpp"
#include "mvip/runtime/shutdown.hpp"
#include "pingpong.hpp"

namespace mvip::latency {

namespace {

std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

std::string self_path() {
  std::vector<char> buffer(4096);
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable (/proc/self/exe) to start the echo");
  return std::string(buffer.data(), static_cast<std::size_t>(n));
}

void check_payload(std::size_t bytes) {
  if (bytes != kCoilCurrentsPayloadBytes) {
    throw std::invalid_argument("--payload-bytes " + std::to_string(bytes) + ": only " +
                                std::to_string(kCoilCurrentsPayloadBytes) +
                                " (mvip::CoilCurrents, the loop's payload) is supported");
  }
}

const char* to_string(Layer layer) { return layer == Layer::kSeam ? "seam" : "bare"; }

}  // namespace

Layer parse_layer(const std::string& text) {
  if (text == "seam") return Layer::kSeam;
  if (text == "bare") return Layer::kBare;
  throw std::invalid_argument("unknown --layer '" + text + "': valid values are seam, bare");
}

bus::ParticipantConfig tool_config(const ToolOptions& o, const std::string& name) {
  auto config = bus::default_participant_config(name, o.dds);
  if (o.domain) config.domain_id = *o.domain;
  return config;
}

LoopReport measure_loop(const ToolOptions& o) {
  const auto config = tool_config(o, "latency");
  auto participant = bus::create_participant(config);
  ProcessCpuMeter cpu;
  for (const auto& w : o.watch) cpu.watch(w);  // throws on a malformed NAME=PID before any waiting
  LoopProbeConfig probe;
  probe.duration = seconds(o.duration_s);
  probe.on_start = [&cpu] { cpu.start(); };
  LoopResult r = run_loop_probe(*participant, probe);
  return LoopReport{bus::to_string(config.stack), r.seconds, r.latency, r.counts, cpu.stop(r.seconds), std::move(r.sorted_ns)};
}

PingReport measure_pingpong(const ToolOptions& o, Layer layer) {
  check_payload(o.payload_bytes);
  const auto config = tool_config(o, "latency-ping");
  auto link = make_link(config, layer, Role::kPinger);  // confinement refusal happens here, before any child
  // The echo stops by itself 30 s after the measurement should have ended.
  runtime::ChildProcess echo({{self_path(), "echo", "--dds", bus::to_string(config.stack), "--domain",
                               std::to_string(config.domain_id), "--layer", to_string(layer), "--duration",
                               std::to_string(o.duration_s + 30.0)},
                              {},
                              ""});
  PingerConfig pinger;
  pinger.duration = seconds(o.duration_s);
  PingResult r;
  try {
    r = run_pinger(*link, pinger);
  } catch (const std::runtime_error& e) {
    if (const auto code = echo.wait_for_exit(std::chrono::milliseconds(0))) {
      throw std::runtime_error(std::string(e.what()) + " (the echo process exited with code " +
                               std::to_string(*code) + ")");
    }
    throw;
  }
  echo.stop();
  if (r.round_trips.size() == 0) throw std::runtime_error("ping-pong: no pong came back in " + std::to_string(r.sent) + " pings");
  return PingReport{bus::to_string(config.stack), to_string(layer), o.payload_bytes, r.round_trips.summarize(),
                    r.sent, r.lost};
}

int serve_echo(const ToolOptions& o, Layer layer) {
  runtime::install_shutdown_handlers();
  const auto config = tool_config(o, "latency-echo");
  auto link = make_link(config, layer, Role::kEcho);
  run_echo(*link, seconds(o.duration_s), [] { return runtime::shutdown_requested(); });
  return 0;
}

}  // namespace mvip::latency
