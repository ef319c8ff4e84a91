#include "system_run.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "flight_system.hpp"
#include "mvip/ground/command_client.hpp"
#include "platform_probe.hpp"
#include "run_collector.hpp"

namespace mvip::verification {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
constexpr double kRateHz = 2000.0;

struct Session {
  Session(const RunPlan& plan, const RunEnvironment& env)
      : system(spec_of(plan, env)),
        probe(env.tap_dds, env.domain),
        client(probe.participant(), "mvip-verify"),
        collector(probe.participant(), static_cast<std::size_t>((plan.end_s + 5.0) * kRateHz)) {}

  static integration::FlightSystemSpec spec_of(const RunPlan& plan, const RunEnvironment& env) {
    integration::FlightSystemSpec s;
    s.domain = env.domain;
    s.default_stack = env.dds;
    s.pacing = plan.pacing;
    s.plant_args = plan.plant_args;
    // The bring-up is commanded on the wall clock: a platform clock running
    // faster than real time could pass the excitation's onset before ISOLATE
    // (it did: "ISOLATE reached at 11.95 s, after the planned 10 s", 2 of 3
    // runs on an idle machine). Capped, platform time never leads wall time.
    if (plan.pacing == "lockstep") s.plant_args.insert(s.plant_args.begin(), {"--lockstep-max-speed", "1"});
    s.args["control"] = plan.control_args;
    s.run_for_s = plan.end_s * 3.0 + 120.0;  // a bound, not a schedule: the runner stops them
    return s;
  }

  double platform_s() { return static_cast<double>(collector.last_frame()) / kRateHz; }

  // The final stage; "COMPLETED" on success.
  std::string command(msg::Mode mode, double goal_timeout_s, std::chrono::milliseconds wait) {
    const auto out = client.command_mode(mode, goal_timeout_s, wait);
    if (out.timed_out) return "no final ack";
    std::string stage = msg::to_string(out.final_stage);
    return out.reason.empty() ? stage : stage + ": " + out.reason;
  }

  integration::FlightSystem system;
  integration::PlatformProbe probe;
  ground::CommandClient client;
  RunCollector collector;
};

bool completed(const std::string& stage) { return stage == msg::to_string(msg::AckStage::kCompleted); }

std::string bring_up(Session& s, const RunPlan& plan, RunOutcome& out) {
  if (!s.probe.wait_for_mode(msg::Mode::kLocked, 30s)) return "no LOCKED ModeState within 30 s";
  if (s.probe.collect_estimates(100, 30s).size() < 100) return "no state estimates within 30 s";
  if (!s.probe.wait_for_health("health", integration::kHealthLoopNotHeard, 30s)) return "health did not hear the loop within 30 s";
  if (auto st = s.command(msg::Mode::kLevitate, 0.0, 60s); !completed(st)) return "LEVITATE: " + st;
  if (plan.calibrate) {
    out.calibration = s.command(msg::Mode::kCalibrate, plan.calibrate_timeout_s,
                                std::chrono::milliseconds(static_cast<int>(plan.calibrate_timeout_s * 2000 + 60000)));
    // CALIBRATE completes once the floater is back at the centre and settled
    // (docs/operations.md): the ISOLATE below is accepted first time.
    if (!s.probe.wait_for_mode(msg::Mode::kLevitate, 30s)) return "not back in LEVITATE after CALIBRATE";
  }
  if (auto st = s.command(msg::Mode::kIsolate, 0.0, 60s); !completed(st)) return "ISOLATE: " + st;
  out.isolate_at_s = s.platform_s();
  if (out.isolate_at_s >= plan.isolate_by_s) {
    return "ISOLATE reached at " + std::to_string(out.isolate_at_s) + " s, after the planned " +
           std::to_string(plan.isolate_by_s) + " s";
  }
  return {};
}

// Until the platform's clock passes end_s; bounded by wall time (both pacings
// run at most at real time; three times the run is a stall).
std::string run_to_end(Session& s, const RunPlan& plan) {
  const auto bound = Clock::now() + std::chrono::seconds(static_cast<int>(plan.end_s * 3.0 + 60.0));
  while (s.platform_s() < plan.end_s) {
    if (Clock::now() > bound) return "the platform clock stalled at " + std::to_string(s.platform_s()) + " s";
    if (const auto down = s.system.not_running(); !down.empty()) return "stopped: " + down;
    std::this_thread::sleep_for(100ms);
  }
  return {};
}

}  // namespace

RunOutcome execute(const RunPlan& plan, const RunEnvironment& env) {
  const auto started = Clock::now();
  RunOutcome out;
  try {
    Session s(plan, env);
    out.failure = bring_up(s, plan, out);
    if (out.failure.empty()) out.failure = run_to_end(s, plan);
    if (out.failure.empty() && s.probe.mode_state() && s.probe.mode_state()->mode != msg::Mode::kIsolate) {
      out.failure = std::string("left ISOLATE: mode ") + msg::to_string(s.probe.mode_state()->mode);
    }
    out.record = s.collector.record();
    out.counts = s.collector.counts();
    if (!out.ok()) out.logs = s.system.logs(1500);
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  out.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  return out;
}

}  // namespace mvip::verification
