// Fault injection from the command line: `--fault coil-open:3@2.5` and friends.
// A spec names the part, its parameters and the simulated time at which the
// fault appears; the PlantSimulator applies it at the first loop period that
// starts at or after that time. Grammar (coils 1..8, PSD channels 1..6 in eq. 8
// order p1y p2y p3y p1z p2z p3z, "@<t>" optional, default 0):
//   coil-open:<coil>[@<t s>]
//   coil-stuck:<coil>:<current A>[@<t s>]
//   psd-frozen:<channel>[@<t s>]
//   psd-noise:<channel>:<sigma m>[@<t s>]
#pragma once

#include <string>
#include <string_view>

#include "mvip/core/plant_model.hpp"
#include "mvip/core/sensor_model.hpp"

namespace mvip::plant {

struct ScheduledFault {
  enum class Target { kCoil, kSensor };
  double at_s = 0.0;
  Target target = Target::kCoil;
  int index = 0;  // 0-based coil (0..7) or SensorModel channel (0..5 for PSDs)
  core::CoilFault coil{};
  core::SensorChannelFault sensor{};
  std::string spec;  // as given, for events and logs
};

// Throws std::invalid_argument with a message that quotes the spec and names
// the bad field (kind, coil, channel, current, sigma or time).
ScheduledFault parse_fault_spec(std::string_view spec);

}  // namespace mvip::plant
