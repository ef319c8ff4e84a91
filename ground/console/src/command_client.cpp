#include "mvip/ground/command_client.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "mvip/ground/mode_command.hpp"
#include "mvip/runtime/clock.hpp"

namespace mvip::ground {
namespace {

using Clock = std::chrono::steady_clock;

// A command written in the moment between the writer matching health's
// reader and health's reader matching the writer is lost for good
// (docs/interop.md). With no ack after this long the same command (same id)
// is sent again: health drops a repeated id with event 700 and no ack, so a
// repeat can never execute twice or overwrite the first command's acks.
constexpr std::chrono::milliseconds kResendAfter{1000};
constexpr int kMaxResends = 2;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

CommandClient::CommandClient(bus::Participant& participant, std::string issuer)
    : issuer_(std::move(issuer)),
      writer_(participant.create_writer(bus::topics::kModeCommand)),
      acks_(participant, bus::topics::kCommandAck),
      modes_(participant.create_reader(bus::topics::kModeState)) {}

// Health's endpoints, then (within what is left of the match timeout) a
// ModeState for the manager's clock: transient-local, it arrives with the
// match. Without one the command goes out on the console's own clock.
void CommandClient::await_health() {
  const auto start = Clock::now();
  auto left = [&] {
    return std::max(std::chrono::milliseconds(0),
                    match_timeout_ - std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start));
  };
  const bool reader = writer_->wait_for_readers(1, match_timeout_);
  const bool acker = reader && acks_.wait_for_writers(1, left());
  hear_mode_states();
  if (reader && acker && !manager_clock_.known() && modes_->wait_for_writers(1, left())) {
    const auto until = Clock::now() + left();
    while (!manager_clock_.known() && Clock::now() < until) {
      modes_->wait(until - Clock::now());
      hear_mode_states();
    }
  }
  if (reader && acker) return;
  throw NoHealthError(fmt::format(
      "no health component answers: nothing {} within {:.1f} s; is mvip-health running on this DDS stack, "
      "domain and partition? (command not sent)",
      reader ? "writes mvip/command_ack" : "reads mvip/mode_command", seconds(match_timeout_)));
}

void CommandClient::hear_mode_states() {
  const auto now = runtime::monotonic_ns();
  std::vector<msg::ModeState> states;
  modes_->take_data(states);
  for (const auto& s : states) manager_clock_.heard(s, now);
}

msg::ModeCommand CommandClient::make_command(msg::CommandKind kind, msg::Mode mode, double goal_timeout_s) {
  hear_mode_states();
  msg::ModeCommand cmd;
  cmd.kind = kind;
  cmd.command_id = make_command_id();
  cmd.requested_mode = mode;
  cmd.issuer = issuer_;
  cmd.issued_ns = manager_clock_.now_ns(runtime::monotonic_ns());
  cmd.timeout_s = goal_timeout_s;
  return cmd;
}

CommandOutcome CommandClient::command_mode(msg::Mode mode, double goal_timeout_s, std::chrono::milliseconds wait,
                                           const std::function<void(const msg::CommandAck&)>& on_stage) {
  return command(msg::CommandKind::kModeChange, mode, goal_timeout_s, wait, on_stage);
}

CommandOutcome CommandClient::command(msg::CommandKind kind, msg::Mode mode, double goal_timeout_s,
                                      std::chrono::milliseconds wait,
                                      const std::function<void(const msg::CommandAck&)>& on_stage) {
  await_health();
  const auto cmd = make_command(kind, mode, goal_timeout_s);
  last_id_ = cmd.command_id;
  AckTracker tracker(cmd.command_id);
  const auto sent = Clock::now();
  const auto deadline = sent + wait;
  auto next_resend = sent + kResendAfter;
  int resends = 0;
  writer_->write(cmd);
  if (on_sent_) on_sent_(cmd);
  while (!tracker.finished() && Clock::now() < deadline) {
    const auto until = std::min(deadline, next_resend);
    acks_.wait(std::max(Clock::duration::zero(), until - Clock::now()));
    for (const auto& sample : acks_.drain()) {
      if (sample.info.valid_data && tracker.offer(sample.data) && on_stage) on_stage(sample.data);
    }
    if (tracker.stages().empty() && Clock::now() >= next_resend && resends < kMaxResends) {
      writer_->write(cmd);
      ++resends;
      next_resend = Clock::now() + kResendAfter;
    } else if (Clock::now() >= next_resend) {
      next_resend = deadline;
    }
  }
  return tracker.outcome(seconds(Clock::now() - sent));
}

}  // namespace mvip::ground
