#include "run_plans.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mvip/verification/metrics.hpp"

namespace mvip::verification {
namespace {

// 2 mm of stator travel shared by all tones (well inside the 5 mm stroke: the
// floater follows the low tones), 1 m/s^2 per tone at most (the 2 g
// accelerometers and the coils' force stay far from their limits).
constexpr double kToneDisplacementM = 0.002;
constexpr double kToneAccelMps2 = 1.0;
constexpr double kSweepAccelMps2 = 0.002;

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

ToneDwell dwell(std::vector<double> f, double onset_s, double settle_s, double length_s) {
  return ToneDwell{snap_to_window(f, length_s), onset_s, onset_s + settle_s, length_s};
}

}  // namespace

// Each tone on the analysis library's record grid (snap_to_record_grid, which
// also refuses a bad frequency or length), then sorted without duplicates.
std::vector<double> snap_to_window(const std::vector<double>& frequencies_hz, double length_s) {
  std::vector<double> out;
  for (const double f : frequencies_hz) out.push_back(snap_to_record_grid(f, length_s));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Schedule schedule_for(Subset subset) {
  const std::vector<double> few = {0.6, 1.0, 2.0, 5.0, 10.0, 20.0};
  Schedule s{};
  if (subset == Subset::kCi) {
    s.nominal = dwell({0.2, 0.5, 0.8, 1.0, 1.5, 2, 3, 5, 10, 20, 50, 100}, kQuietFromS + 4.0, 3.0, 10.0);
    s.contour_period_s = 8.0;
  } else {
    s.nominal = dwell({0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1, 1.2, 1.5, 2, 3, 4, 5, 7, 10, 15, 20, 30, 50, 70, 100},
                      kQuietFromS + 10.0, 3.0, 20.0);
    s.contour_period_s = 20.0;  // "periods of tens of seconds" (I-PD)
  }
  s.sweep_onset_s = kQuietFromS + 2.0;
  s.sweep_length_s = 40.0;
  s.sweep_f0_hz = 0.2;
  s.sweep_f1_hz = 100.0;
  s.short_dwell = dwell(few, kQuietFromS + 1.0, 3.0, 5.0);
  s.contour_start_s = kQuietFromS + 2.0;                       // ramp 1 s to the rim, then the circle
  // After the ramp's transient (the I-PD setpoint time constant is ~1.3 s,
  // docs/algorithms/control.md: 4 of them), one full turn.
  s.contour_from_s = s.contour_start_s + 1.0 + 5.0;
  s.contour_to_s = s.contour_from_s + s.contour_period_s;
  s.step_at_s = kQuietFromS + 2.0;
  s.step_m = 0.001;
  s.step_to_s = s.step_at_s + 5.0;
  s.worst_onset_s = kQuietFromS + 2.0;
  s.worst_from_s = s.worst_onset_s + 2.0;                      // past the onset transient
  s.worst_to_s = s.worst_from_s + 4.0;                         // twelve periods of 3 Hz
  s.realtime_onset_s = kQuietFromS + 8.0;
  s.calibrate_timeout_s = 80.0;  // a converging run needs >= 30 s, 69 s in-process (docs/components/calibration.md)
  return s;
}

std::string tones_spec(char axis, const ToneDwell& d) {
  std::string f;
  for (const double v : d.frequencies_hz) f += (f.empty() ? "" : ",") + num(v);
  return std::string("tones:") + axis + ":" + num(kToneDisplacementM) + ":" + num(kToneAccelMps2) + ":" + f + "@" +
         num(d.onset_s);
}

RunPlans::RunPlans(Subset subset, std::string com_platform_file)
    : subset_(subset), schedule_(schedule_for(subset)), com_platform_file_(std::move(com_platform_file)) {}

RunPlan RunPlans::nominal(char axis) const {
  const ToneDwell& d = schedule_.nominal;
  return RunPlan{std::string("nominal-") + axis, "lockstep", {"--excitation", tones_spec(axis, d)}, {}, false, 0.0,
                 d.to_s() + 0.5, d.onset_s - 2.0};
}

RunPlan RunPlans::sweep(char axis) const {
  const Schedule& s = schedule_;
  const std::string spec = std::string("sweep:") + axis + ":" + num(kSweepAccelMps2) + ":" + num(s.sweep_f0_hz) + ":" +
                           num(s.sweep_f1_hz) + ":" + num(s.sweep_length_s) + "@" + num(s.sweep_onset_s);
  return RunPlan{std::string("sweep-") + axis, "lockstep", {"--excitation", spec}, {}, false, 0.0,
                 s.sweep_onset_s + s.sweep_length_s + 0.5, s.sweep_onset_s};
}

RunPlan RunPlans::contour() const {
  const Schedule& s = schedule_;
  return RunPlan{"contour", "lockstep", {}, {"--setpoint", "circle:0.006:" + num(s.contour_period_s),
                 "--setpoint-start-at-s", num(s.contour_start_s)}, false, 0.0, s.contour_to_s + 0.5, s.contour_start_s};
}

RunPlan RunPlans::step() const {
  const Schedule& s = schedule_;
  return RunPlan{"step", "lockstep", {}, {"--setpoint", "step:" + num(s.step_m) + ",0,0", "--setpoint-start-at-s",
                 num(s.step_at_s)}, false, 0.0, s.step_to_s + 0.5, s.step_at_s};
}

RunPlan RunPlans::worst_case() const {
  const Schedule& s = schedule_;
  return RunPlan{"worst-case", "lockstep", {"--excitation", "worst-case:x@" + num(s.worst_onset_s)}, {}, false, 0.0,
                 s.worst_to_s + 0.5, s.worst_onset_s};
}

RunPlan RunPlans::coil_fault(const std::vector<int>& coils) const {
  RunPlan p{"fault-", "lockstep", {"--excitation", tones_spec('x', schedule_.short_dwell)}, {}, false, 0.0,
            schedule_.short_dwell.to_s() + 0.5, kQuietFromS};
  for (std::size_t i = 0; i < coils.size(); ++i) {
    p.name += (i ? "+" : "") + std::to_string(coils[i]);
    p.plant_args.insert(p.plant_args.end(), {"--fault", "coil-open:" + std::to_string(coils[i]) + "@" + num(kQuietFromS)});
  }
  return p;
}

// health's goal timeout may run on wall time and lock-step runs faster: the
// calibrated run's step and tones wait 1.5 times the timeout.
double RunPlans::com_step_at_s(bool calibrate) const {
  return schedule_.step_at_s + (calibrate ? 1.5 * schedule_.calibrate_timeout_s + 10.0 : 0.0);
}

ToneDwell RunPlans::com_dwell(bool calibrate) const {
  ToneDwell d = schedule_.short_dwell;
  const double shift = com_step_at_s(calibrate) + (schedule_.step_to_s - schedule_.step_at_s) + 1.0 - d.onset_s;
  d.onset_s += shift;
  d.from_s += shift;
  return d;
}

RunPlan RunPlans::com_shift(bool calibrate) const {
  const ToneDwell d = com_dwell(calibrate);
  return RunPlan{calibrate ? "com-shift-calibrated" : "com-shift", "lockstep",
                 {"--platform", com_platform_file_, "--excitation", tones_spec('x', d)},
                 {"--setpoint", "step:" + num(schedule_.step_m) + ",0,0", "--setpoint-start-at-s",
                  num(com_step_at_s(calibrate))},
                 calibrate, schedule_.calibrate_timeout_s, d.to_s() + 0.5, com_step_at_s(calibrate)};
}

RunPlan RunPlans::realtime() const {
  const Schedule& s = schedule_;
  return RunPlan{"realtime", "realtime", {"--excitation", "worst-case:x@" + num(s.realtime_onset_s)}, {}, false, 0.0,
                 s.realtime_onset_s + (s.worst_to_s - s.worst_onset_s) + 0.5, kQuietFromS};
}

}  // namespace mvip::verification
