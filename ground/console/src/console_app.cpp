#include "mvip/ground/console_app.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "mvip/archive/sqlite.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "mvip/ground/archive_history.hpp"
#include "mvip/ground/status_view.hpp"
#include "mvip/ground/command_client.hpp"
#include "mvip/ground/console_commands.hpp"
#include "mvip/ground/mode_command.hpp"
#include "mvip/ground/web/web_console.hpp"
#include "mvip/health/mode_manager_config.hpp"
#include "mvip/runtime/component_options.hpp"

namespace mvip::ground {
namespace {

web::WebConsoleOptions serve_defaults() {
  web::WebConsoleOptions o;
  o.web_root = MVIP_WEB_ROOT;  // ground/web of the source tree
  return o;
}

struct Options {
  runtime::CommonOptions common;
  std::string partition;  // join one DDS partition (parallel setups, tests)
  ModeArgs mode;
  ModeArgs ack_fault;
  StatusArgs status;
  WatchArgs watch;
  HistoryArgs history;
  web::WebConsoleOptions serve = serve_defaults();
};

CLI::App* add_subcommand(CLI::App& app, Options& o, const std::string& name, const std::string& what) {
  auto* sub = app.add_subcommand(name, what);
  runtime::add_common_options(*sub, o.common, "console");
  sub->add_option("--partition", o.partition, "DDS partition to join (default: none)");
  return sub;
}

void add_serve(CLI::App& app, Options& o) {
  auto* serve = add_subcommand(app, o, "serve", "the web console (Open MCT): live and historical plots, limits, command panel");
  serve->add_option("--address", o.serve.address, "listen on this IP address (loopback unless told otherwise)")->capture_default_str();
  serve->add_option("--port", o.serve.port, "TCP port (0: any free one, printed)")->check(CLI::Range(0, 65535))->capture_default_str();
  serve->add_option("--archive", o.serve.archive, "show this recording (mvip-record) instead of the bus; commanding off");
  serve->add_option("--history", o.serve.history_s, "live history kept per point, s")->check(CLI::Range(1.0, 86400.0))->capture_default_str();
  serve->add_option("--duration", o.serve.duration_s, "stop after this long, s (0: until Ctrl-C)")->check(CLI::NonNegativeNumber)->capture_default_str();
  serve->add_option("--web-root", o.serve.web_root, "folder with app/ and node_modules/openmct")->capture_default_str();
}

void add_subcommands(CLI::App& app, Options& o) {
  auto* mode = add_subcommand(app, o, "mode", "command a mode and follow its acks to the end");
  mode->add_option("mode", o.mode.mode_name, valid_mode_names())->required();
  mode->add_option("--timeout", o.mode.goal_timeout_s, "goal timeout, s (0: health's default for the mode)")
      ->check(CLI::Range(0.0, health::ModeTimeouts{}.max_timeout_s))->capture_default_str();
  mode->add_option("--wait", o.mode.wait_s, "follow the acks this long, s (0: goal timeout + 5 s)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  auto* ack = add_subcommand(app, o, "ack-fault",
                             "acknowledge an emergency lock whose fault has cleared (EMERGENCY_LOCKED -> LOCKED)");
  ack->add_option("--wait", o.ack_fault.wait_s, "follow the acks this long, s (0: health's LOCK default + 5 s)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  auto* status = add_subcommand(app, o, "status", "mode, components' health, coil mask and last commands");
  status->add_flag("--json", o.status.json, "print JSON instead of a screen");
  status->add_option("--listen", o.status.listen_s, "listen this long before printing, s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  auto* watch = add_subcommand(app, o, "watch", "live telemetry, events and limit flags (5 Hz)");
  watch->add_option("--duration", o.watch.duration_s, "stop after this long, s (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  watch->add_flag("--once", o.watch.once, "print one frame without escape codes and exit");
  auto* history = add_subcommand(app, o, "history", "the last stage of every command heard on the bus");
  history->add_option("--archive", o.history.archive, "print every stage recorded in this archive (mvip-record) instead of listening");
  history->add_option("--listen", o.history.listen_s, "listen this long before printing, s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  add_serve(app, o);
}

// CLI11 would only say "A subcommand is required"; name the valid ones.
void reject_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  std::string valid;
  for (const auto* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return;
    valid += (valid.empty() ? "" : ", ") + sub->get_name();
  }
  throw std::invalid_argument("unknown command '" + std::string(argv[1]) + "': valid commands are " + valid);
}

int dispatch(const CLI::App& app, const Options& o, std::ostream& out, std::ostream& err) {
  runtime::apply_log_level(o.common.log_level);
  if (app.got_subcommand("mode")) parse_mode_name(o.mode.mode_name);  // a bad name fails before DDS starts
  if (app.got_subcommand("history") && !o.history.archive.empty()) {
    out << format_history(acks_from_archive(o.history.archive));  // no bus needed
    return kExitOk;
  }
  const auto platform = core::load_platform_config(o.common.platform_file);
  if (app.got_subcommand("serve") && !o.serve.archive.empty()) return web::run_web_console(nullptr, platform, o.serve, out, err);
  auto config = runtime::participant_config(o.common);
  if (!o.partition.empty()) config.partitions = {o.partition};
  auto participant = bus::create_participant(config);
  if (app.got_subcommand("mode")) return run_mode(*participant, o.mode, out, err);
  if (app.got_subcommand("ack-fault")) return run_ack_fault(*participant, o.ack_fault, out, err);
  if (app.got_subcommand("status")) return run_status(*participant, o.status, out, err);
  if (app.got_subcommand("watch")) return run_watch(*participant, platform, o.watch, out, err);
  if (app.got_subcommand("serve")) return web::run_web_console(participant.get(), platform, o.serve, out, err);
  return run_history(*participant, o.history, out, err);
}

}  // namespace

int run_console(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"mvip-ground: the MVIP operator console (mode commands, fault acknowledgement, status, live telemetry, history)"};
  app.require_subcommand(1);
  Options o;
  add_subcommands(app, o);
  try {
    reject_unknown_command(app, argc, argv);
    app.parse(argc, argv);
    return dispatch(app, o, out, err);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err) == 0 ? kExitOk : kExitUsage;
  } catch (const NoHealthError& e) {
    err << "mvip-ground: " << e.what() << "\n";
    return kExitNoAnswer;
  } catch (const std::invalid_argument& e) {
    err << "mvip-ground: " << e.what() << "\n";
    return kExitUsage;
  } catch (const archive::ArchiveError& e) {  // history --archive: missing, foreign or corrupt file
    err << "mvip-ground: " << e.what() << "\n";
    return kExitUsage;
  } catch (const bus::BusError& e) {  // unconfined or broken DDS configuration, bad --dds
    err << "mvip-ground: " << e.what() << "\n";
    return kExitUsage;
  } catch (const core::ConfigError& e) {
    err << "mvip-ground: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    err << "mvip-ground: " << e.what() << "\n";
    return kExitCommandFailed;
  }
}

}  // namespace mvip::ground
