// The plant's command-line options (docs/components/plant.md, "Options").
// Specs are validated while parsing, so a bad --fault or --excitation is a
// usage error (exit 2) with the parser's message, before anything starts.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "mvip/plant/pacer.hpp"
#include "mvip/plant/plant_simulator.hpp"

namespace mvip::plant {

struct PlantOptions {
  std::string pacing = "realtime";
  double duration_s = 0.0;  // simulated seconds; 0 = until stopped
  std::string excitation = "none";
  std::string gravity;      // "on" | "off" | "" (platform file decides)
  std::vector<std::string> faults;
  double watchdog_ms = 20.0;
  std::uint64_t seed = 1;
  double resend_ms = 50.0;
  double give_up_ms = 1000.0;
  double first_answer_s = 10.0;
  double max_speed = 0.0;  // lock-step: cap on the platform clock, times real time; 0 = none

  void add_to(CLI::App& app);
  // Throws std::invalid_argument (naming the option) on a bad value.
  PlantSimulatorConfig simulator_config() const;
  LockstepConfig lockstep_config(std::uint64_t period_ns) const;
};

}  // namespace mvip::plant
