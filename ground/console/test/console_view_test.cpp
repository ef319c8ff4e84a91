// ConsoleState and the screens drawn from it: status, history, watch.
#include <gtest/gtest.h>

#include "mvip/ground/status_view.hpp"
#include "mvip/ground/watch_view.hpp"

namespace mvip::ground {
namespace {

constexpr std::uint64_t kSecond = 1'000'000'000ull;

msg::CommandAck ack(std::uint64_t id, msg::AckStage stage, std::uint64_t stamp_s, std::string reason = {}) {
  msg::CommandAck a;
  a.command_id = id;
  a.stage = stage;
  a.requested_mode = msg::Mode::kIsolate;
  a.current_mode = msg::Mode::kLocked;
  a.stamp_ns = stamp_s * kSecond;
  a.issuer = "console";
  a.reason = std::move(reason);
  return a;
}

msg::HealthStatus health(const std::string& name, msg::ComponentState state) {
  msg::HealthStatus h;
  h.component_name = name;
  h.state = state;
  h.heartbeat = 12;
  h.detail = "all good";
  return h;
}

TEST(ConsoleState, KeepsTheNewestStageOfEachCommandInStampOrder) {
  ConsoleState s;
  s.on_ack(ack(5, msg::AckStage::kExecuting, 20));
  s.on_ack(ack(5, msg::AckStage::kAccepted, 19));  // a repeat from history: older stage
  s.on_ack(ack(3, msg::AckStage::kRejected, 10));
  s.on_ack(ack(5, msg::AckStage::kCompleted, 25));
  const auto acks = s.acks();
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].command_id, 3u);
  EXPECT_EQ(acks[1].stage, msg::AckStage::kCompleted);
}

TEST(ConsoleState, HoldsEachEventOnceAndTheNewest64) {
  ConsoleState s;
  msg::Event e;
  e.source = "health";
  for (std::uint64_t i = 1; i <= 70; ++i) {
    e.seq = i;
    s.on_event(e);
    s.on_event(e);  // delivered again
  }
  ASSERT_EQ(s.events().size(), ConsoleState::kEventsKept);
  EXPECT_EQ(s.events().front().seq, 7u);
  EXPECT_EQ(s.events().back().seq, 70u);
}

TEST(ConsoleState, AComponentWhoseWriterIsGoneIsMarked) {
  ConsoleState s;
  s.on_health(health("sensing", msg::ComponentState::kNominal), 0);
  s.on_health_gone("sensing");
  s.on_health_gone("never-heard");  // nothing to mark, nothing added
  ASSERT_EQ(s.components().size(), 1u);
  EXPECT_FALSE(s.components().at("sensing").writer_alive);
  EXPECT_NE(format_status(s, 0).find("[writer gone]"), std::string::npos);
}

TEST(StatusView, CoilMaskAsEightFlags) {
  EXPECT_EQ(format_coil_mask(0xFB), "0xFB  1:ok 2:ok 3:FAIL 4:ok 5:ok 6:ok 7:ok 8:ok");
  EXPECT_EQ(format_coil_mask(0x00).find("1:FAIL"), 6u);
}

TEST(StatusView, StageLineGivesTimeStageModeAndReason) {
  EXPECT_EQ(format_stage_line(ack(1, msg::AckStage::kAccepted, 0), 0.0123), "+0.012 s ACCEPTED  (mode LOCKED)");
  EXPECT_EQ(format_stage_line(ack(1, msg::AckStage::kRejected, 0, "not allowed"), 0.5),
            "+0.500 s REJECTED  (mode LOCKED): not allowed");
}

TEST(StatusView, HistoryPrintsTheSameWhateverOrderTheAcksCameIn) {
  const std::vector<msg::CommandAck> a{ack(9, msg::AckStage::kCompleted, 30), ack(4, msg::AckStage::kRejected, 10, "busy")};
  const std::vector<msg::CommandAck> b{a[1], a[0]};
  const auto text = format_history(a);
  EXPECT_EQ(text, format_history(b));
  EXPECT_LT(text.find("busy"), text.find("COMPLETED"));
  EXPECT_NE(text.find("ISOLATE"), std::string::npos);
  auto lock = ack(11, msg::AckStage::kCompleted, 40);
  lock.requested_mode = msg::Mode::kLocked;
  EXPECT_NE(format_history({lock}).find(" LOCK "), std::string::npos);  // the command, not the mode
  EXPECT_EQ(format_history({}), "no commands\n");
}

