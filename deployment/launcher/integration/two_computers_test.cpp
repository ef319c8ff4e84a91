// The two-computer descriptor on a network the test builds itself (network
// namespaces, one veth cable per computer into a bridge): computer A runs
// the flight loop and the plant, B health and calibration, the ground
// station the console. The loop isolates under B's supervision; cutting the
// ground's cable keeps it isolating while the ground's console flags the
// telemetry stale, and fresh again when the cable is back; cutting B's cable
// (A loses its mode manager) locks both sides: health on B orders
// EMERGENCY_LOCKED (its Event and ModeState, read after replugging: a new
// participant cannot bind to a cable-less interface), control on A stops
// flying unsupervised (SupervisorWatch).
#include <gtest/gtest.h>

#include <regex>
#include <thread>

#include "flight_system.hpp"
#include "launch_harness.hpp"
#include "netns_lab.hpp"

namespace mvip::deployment::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

constexpr int kDomain = 55;

std::string descriptor_text(const NetnsLab& lab) {
  auto computer = [&](const std::string& n) {
    return "  - {name: " + n + ", interface: " + NetnsLab::kInterface + ", address: " + lab.address(n) + "}\n";
  };
  return "name: two-computers-netns\n"
         "computers:\n" + computer("obc-a") + computer("obc-b") + computer("ground") +
         "partitions:\n"
         "  - {name: loop, computer: obc-a, domain: " + std::to_string(kDomain) + "}\n"
         "  - {name: io, computer: obc-a, domain: " + std::to_string(kDomain) + "}\n"
         "  - {name: fdir, computer: obc-b, domain: " + std::to_string(kDomain) + "}\n"
         "processes:\n"
         "  - {name: flight-loop, partition: loop, components: [{component: allocation}, {component: control},"
         " {component: sensing}]}\n"
         "  - {name: plant, partition: io, components: [{component: plant, parameters: {pacing: lockstep}}]}\n"
         "  - {name: health, partition: fdir, components: [{component: health, parameters: {loop-silence-ms: 3000}}]}\n"
         "  - {name: calibration, partition: fdir, component: calibration}\n";
}

// The ground station's console, inside its namespace, on the profile the
// launcher writes for the ground computer (mvip-launch --dds-config-only).
struct GroundStation {
  GroundStation(const NetnsLab& lab, const TempDir& dir, const std::string& descriptor) : lab(lab) {
    const auto written = run_tool({build_executable("mvip-launch"), descriptor, "--computer", "ground",
                                   "--dds-config-only", "--run-dir", dir.path() + "/ground"}, 10s);
    if (written.exit != 0) throw std::runtime_error("mvip-launch --dds-config-only: " + written.output);
    env = {{"MVIP_FASTDDS_PROFILE", dir.path() + "/ground/ground-fastdds.xml"}};
  }
  ToolResult run(std::vector<std::string> args, std::chrono::milliseconds bound = 30s) const {
    args.insert(args.begin(), build_executable("mvip-ground"));
    args.insert(args.end(), {"--domain", std::to_string(kDomain)});
    return run_tool(args, bound, env, lab.exec_prefix("ground"));
  }
  json status() const {
    const auto r = run({"status", "--json", "--listen", "1.5"});
    const auto at = r.output.find('{');
    return at == std::string::npos ? json() : json::parse(r.output.substr(at), nullptr, false);
  }
  const NetnsLab& lab;
  Env env;
};

std::string mode_of(const json& status) {
  return status.is_object() && status["mode"].is_object() ? status["mode"]["mode"].get<std::string>() : "none";
}

json component(const json& status, const std::string& name) {
  if (status.is_object()) {
    for (const auto& c : status["components"]) {
      if (c["name"] == name) return c;
    }
  }
  return json();
}

// (telemetry seq, stale?) of every frame `mvip-ground watch` drew so far.
std::vector<std::pair<long long, bool>> watch_frames(const std::string& output) {
  static const std::regex line(R"(telemetry seq (\d+)\s+heard [0-9.]+ s ago(  << ALARM)?)");
  std::vector<std::pair<long long, bool>> out;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line); it != std::sregex_iterator(); ++it) {
    out.emplace_back(std::stoll((*it)[1]), (*it)[2].matched);
  }
  return out;
}

