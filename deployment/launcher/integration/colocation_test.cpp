// Co-location changes where the flight loop runs, not what it does: the same
// lock-step flight system launched once as one process per component and
// once with allocation, control and sensing in one mvip-host, commanded
// LEVITATE then ISOLATE from mvip-ground, holds the floater at the same place
// with the same noise (figures printed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "launch_harness.hpp"
#include "platform_probe.hpp"

namespace mvip::deployment::testing {
namespace {

using namespace std::chrono_literals;

constexpr std::size_t kFrames = 4000;  // 2 s of the platform's time at 2 kHz

std::string descriptor(bool colocated) {
  std::string text =
      "name: loop-" + std::string(colocated ? "colocated" : "split") + "\n"
      "computers: [{name: sim, loopback: true}]\n"
      "partitions: [{name: flight, computer: sim}]\n"
      "processes:\n"
      "  - {name: health, partition: flight, components: [{component: health, parameters: {loop-silence-ms: 3000}}]}\n";
  text += colocated ? "  - {name: flight-loop, partition: flight, components: [{component: allocation},"
                      " {component: control}, {component: sensing}]}\n"
                    : "  - {name: allocation, partition: flight, component: allocation}\n"
                      "  - {name: control, partition: flight, component: control}\n"
                      "  - {name: sensing, partition: flight, component: sensing}\n";
  return text + "  - {name: calibration, partition: flight, component: calibration}\n"
                "  - {name: plant, partition: flight, components: [{component: plant, parameters: {pacing: lockstep}}]}\n";
}

struct LoopRun {
  std::string failure;  // empty: reached ISOLATE and collected kFrames estimates
  std::vector<msg::StateEstimate> estimates;
};

bool ground_mode(int domain, const std::string& mode) {
  const auto r = run_tool({build_executable("mvip-ground"), "mode", mode, "--domain", std::to_string(domain)}, 90s);
  std::printf("    mvip-ground mode %s: exit %d\n", mode.c_str(), r.exit.value_or(-1));
  return r.exit == 0;
}

LoopRun run_loop(bool colocated, int domain) {
  TempDir dir(colocated ? "loop-colocated" : "loop-split");
  const std::string yaml = dir.write("loop.yaml", descriptor(colocated));
  secure_test_run(dir.path() + "/security", yaml, static_cast<std::uint32_t>(domain));
  Launch launch({yaml, dir.path() + "/run",
                 {"--domain", std::to_string(domain), "--run-for", "120", "--security-dir", dir.path() + "/security"},
                 {}, {}});
  integration::PlatformProbe probe("fast", static_cast<std::uint32_t>(domain));
  LoopRun run;
  auto fail = [&](const std::string& why) {
    run.failure = why + "\n" + launch.output();
    return run;
  };
  if (!probe.wait_for_mode(msg::Mode::kLocked, 30s)) return fail("no LOCKED ModeState within 30 s");
  if (probe.collect_estimates(100, 30s).size() < 100) return fail("the loop does not run");
  if (!probe.wait_for_health("health", integration::kHealthLoopNotHeard, 30s)) return fail("health does not hear the loop");
  if (!ground_mode(domain, "levitate")) return fail("LEVITATE did not complete");
  if (!ground_mode(domain, "isolate")) return fail("ISOLATE did not complete");  // first time: settle has hysteresis
  probe.collect_estimates(2000, 60s);  // 1 s for the switch to ISOLATE to settle
  run.estimates = probe.collect_estimates(kFrames, 60s);
  if (run.estimates.size() < kFrames) return fail("only " + std::to_string(run.estimates.size()) + " estimates");
  return run;
}

core::Vec6 mean_pose(const std::vector<msg::StateEstimate>& estimates) {
  core::Vec6 mean = core::Vec6::Zero();
  for (const auto& e : estimates) mean += e.pose;
  return mean / static_cast<double>(estimates.size());
}

void print(const char* name, const core::Vec6& mean, const integration::AxisNoise& n) {
  std::printf("  [%s] mean x %.3f y %.3f z %.3f um; rms x %.4f y %.4f z %.4f um, rx %.4f ry %.4f rz %.4f urad\n", name,
              mean[0] * 1e6, mean[1] * 1e6, mean[2] * 1e6, n.rms[0] * 1e6, n.rms[1] * 1e6, n.rms[2] * 1e6,
              n.rms[3] * 1e6, n.rms[4] * 1e6, n.rms[5] * 1e6);
}

TEST(Colocation, SplitAndColocatedLoopsIsolateAlike) {
  const LoopRun split = run_loop(false, 53);
  ASSERT_EQ(split.failure, "") << "split";
  const LoopRun colocated = run_loop(true, 54);
  ASSERT_EQ(colocated.failure, "") << "co-located";
  const auto split_noise = integration::pose_noise(split.estimates);
  const auto coloc_noise = integration::pose_noise(colocated.estimates);
  const core::Vec6 split_mean = mean_pose(split.estimates);
  const core::Vec6 coloc_mean = mean_pose(colocated.estimates);
  print("split", split_mean, split_noise);
  print("co-located", coloc_mean, coloc_noise);
  for (const auto* run : {&split, &colocated}) {
    EXPECT_LT(integration::max_abs_pose_translation(run->estimates), 50e-6);  // the ClosedLoop test's bounds
    for (int i = 0; i < 3; ++i) EXPECT_LT(integration::pose_noise(run->estimates).rms[i], 5e-6) << "axis " << i;
  }
  for (int i = 0; i < 6; ++i) {
    // A factor of 3, plus 0.2 um (urad): 2 s of a floater held to a fraction of a
    // micron wander that much from run to run in either deployment.
    const double lo = std::min(split_noise.rms[i], coloc_noise.rms[i]);
    const double hi = std::max(split_noise.rms[i], coloc_noise.rms[i]);
    EXPECT_LE(hi, 3.0 * lo + 0.2e-6) << "axis " << i << ": noise differs by more than a factor of 3";
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(split_mean[i], coloc_mean[i], 3e-6) << "axis " << i << ": mean pose";
}

}  // namespace
}  // namespace mvip::deployment::testing