TEST(StatusView, ScreenAndJsonCarryModeComponentsCoilsAndAcks) {
  ConsoleState s;
  msg::ModeState m;
  m.epoch = 3;
  m.seq = 1;
  m.mode = msg::Mode::kLevitate;
  m.coil_health_mask = 0xFE;
  m.commands_received = 9;
  m.commands_rejected = 4;
  m.commands_rate_limited = 2;
  s.on_mode_state(m);
  s.on_health(health("control", msg::ComponentState::kDegraded), 1 * kSecond);
  s.on_ack(ack(4, msg::AckStage::kRejected, 1, "busy"));
  const auto text = format_status(s, 3 * kSecond);
  EXPECT_NE(text.find("mode         LEVITATE  (epoch 3 seq 1"), std::string::npos) << text;
  EXPECT_NE(text.find("9 received: 0 accepted, 4 rejected (2 over the rate, 0 stale), 0 duplicates"), std::string::npos)
      << text;
  EXPECT_NE(text.find("1:FAIL 2:ok"), std::string::npos) << text;
  EXPECT_NE(text.find("DEGRADED"), std::string::npos) << text;
  EXPECT_NE(text.find("2.0 s"), std::string::npos) << text;  // heard 2 s before now
  const auto j = status_json(s, 3 * kSecond);
  EXPECT_EQ(j["mode"]["mode"], "LEVITATE");
  EXPECT_EQ(j["mode"]["coil_healthy"][0], false);
  EXPECT_EQ(j["components"][0]["name"], "control");
  EXPECT_DOUBLE_EQ(j["components"][0]["heard_s_ago"].get<double>(), 2.0);
  EXPECT_EQ(j["acks"][0]["reason"], "busy");
  EXPECT_EQ(j["mode"]["commands"]["rate_limited"], 2);
}

// The console applies ModeState as every flight component does
// (runtime::ModeStateSequence): a repeat, an older sample or a stranger's
// epoch-0 sample does not replace the mode it shows.
TEST(ConsoleState, AppliesModeStateOnlyInSequence) {
  ConsoleState s;
  msg::ModeState isolate;
  isolate.epoch = 5;
  isolate.seq = 7;
  isolate.mode = msg::Mode::kIsolate;
  s.on_mode_state(isolate);
  msg::ModeState forged = isolate;
  forged.epoch = 0;
  forged.seq = 100;
  forged.mode = msg::Mode::kLevitate;
  s.on_mode_state(forged);
  msg::ModeState older = isolate;
  older.seq = 6;
  older.mode = msg::Mode::kLocked;
  s.on_mode_state(older);
  ASSERT_TRUE(s.mode_state());
  EXPECT_EQ(s.mode_state()->mode, msg::Mode::kIsolate);
  EXPECT_EQ(s.mode_states_refused(), 2u);
}

// A flood of commands does not grow the console's memory: it keeps the last
// stage of the newest kCommandsKept commands.
TEST(ConsoleState, KeepsABoundedNumberOfCommands) {
  ConsoleState s;
  const std::size_t n = ConsoleState::kCommandsKept + 100;
  for (std::uint64_t id = 1; id <= n; ++id) s.on_ack(ack(id, msg::AckStage::kRejected, id, "junk"));
  const auto acks = s.acks();
  ASSERT_EQ(acks.size(), ConsoleState::kCommandsKept);
  EXPECT_EQ(acks.front().command_id, 101u);  // the oldest 100 went first
  EXPECT_EQ(acks.back().command_id, n);
}