TEST(TwoComputers, LoopClosesAcrossComputersAndEachLinkCutEndsSafely) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = std::make_unique<NetnsLab>(std::vector<std::string>{"obc-a", "obc-b", "ground"});
  } catch (const NamespacesUnavailable& e) {
    GTEST_SKIP() << "network namespaces not permitted here: " << e.what();
  }
  TempDir dir("two-computers");
  const std::string descriptor = dir.write("two-computers.yaml", descriptor_text(*lab));
  // One security folder for every computer: made once, as an operator would
  // with mvip-pki init, and handed to each launcher.
  secure_test_run(dir.path() + "/security", descriptor, std::nullopt);
  auto launch_on = [&](const std::string& computer) {
    return std::make_unique<Launch>(LaunchSpec{descriptor, dir.path() + "/" + computer,
                                               {"--computer", computer, "--run-for", "140", "--security-dir",
                                                dir.path() + "/security"},
                                               lab->exec_prefix(computer), {}});
  };
  auto b = launch_on("obc-b");
  auto a = launch_on("obc-a");
  auto logs = [&] { return "---- obc-a\n" + a->output() + "\n---- obc-b\n" + b->output(); };
  GroundStation ground(*lab, dir, descriptor);

  ASSERT_TRUE(eventually([&] { return mode_of(ground.status()) == "LOCKED"; }, 40s)) << logs();
  ASSERT_EQ(ground.run({"mode", "levitate"}, 60s).exit, 0) << logs();
  ASSERT_EQ(ground.run({"mode", "isolate"}, 60s).exit, 0) << logs();  // first time: settle has hysteresis

  // Cut the ground's cable for 3 s while its console watches.
  const std::string watch_log = dir.path() + "/watch.log";
  auto watch = lab->exec_prefix("ground");
  for (std::string arg : {build_executable("mvip-ground"), std::string("watch"), std::string("--duration"),
                          std::string("60"), std::string("--domain"), std::to_string(kDomain)}) watch.push_back(arg);
  runtime::ChildProcess console(runtime::ChildSpec{watch, ground.env, watch_log});
  auto frames = [&] { return watch_frames(integration::read_text(watch_log)); };
  auto fresh_after = [&](long long seq) {
    for (const auto& [s, stale] : frames()) {
      if (!stale && s > seq) return true;
    }
    return false;
  };
  ASSERT_TRUE(eventually([&] { return fresh_after(0); }, 20s)) << "the ground hears no telemetry\n" << logs();
  lab->set_cable("ground", false);
  const auto cut_at = std::chrono::steady_clock::now();
  long long stale_seq = -1;
  ASSERT_TRUE(eventually([&] {
    for (const auto& [s, stale] : frames()) {
      if (stale) stale_seq = s;
    }
    return stale_seq >= 0;
  }, 5s)) << "the ground console never flagged its telemetry stale with the cable cut";
  const double noticed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut_at).count();
  std::this_thread::sleep_until(cut_at + 3s);
  lab->set_cable("ground", true);
  const auto plugged_at = std::chrono::steady_clock::now();
  ASSERT_TRUE(eventually([&] { return fresh_after(stale_seq); }, 20s)) << "telemetry did not come back\n" << logs();
  const double back_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - plugged_at).count();
  console.stop();
  // A fresh console may need a discovery round to hear everyone: ask again, bounded.
  json after_ground_cut;
  eventually([&] {
    after_ground_cut = ground.status();
    return mode_of(after_ground_cut) != "none" && component(after_ground_cut, "control").is_object();
  }, 20s);
  std::printf("  ground cable cut 3 s: stale flagged after %.2f s (last seq %lld), fresh again %.2f s after replug\n",
              noticed_s, stale_seq, back_s);
  EXPECT_EQ(mode_of(after_ground_cut), "ISOLATE") << "the onboard loop stopped isolating\n" << logs();
  EXPECT_EQ(component(after_ground_cut, "control")["mode"], "ISOLATE") << after_ground_cut.dump(2);

  // Cut B's cable: A loses its mode manager, B loses the flight loop.
  lab->set_cable("obc-b", false);
  const auto b_cut_at = std::chrono::steady_clock::now();
  json control;
  ASSERT_TRUE(eventually([&] {
    control = component(ground.status(), "control");
    return control.is_object() && control["mode"] == "EMERGENCY_LOCKED";
  }, 20s)) << "control on A flies on without its mode manager\n" << control.dump(2) << logs();
  const double a_locked_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - b_cut_at).count();
  EXPECT_EQ(control["state"], "DEGRADED");
  EXPECT_NE(control.value("detail", "").find("supervisor silent"), std::string::npos) << control.dump(2);
  std::this_thread::sleep_for(2s);  // health on B: liveliness lease 0.5 s, heartbeat timeout 3 s
  lab->set_cable("obc-b", true);
  json back;
  ASSERT_TRUE(eventually([&] {
    back = ground.status();
    const auto control_back = component(back, "control");
    return mode_of(back) == "EMERGENCY_LOCKED" && control_back.is_object() && control_back["state"] != "DEGRADED";
  }, 30s)) << "after replugging B the bus does not say EMERGENCY_LOCKED\n" << back.dump(2) << logs();
  // Health's own record of what it did while cut off: its Event (transient local) and ModeState.
  ToolResult events;
  eventually([&] {
    events = ground.run({"watch", "--once"});
    return events.output.find("emergency lock: ") != std::string::npos;
  }, 20s);  // transient local: a fresh console gets it once it has matched health's writer
  const auto lock_at = events.output.find("emergency lock: ");
  EXPECT_NE(lock_at, std::string::npos) << "no emergency lock event from health\n" << events.output;
  std::printf("  B's cable cut: control on A EMERGENCY_LOCKED (seen from ground) %.1f s after the cut; after replug"
              " ModeState %s, control %s; health: %s\n", a_locked_s, mode_of(back).c_str(),
              component(back, "control").value("state", "-").c_str(),
              lock_at == std::string::npos ? "-" : events.output.substr(lock_at, events.output.find('\n', lock_at) - lock_at).c_str());
  EXPECT_TRUE(a->process().running() && b->process().running()) << logs();
}

}  // namespace
}  // namespace mvip::deployment::testing
