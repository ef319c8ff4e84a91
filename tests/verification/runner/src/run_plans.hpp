// The campaign's runs and their schedules in platform time. One run serves
// several scenarios (a nominal run gives the noise before its excitation
// starts and the stepped-sine points after), so the plans live here, built
// once, and scenarios name the runs they read. Every time below is platform
// time (frame / 2 kHz) from the plant's start; lift-off and ISOLATE take
// 0.5-1.5 s of it in lock-step (measured), so nothing starts before kQuietFromS.
#pragma once

#include <string>
#include <vector>

#include "system_run.hpp"

namespace mvip::verification {

enum class Subset { kFull, kCi };

inline constexpr double kQuietFromS = 8.0;  // ISOLATE must be reached by then

// A lock-in dwell: tones snapped to multiples of 1 / length_s so that each
// window of length_s is orthogonal for every pair (no leakage between tones).
struct ToneDwell {
  std::vector<double> frequencies_hz;
  double onset_s = 0.0;    // the excitation starts
  double from_s = 0.0;     // analysis window, after the onset transient
  double length_s = 0.0;
  double to_s() const { return from_s + length_s; }
};

// frequencies rounded to the nearest non-zero multiple of 1 / length_s, sorted, duplicates dropped.
std::vector<double> snap_to_window(const std::vector<double>& frequencies_hz, double length_s);

struct Schedule {
  ToneDwell nominal;          // per-axis multi-tone run (its quiet part before the onset is the noise window)
  double sweep_onset_s, sweep_length_s, sweep_f0_hz, sweep_f1_hz;
  ToneDwell short_dwell;      // failure and CoM runs: a few tones along x
  double contour_start_s, contour_period_s, contour_from_s, contour_to_s;
  double step_at_s, step_m, step_to_s;
  double worst_onset_s, worst_from_s, worst_to_s;  // the lock-step worst-case run
  double realtime_onset_s;    // the real-time run: quiet (noise) until then, then the worst case
  double calibrate_timeout_s;
};

Schedule schedule_for(Subset subset);

// Names: nominal-<axis>, sweep-<axis>, contour, step, worst-case, fault-<coils>,
// com-shift, com-shift-calibrated, realtime. com_platform_file is the
// platform YAML with the shifted centre of mass (plant only).
class RunPlans {
 public:
  RunPlans(Subset subset, std::string com_platform_file);
  const Schedule& schedule() const { return schedule_; }
  RunPlan nominal(char axis) const;
  RunPlan sweep(char axis) const;
  RunPlan contour() const;
  RunPlan step() const;
  RunPlan worst_case() const;  // alone: with an offset setpoint it would reach the end stops
  RunPlan coil_fault(const std::vector<int>& coils) const;  // open at kQuietFromS, tones after
  RunPlan com_shift(bool calibrate) const;
  // The CoM runs' schedule: a step, then tones; with CALIBRATE both wait for its bound.
  double com_step_at_s(bool calibrate) const;
  ToneDwell com_dwell(bool calibrate) const;
  RunPlan realtime() const;  // noise, then the worst case, paced in real time

 private:
  Subset subset_;
  Schedule schedule_;
  std::string com_platform_file_;
};

std::string tones_spec(char axis, const ToneDwell& dwell);

}  // namespace mvip::verification
