#include "mvip/plant/plant_options.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mvip::plant {
namespace {

// CLI11 validator from a parser that throws std::invalid_argument.
template <class Parse>
CLI::Validator checked_by(Parse parse, const std::string& name) {
  return CLI::Validator(
      [parse](std::string& value) -> std::string {
        try {
          parse(value);
          return {};
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
      },
      name);
}

std::uint64_t to_ns(double ms, const char* option) {
  if (!std::isfinite(ms) || ms <= 0) throw std::invalid_argument(std::string(option) + " must be > 0");
  return static_cast<std::uint64_t>(std::llround(ms * 1e6));
}

}  // namespace

void PlantOptions::add_to(CLI::App& app) {
  app.add_option("--pacing", pacing, "realtime (2 kHz on CLOCK_MONOTONIC) or lockstep (wait for each frame's currents)")
      ->capture_default_str()->check(CLI::IsMember({"realtime", "lockstep"}));
  app.add_option("--duration", duration_s, "stop by itself after this many simulated seconds (0: until a signal)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--excitation", excitation, "stator motion, e.g. sine:x:0.98:3, worst-case:y, sweep:z:0.1:0.1:100:60")
      ->capture_default_str()->check(checked_by([](const std::string& s) { core::make_excitation(s); }, "EXCITATION"));
  app.add_option("--gravity", gravity, "on (ground test) or off (orbit); default: the platform file")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--fault", faults, "coil-open:<1-8>@<t>, coil-stuck:<1-8>:<A>@<t>, psd-frozen:<1-6>@<t>, psd-noise:<1-6>:<m>@<t>")
      ->check(checked_by([](const std::string& s) { parse_fault_spec(s); }, "FAULT"));
  app.add_option("--watchdog-ms", watchdog_ms, "coil driver watchdog: no currents this long while levitated trips it")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "sensor noise seed")->capture_default_str();
  app.add_option("--lockstep-resend-ms", resend_ms, "lock-step: resend an unanswered frame after")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--lockstep-give-up-ms", give_up_ms, "lock-step: stop with an error when a frame is unanswered for")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--lockstep-first-answer-s", first_answer_s, "lock-step: bound for the first frame (peers starting)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--lockstep-max-speed", max_speed,
                 "lock-step: the platform's clock runs at most this many times real time (0: as fast as answered)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
}

PlantSimulatorConfig PlantOptions::simulator_config() const {
  PlantSimulatorConfig c;
  c.watchdog_timeout_s = watchdog_ms * 1e-3;
  c.excitation = excitation;
  if (gravity == "on") c.gravity = true;
  else if (gravity == "off") c.gravity = false;
  else if (!gravity.empty()) throw std::invalid_argument("--gravity must be 'on' or 'off', got '" + gravity + "'");
  c.seed = seed;
  for (const auto& f : faults) c.faults.push_back(parse_fault_spec(f));
  return c;
}

LockstepConfig PlantOptions::lockstep_config(std::uint64_t period_ns) const {
  LockstepConfig c{to_ns(resend_ms, "--lockstep-resend-ms"), to_ns(give_up_ms, "--lockstep-give-up-ms"),
                   to_ns(first_answer_s * 1e3, "--lockstep-first-answer-s")};
  if (!std::isfinite(max_speed) || max_speed < 0)
    throw std::invalid_argument("--lockstep-max-speed must be 0 (no cap) or a positive factor");
  if (max_speed == 0) return c;
  if (pacing != "lockstep") throw std::invalid_argument("--lockstep-max-speed needs --pacing lockstep");
  const double interval = std::round(static_cast<double>(period_ns) / max_speed);
  c.min_frame_interval_ns = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(interval));
  return c;
}

}  // namespace mvip::plant