TEST(StatusView, ShowsEachProcessCpuAndTheLoopsLastSecond) {
  ConsoleState s;
  auto control = health("control", msg::ComponentState::kNominal);
  control.process_cpu_percent = 12.5;
  control.loop.cycles = 8000;
  control.loop.deadline_misses = 3;
  control.loop.last_second_cycles = 2000;
  control.loop.last_second_misses = 1;
  control.loop.last_second_p50_us = 41.0;
  control.loop.last_second_p99_us = 88.0;
  control.loop.last_second_p999_us = 140.0;
  control.loop.last_second_max_us = 520.0;
  control.loop.loop_thread_cpu_percent = 4.2;
  s.on_health(control, kSecond);
  auto calibration = health("calibration", msg::ComponentState::kNominal);
  calibration.process_cpu_percent = -1.0;  // not measured yet
  s.on_health(calibration, kSecond);
  const auto text = format_status(s, kSecond);
  EXPECT_NE(text.find("12.5 %"), std::string::npos) << text;
  EXPECT_NE(text.find("8000 cyc, 3 miss; last s: 2000 cyc, 1 miss, p50 41.0 p99 88.0 p99.9 140.0 max 520.0 us, "
                      "loop thread 4.2 % CPU"),
            std::string::npos)
      << text;
  const auto j = status_json(s, kSecond);
  const auto& c = j["components"][1];  // components are listed by name
  ASSERT_EQ(c["name"], "control");
  EXPECT_DOUBLE_EQ(c["process_cpu_percent"].get<double>(), 12.5);
  EXPECT_EQ(c["loop"]["last_second"]["deadline_misses"], 1);
  EXPECT_DOUBLE_EQ(c["loop"]["last_second"]["latency_p999_us"].get<double>(), 140.0);
  EXPECT_DOUBLE_EQ(j["components"][0]["process_cpu_percent"].get<double>(), -1.0);
}

TEST(StatusView, ShowsEachProcessSurvivedFailures) {
  ConsoleState s;
  auto control = health("control", msg::ComponentState::kNominal);
  control.loop_exceptions = 3;
  control.callback_exceptions = 7;
  control.samples_rejected = 11;
  s.on_health(control, kSecond);
  const auto text = format_status(s, kSecond);
  EXPECT_NE(text.find("loop/cb/rej"), std::string::npos) << text;
  EXPECT_NE(text.find(" 3/7/11 "), std::string::npos) << text;
  const auto j = status_json(s, kSecond);
  EXPECT_EQ(j["components"][0]["loop_exceptions"], 3);
  EXPECT_EQ(j["components"][0]["callback_exceptions"], 7);
  EXPECT_EQ(j["components"][0]["samples_rejected"], 11);
}

TEST(StatusView, WithoutModeStateTheScreenSaysSo) {
  EXPECT_NE(format_status(ConsoleState{}, 0).find("no ModeState heard"), std::string::npos);
  EXPECT_TRUE(status_json(ConsoleState{}, 0)["mode"].is_null());
}

TEST(WatchView, FlaggedRowsCarryTheirMarker) {
  ConsoleState s;
  msg::PlatformTelemetry t;
  t.mode = msg::Mode::kIsolate;
  t.pose[0] = 1.5e-3;
  t.current[3] = 2.0;  // at the shipped 2 A limit
  t.coil_health_mask = 0xFF;
  s.on_telemetry(t, 10 * kSecond);
  const TelemetryLimits limits(limits_for(core::PlatformConfig{}));
  const auto frame = format_watch_frame(s, limits, 10 * kSecond);
  EXPECT_NE(frame.find("x          +1500.0 um          +0.0 um/s    << WARN\n"), std::string::npos) << frame;
  EXPECT_NE(frame.find("4        +2.000 A  << ALARM\n"), std::string::npos) << frame;
  EXPECT_NE(frame.find("y             +0.0 um          +0.0 um/s\n"), std::string::npos) << frame;
  EXPECT_NE(frame.find("mode ISOLATE"), std::string::npos);
  EXPECT_EQ(frame.find("\x1b"), std::string::npos);  // escape codes are the caller's
  const auto later = format_watch_frame(s, limits, 11 * kSecond);
  EXPECT_NE(later.find("stale"), std::string::npos) << later;
}

TEST(WatchView, WithoutTelemetryTheFrameSaysSo) {
  const TelemetryLimits limits(limits_for(core::PlatformConfig{}));
  EXPECT_NE(format_watch_frame(ConsoleState{}, limits, 0).find("no telemetry heard"), std::string::npos);
}

}  // namespace
}  // namespace mvip::ground
