// One campaign run as the analysis sees it: the 2 kHz record of what the
// flight system estimated and commanded, one entry per sensor frame. DDS-free,
// so every metric can be tested on synthetic records with known answers.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace mvip::verification {

// One entry per sensor frame in frame order (gaps allowed).
struct FrameRecord {
  std::uint64_t frame = 0;                 // sensor_seq; platform time = frame / rate_hz
  std::array<double, 6> pose{};            // StateEstimate.pose (m, rad)
  std::array<double, 3> floater_accel{};   // StateEstimate.floater_accel (m/s^2)
  std::array<double, 3> stator_accel{};    // StateEstimate.stator_accel
  std::array<double, 6> wrench{};          // WrenchCommand.wrench answering this frame (0 if none)
  std::array<double, 8> current{};         // CoilCurrents.current answering this frame (0 if none)
  std::uint8_t mode = 0;                   // msg::Mode value of the WrenchCommand
};

struct RunRecord {
  double rate_hz = 2000.0;
  std::vector<FrameRecord> frames;

  // Platform time of a frame (s).
  double time_of(const FrameRecord& f) const { return static_cast<double>(f.frame) / rate_hz; }
  // The frames whose platform time is in [t0, t1). Throws std::invalid_argument
  // if t1 <= t0 or either is not finite.
  RunRecord window(double t0_s, double t1_s) const;
};

}  // namespace mvip::verification
