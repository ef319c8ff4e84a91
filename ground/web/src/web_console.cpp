#include "mvip/ground/web/web_console.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "http_server.hpp"
#include "mvip/archive/archive_reader.hpp"
#include "mvip/bus/cdr.hpp"
#include "mvip/ground/bus_view.hpp"
#include "mvip/ground/command_client.hpp"
#include "mvip/ground/inbox.hpp"
#include "mvip/ground/web/web_feed.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/shutdown.hpp"
#include "web_commands.hpp"

namespace mvip::ground::web {
namespace {

using nlohmann::json;
constexpr auto kPumpPeriod = std::chrono::milliseconds(20);  // 50 Hz: the telemetry's own rate

double unix_ms_now() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}
template <class T>
double time_of(const bus::Sample<T>& s) {
  return s.info.source_timestamp_ns ? static_cast<double>(s.info.source_timestamp_ns) * 1e-6 : unix_ms_now();
}

std::string random_token() {
  std::random_device rd;
  std::ostringstream s;
  for (int i = 0; i < 4; ++i) s << std::hex << rd();
  return s.str();
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string content_type(const std::string& path) {
  const auto ends = [&](const char* e) { return path.ends_with(e); };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js") || ends(".mjs")) return "text/javascript";
  if (ends(".css")) return "text/css";
  if (ends(".json") || ends(".map")) return "application/json";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".png")) return "image/png";
  if (ends(".woff")) return "font/woff";
  if (ends(".woff2")) return "font/woff2";
  return "application/octet-stream";
}

HttpReply error(int status, const std::string& message) { return {status, "application/json", json{{"error", message}}.dump()}; }

// The bus side: what the console hears, poured into the feed every pump.
struct BusSide {
  explicit BusSide(bus::Participant& p)
      : view(p), telemetry(p, bus::topics::kPlatformTelemetry), modes(p, bus::topics::kModeState),
        health(p, bus::topics::kHealthStatus), coils(p, bus::topics::kCoilCurrentsMonitor) {}
  json pump(WebFeed& feed, ConsoleState& state) {
    view.poll(state, runtime::monotonic_ns());
    json points = json::array();
    const auto take = [&](auto& inbox, auto on) {
      for (const auto& s : inbox.drain()) {
        if (!s.info.valid_data) continue;
        for (auto& p : (feed.*on)(s.data, time_of(s))) points.push_back(std::move(p));
      }
    };
    take(telemetry, &WebFeed::on_telemetry);
    take(modes, &WebFeed::on_mode_state);
    take(health, &WebFeed::on_health);
    take(coils, &WebFeed::on_coil_currents);
    return points;
  }
  BusView view;
  Inbox<msg::PlatformTelemetry> telemetry;
  Inbox<msg::ModeState> modes;
  Inbox<msg::HealthStatus> health;
  Inbox<msg::CoilCurrents> coils;
};

// A recording instead of the bus: every point of the archive into the feed.
std::size_t load_archive(const std::string& path, WebFeed& feed, ConsoleState& state) {
  archive::ArchiveReader reader(path);
  std::size_t samples = 0;
  archive::SampleFilter all;
  all.order = archive::SampleFilter::Order::kByReceiveTime;
  reader.for_each(all, [&](const archive::StoredSample& s) {
    const std::string& name = reader.topic(s.topic_id)->name;
    const double t = static_cast<double>(s.source_ns ? s.source_ns : s.receive_ns) * 1e-6;
    if (name == bus::topics::kPlatformTelemetry.spec.name) {
      const auto m = bus::cdr::deserialize<msg::PlatformTelemetry>(s.cdr);
      feed.on_telemetry(m, t);
      state.on_telemetry(m, 0);
    } else if (name == bus::topics::kModeState.spec.name) {
      const auto m = bus::cdr::deserialize<msg::ModeState>(s.cdr);
      feed.on_mode_state(m, t);
      state.on_mode_state(m);
    } else if (name == bus::topics::kHealthStatus.spec.name) {
      feed.on_health(bus::cdr::deserialize<msg::HealthStatus>(s.cdr), t);
    } else if (name == bus::topics::kCommandAck.spec.name) {
      state.on_ack(bus::cdr::deserialize<msg::CommandAck>(s.cdr));
    } else if (name == bus::topics::kEvent.spec.name) {
      state.on_event(bus::cdr::deserialize<msg::Event>(s.cdr));
    } else {
      return true;
    }
    ++samples;
    return true;
  });
  return samples;
}

class WebConsole {
 public:
  WebConsole(bus::Participant* participant, const core::PlatformConfig& platform, const WebConsoleOptions& o)
      : options_(o), feed_(limits_for(platform), o.archive.empty() ? o.history_s : 1e12),
        token_(o.token.empty() ? random_token() : o.token) {
    if (participant && o.archive.empty()) {
      bus_.emplace(*participant);
      commands_.emplace(*participant, o.issuer);
    }
  }
  std::size_t load(const std::string& archive) { return load_archive(archive, feed_, state_); }

