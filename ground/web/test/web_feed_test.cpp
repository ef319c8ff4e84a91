// The web console's DDS-free logic: point history (window, thinning), the
// dictionary (every numeric field, units, the console's limits), points of a
// sample, the panel, and the command panel's parsing of bad input.
#include <gtest/gtest.h>

#include "mvip/ground/web/web_feed.hpp"
#include "web_commands.hpp"

namespace mvip::ground::web {
namespace {

using nlohmann::json;

TEST(PointHistory, KeepsTheWindowBeforeTheNewestPointAndThinsToTheRequestedSize) {
  PointHistory h(1000.0);
  for (int i = 0; i <= 3000; ++i) h.add("k", {static_cast<double>(i), static_cast<double>(i)});
  EXPECT_EQ(h.size("k"), 1001u);  // 2000 .. 3000
  const auto all = h.query("k", 0, 5000, 5000);
  ASSERT_EQ(all.size(), 1001u);
  EXPECT_EQ(all.front().t_ms, 2000.0);
  const auto thinned = h.query("k", 2500, 2999, 100);
  ASSERT_LE(thinned.size(), 100u);
  EXPECT_GE(thinned.size(), 90u);
  EXPECT_EQ(thinned.front().t_ms, 2500.0);
  EXPECT_LE(thinned.back().t_ms, 2999.0);
  EXPECT_TRUE(h.query("unknown", 0, 1e9, 10).empty());
  EXPECT_TRUE(h.query("k", 0, 1e9, 0).empty());
}

TEST(PointHistory, APointOlderThanTheNewestIsDroppedNotInsertedOutOfOrder) {
  PointHistory h(1e6);
  h.add("k", {10, 1});
  h.add("k", {5, 2});
  ASSERT_EQ(h.size("k"), 1u);
  EXPECT_EQ(h.query("k", 0, 100, 10).front().value, 1.0);
}

TEST(WebFeed, TheDictionaryHasEveryNumericTelemetryFieldWithUnitsAndTheConsoleLimits) {
  WebFeed feed(TelemetryLimitsConfig{}, 60);
  std::map<std::string, json> by_key;
  for (const auto& m : feed.dictionary()["measurements"]) by_key[m["key"]] = m;
  for (const auto& [key, value] : numeric_fields(msg::PlatformTelemetry{}, "telemetry")) EXPECT_TRUE(by_key.count(key)) << key;
  EXPECT_EQ(by_key.at("telemetry.pose[0]")["unit"], "m");
  EXPECT_EQ(by_key.at("telemetry.pose[4]")["unit"], "rad");
  EXPECT_EQ(by_key.at("telemetry.current[7]")["unit"], "A");
  EXPECT_EQ(by_key.at("telemetry.loop.last_second_p99_us")["unit"], "us");
  EXPECT_DOUBLE_EQ(by_key.at("telemetry.pose[0]")["limits"]["warn"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(by_key.at("telemetry.pose[0]")["limits"]["alarm"].get<double>(), 4e-3);
  EXPECT_DOUBLE_EQ(by_key.at("telemetry.current[3]")["limits"]["alarm"].get<double>(), 2.0);
  EXPECT_TRUE(by_key.count("health.control.loop.last_second_misses"));
  EXPECT_TRUE(by_key.count("health.calibration.process_cpu_percent"));
  EXPECT_TRUE(by_key.count("coil_currents.current[0]"));
  EXPECT_FALSE(by_key.count("health.control.detail"));  // text is not a point
}

TEST(WebFeed, ASampleBecomesPointsThatHistoryAnswers) {
  WebFeed feed(TelemetryLimitsConfig{}, 60);
  msg::PlatformTelemetry t;
  t.pose[0] = 1.5e-3;
  t.mode = msg::Mode::kIsolate;
  const auto points = feed.on_telemetry(t, 1000.0);
  bool seen = false;
  for (const auto& p : points) {
    if (p["id"] == "telemetry.pose[0]") seen = p["value"] == 1.5e-3 && p["timestamp"] == 1000.0;
    if (p["id"] == "telemetry.mode") EXPECT_EQ(p["value"], static_cast<double>(msg::Mode::kIsolate));
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(feed.history("telemetry.pose[0]", 0, 2000, 10).size(), 1u);
  EXPECT_TRUE(feed.knows("telemetry.pose[0]"));
  EXPECT_FALSE(feed.knows("telemetry.nonsense"));
}

TEST(WebFeed, HealthOfAComponentOutsideTheDictionaryGivesNoPoints) {
  WebFeed feed(TelemetryLimitsConfig{}, 60);
  msg::HealthStatus h;
  h.component_name = "intruder";
  EXPECT_TRUE(feed.on_health(h, 1).empty());
  h.component_name = "control";
  EXPECT_FALSE(feed.on_health(h, 1).empty());
}

TEST(WebFeed, CoilCurrentsAreDecimatedToOneInTen) {
  WebFeed feed(TelemetryLimitsConfig{}, 60);
  int with_points = 0;
  for (int i = 0; i < 100; ++i) with_points += feed.on_coil_currents(msg::CoilCurrents{}, i).empty() ? 0 : 1;
  EXPECT_EQ(with_points, 100 / kCoilCurrentsEvery);
}

TEST(WebFeed, ThePanelShowsModeStagesEventsAndTheLimitFlagsOfTheLatestTelemetry) {
  WebFeed feed(TelemetryLimitsConfig{}, 60);
  ConsoleState state;
  state.on_mode_state({1, 1, msg::Mode::kIsolate, 0xFE, 7, /*epoch*/ 1});  // a mode manager's: the console refuses epoch 0
  msg::CommandAck ack;
  ack.command_id = 7;
  ack.stage = msg::AckStage::kCompleted;
  ack.requested_mode = msg::Mode::kIsolate;
  state.on_ack(ack);
  state.on_event({1, 1, msg::Severity::kWarning, "health", 310, "loop missing deadlines"});
  msg::PlatformTelemetry t;
  t.pose[0] = 2e-3;  // past the 1 mm warning
  state.on_telemetry(t, 1'000'000'000);
  const auto p = feed.panel(state, 1'100'000'000);
  EXPECT_EQ(p["mode"], "ISOLATE");
  EXPECT_EQ(p["coil_health_mask"], 0xFE);
  ASSERT_EQ(p["acks"].size(), 1u);
  EXPECT_EQ(p["acks"][0]["stage"], "COMPLETED");
  EXPECT_EQ(p["acks"][0]["command_id"], "7");
  ASSERT_EQ(p["events"].size(), 1u);
  EXPECT_EQ(p["events"][0]["code"], 310);
  EXPECT_EQ(p["limits"]["worst"], "WARN");
  ASSERT_FALSE(p["limits"]["flags"].empty());
  EXPECT_EQ(p["limits"]["flags"][0]["quantity"], "x");
}

TEST(WebCommand, NamesAreParsedAndBadInputIsRefusedWithTheValidNames) {
  EXPECT_EQ(parse_web_command(R"({"command":"ISOLATE"})").mode, msg::Mode::kIsolate);
  EXPECT_EQ(parse_web_command(R"({"command":"lock"})").mode, msg::Mode::kLocked);
  EXPECT_EQ(parse_web_command(R"({"command":"ACK_FAULT"})").kind, msg::CommandKind::kAckFault);
  for (const char* bad : {"", "not json", "[]", R"({"mode":"ISOLATE"})", R"({"command":7})", R"({"command":"HOVER"})"}) {
    const auto c = parse_web_command(bad);
    EXPECT_FALSE(c.error.empty()) << bad;
    EXPECT_NE(c.error.find("ISOLATE"), std::string::npos) << bad << ": " << c.error;
  }
}

}  // namespace
}  // namespace mvip::ground::web
