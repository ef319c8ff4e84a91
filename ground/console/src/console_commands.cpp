#include "mvip/ground/console_commands.hpp"

#include <fmt/format.h>


#include "mvip/ground/bus_view.hpp"
#include "mvip/ground/command_client.hpp"
#include "mvip/ground/mode_command.hpp"
#include "mvip/ground/status_view.hpp"
#include "mvip/ground/watch_view.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/shutdown.hpp"

namespace mvip::ground {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::chrono::milliseconds ms(double seconds) { return std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1e3)); }

std::string describe_timeout(double goal_timeout_s) {
  return goal_timeout_s > 0.0 ? fmt::format("{:.1f} s", goal_timeout_s) : std::string("health's default");
}

}  // namespace

namespace {

// One command of either kind, its stages printed as they arrive.
int run_command(bus::Participant& participant, msg::CommandKind kind, msg::Mode mode, const std::string& label,
                const ModeArgs& args, std::chrono::milliseconds wait, std::ostream& out, std::ostream& err) {
  CommandClient client(participant, args.issuer);
  Clock::time_point sent = Clock::now();
  client.on_sent([&](const msg::ModeCommand& cmd) {
    sent = Clock::now();
    out << fmt::format("command {} {} sent by {} (goal timeout {}, following acks for {:.1f} s)\n", cmd.command_id,
                       label, cmd.issuer, describe_timeout(cmd.timeout_s),
                       std::chrono::duration<double>(wait).count())
        << std::flush;
  });
  const auto outcome = client.command(kind, mode, args.goal_timeout_s, wait, [&](const msg::CommandAck& ack) {
    out << format_stage_line(ack, std::chrono::duration<double>(Clock::now() - sent).count()) << "\n" << std::flush;
  });
  if (outcome.timed_out) {
    err << "mvip-ground: " << outcome.reason << "\n";
    return kExitNoAnswer;
  }
  if (outcome.final_stage != msg::AckStage::kCompleted) {
    err << fmt::format("mvip-ground: {} {}: {}\n", label, msg::to_string(outcome.final_stage), outcome.reason);
    return kExitCommandFailed;
  }
  return kExitOk;
}

}  // namespace

int run_mode(bus::Participant& participant, const ModeArgs& args, std::ostream& out, std::ostream& err) {
  const msg::Mode mode = parse_mode_name(args.mode_name);  // bad names are usage errors, before any DDS
  const auto wait = args.wait_s > 0.0 ? ms(args.wait_s) : default_ack_wait(mode, args.goal_timeout_s);
  return run_command(participant, msg::CommandKind::kModeChange, mode, command_name(mode), args, wait, out, err);
}

int run_ack_fault(bus::Participant& participant, const ModeArgs& args, std::ostream& out, std::ostream& err) {
  // Health answers an acknowledgement at once; the margin is for the acks' travel.
  const auto wait = args.wait_s > 0.0 ? ms(args.wait_s) : default_ack_wait(msg::Mode::kLocked, 0.0);
  ModeArgs ack = args;
  ack.goal_timeout_s = 0.0;
  return run_command(participant, msg::CommandKind::kAckFault, msg::Mode::kLocked, "ACK_FAULT", ack, wait, out, err);
}

int run_status(bus::Participant& participant, const StatusArgs& args, std::ostream& out, std::ostream& /*err*/) {
  BusView view(participant);
  ConsoleState state;
  if (view.await_peer(state, kDiscoveryTimeout)) view.listen(state, ms(args.listen_s));
  const auto now = runtime::monotonic_ns();
  out << (args.json ? status_json(state, now).dump(2) + "\n" : format_status(state, now));
  return state.mode_state() ? kExitOk : kExitNoAnswer;
}

int run_watch(bus::Participant& participant, const core::PlatformConfig& platform, const WatchArgs& args,
              std::ostream& out, std::ostream& /*err*/) {
  const TelemetryLimits limits(limits_for(platform));
  BusView view(participant);
  ConsoleState state;
  if (args.once) {
    // Telemetry comes at 50 Hz once control's writer has matched, which on a
    // busy bus can take Fast DDS's 3 s discovery repair; the transient-local
    // events and mode state come right after discovery. Then draw once.
    view.await_peer(state, kDiscoveryTimeout);
    const auto start = Clock::now();
    view.listen(state, 5000ms, [&](const ConsoleState& s) { return s.telemetry() && Clock::now() - start > 300ms; });
    out << format_watch_frame(state, limits, runtime::monotonic_ns());
    return state.telemetry() ? kExitOk : kExitNoAnswer;
  }
  runtime::install_shutdown_handlers();
  const auto frame = ms(1.0 / args.refresh_hz);
  const auto end = Clock::now() + ms(args.duration_s);
  while (!runtime::shutdown_requested() && (args.duration_s <= 0.0 || Clock::now() < end)) {
    view.listen(state, frame);
    out << kAnsiClear << format_watch_frame(state, limits, runtime::monotonic_ns()) << std::flush;
  }
  return kExitOk;
}

int run_history(bus::Participant& participant, const HistoryArgs& args, std::ostream& out, std::ostream& /*err*/) {
  BusView view(participant);
  ConsoleState state;
  if (view.await_peer(state, kDiscoveryTimeout)) view.listen(state, ms(args.listen_s));
  out << format_history(state.acks());
  return kExitOk;
}

}  // namespace mvip::ground