  HttpReply handle(const HttpRequest& r) {
    if (r.method == "POST" && r.target == "/api/command") return command(r);
    if (r.method != "GET") return error(405, r.method + " " + r.target + ": only GET, and POST /api/command");
    if (r.target == "/api/dictionary") return {200, "application/json", feed_.dictionary().dump()};
    if (r.target == "/api/history") return history(r);
    if (r.target == "/api/panel") return {200, "application/json", panel().dump()};
    return file(r.target);
  }
  json pump() { return bus_ ? bus_->pump(feed_, state_) : json::array(); }
  json panel() const {
    json p = feed_.panel(state_, runtime::monotonic_ns());
    p["source"] = options_.archive.empty() ? "bus" : "archive " + options_.archive;
    p["commanding"] = commands_ ? commands_->busy() ? "busy" : "ready" : "off";
    return p;
  }
  const std::string& token() const { return token_; }

 private:
  HttpReply history(const HttpRequest& r) {
    const auto key = r.query.find("key");
    if (key == r.query.end() || !feed_.knows(key->second)) return error(404, "no such telemetry point; see /api/dictionary");
    try {
      const double start = std::stod(r.query.at("start")), end = std::stod(r.query.at("end"));
      const auto size = r.query.count("size") ? std::stoul(r.query.at("size")) : 2000ul;
      return {200, "application/json", feed_.history(key->second, start, end, std::min(size, 100000ul)).dump()};
    } catch (const std::exception&) {
      return error(400, "history needs numeric start and end (Unix ms) and an optional size");
    }
  }
  HttpReply command(const HttpRequest& r) {
    if (!commands_) return error(409, "this console shows an archive: commanding is off");
    const auto t = r.headers.find("x-mvip-token");
    if (t == r.headers.end() || t->second != token_) return error(403, "a command needs the token printed when the server started");
    const auto outcome = commands_->start(r.body);
    return outcome.accepted ? HttpReply{202, "application/json", json{{"command", outcome.name}}.dump()}
                            : error(outcome.status, outcome.message);
  }
  HttpReply file(std::string target) const {
    if (target.find("..") != std::string::npos) return error(400, "no '..' in paths");
    if (target == "/") target = "/app/index.html";
    std::string path;
    if (target.rfind("/app/", 0) == 0) path = options_.web_root + target;
    else if (target.rfind("/openmct/", 0) == 0) path = options_.web_root + "/node_modules/openmct/dist" + target.substr(8);
    else return error(404, target + ": not found");
    const auto body = read_file(path);
    if (!body) return error(404, target + ": not found");
    return {200, content_type(path), *body};
  }

  WebConsoleOptions options_;
  WebFeed feed_;
  ConsoleState state_;
  std::string token_;
  std::optional<BusSide> bus_;
  std::optional<WebCommands> commands_;
};

struct Pump {
  boost::asio::io_context& io;
  boost::asio::steady_timer timer{io};
  WebConsole& console;
  HttpServer& server;
  std::chrono::steady_clock::time_point end;
  int tick = 0;
};

// Every 20 ms on the io thread: new points to every page, the panel at 5 Hz.
void schedule_pump(Pump& p) {
  p.timer.expires_after(kPumpPeriod);
  p.timer.async_wait([&p](const boost::system::error_code& ec) {
    if (ec) return;
    if (runtime::shutdown_requested() || std::chrono::steady_clock::now() > p.end) return p.io.stop();
    auto points = p.console.pump();
    if (!points.empty()) p.server.broadcast_points(PointBatch::of(points));
    if (++p.tick % 10 == 0) p.server.broadcast_panel(json{{"type", "panel"}, {"panel", p.console.panel()}}.dump());
    schedule_pump(p);
  });
}


}  // namespace

int run_web_console(bus::Participant* participant, const core::PlatformConfig& platform,
                    const WebConsoleOptions& options, std::ostream& out, std::ostream& err) {
  WebConsole console(participant, platform, options);
  if (!options.archive.empty()) out << "loaded " << console.load(options.archive) << " samples from " << options.archive << "\n";
  boost::asio::io_context io;
  HttpServer server(io, options.address, static_cast<unsigned short>(options.port),
                    [&](const HttpRequest& r) { return console.handle(r); });
  runtime::install_shutdown_handlers();
  out << "mvip-ground serve: http://" << options.address << ":" << server.port() << "/?token=" << console.token()
      << std::endl;
  const auto end = options.duration_s > 0 ? std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(options.duration_s * 1e3))
                                          : std::chrono::steady_clock::time_point::max();
  Pump pump{io, boost::asio::steady_timer(io), console, server, end};
  schedule_pump(pump);
  io.run();
  err << "mvip-ground serve: " << server.dropped_points() << " points dropped to slow pages\n";
  return 0;
}

}  // namespace mvip::ground::web
