// The stator's motion in inertial space: the disturbance the platform must
// isolate. Translations only (the space laboratory's rotation is slow enough
// that the stator frame S_B is treated as non-rotating). Every excitation is
// defined analytically in position, so position, velocity and acceleration are
// exactly consistent (each is the true derivative of the previous one).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mvip/core/types.hpp"

namespace mvip::core {

struct StatorMotion {
  Vec3 position = Vec3::Zero();      // m, inertial
  Vec3 velocity = Vec3::Zero();      // m/s
  Vec3 acceleration = Vec3::Zero();  // m/s^2 (coordinate acceleration, gravity excluded)
};

class StatorExcitation {
 public:
  virtual ~StatorExcitation() = default;
  // Motion at time t >= 0 (s). Called in the plant's hot path: no allocation.
  virtual StatorMotion motion(double t) const = 0;
  virtual std::string describe() const = 0;
};

// Stator at rest at the inertial origin.
class NoExcitation final : public StatorExcitation {
 public:
  StatorMotion motion(double t) const override;
  std::string describe() const override { return "none"; }
};

// a(t) = A sin(2 pi f t) along one axis; zero-mean position and velocity.
class SineExcitation final : public StatorExcitation {
 public:
  SineExcitation(Axis axis, double amplitude_mps2, double frequency_hz);
  StatorMotion motion(double t) const override;
  std::string describe() const override;

 private:
  Axis axis_;
  double amplitude_;
  double omega_;
};

// Logarithmic sine sweep f0 -> f1 over duration_s (then holds f1), with the
// position x = -A sin(phi) / omega^2 so that the acceleration amplitude is A up
// to terms of order (d omega/dt) / omega^2 (see docs/algorithms/plant.md).
class LogSweepExcitation final : public StatorExcitation {
 public:
  LogSweepExcitation(Axis axis, double amplitude_mps2, double f0_hz, double f1_hz,
                     double duration_s);
  StatorMotion motion(double t) const override;
  std::string describe() const override;

 private:
  Axis axis_;
  double amplitude_;
  double omega0_;
  double omega1_;
  double duration_;
  double rate_;  // lambda = ln(f1/f0) / duration, 1/s
};

// Crew activity: half-sine acceleration pulses of peak A and width w every
// interval_s, signs + - - + repeating so that the stator returns to rest at its
// starting point every four intervals (push off, land, push back, land).
class ImpulseExcitation final : public StatorExcitation {
 public:
  ImpulseExcitation(Axis axis, double peak_mps2, double interval_s, double width_s);
  StatorMotion motion(double t) const override;
  std::string describe() const override;

 private:
  Axis axis_;
  double peak_;
  double interval_;
  double width_;
};

// Band-limited random vibration: a fixed set of tones with log-uniform
// frequencies in [f_lo, f_hi] and uniform phases drawn from `seed`, scaled so
// the acceleration RMS is rms_mps2. Deterministic given the seed.
class RandomExcitation final : public StatorExcitation {
 public:
  static constexpr int kTones = 16;  // broadband enough; each tone costs a sin+cos per call
  RandomExcitation(Axis axis, double rms_mps2, double f_lo_hz, double f_hi_hz,
                   std::uint64_t seed);
  StatorMotion motion(double t) const override;
  std::string describe() const override;

 private:
  Axis axis_;
  double rms_;
  double f_lo_;
  double f_hi_;
  std::uint64_t seed_;
  std::vector<double> omega_;  // filled at construction only
  std::vector<double> phase_;
  double tone_amplitude_;
};

// Several sines at once along one axis, for measuring many transmissibility
// points in one dwell (each read by lock-in; the loop is linear, so they
// superpose). Tone k has acceleration amplitude
//   A_k = min(max_accel, max_displacement * (2 pi f_k)^2 / n)
// so the displacements of all n tones together stay within max_displacement,
// and fixed Schroeder phases -pi k (k-1) / n to keep the crest factor low.
// Position starts at 0 (its t = 0 value is subtracted), so an onset does not
// step it. Frequencies are used as given: a caller that wants orthogonal
// lock-in windows snaps them to multiples of 1 / record length.
class MultiToneExcitation final : public StatorExcitation {
 public:
  static constexpr std::size_t kMaxTones = 64;  // each costs a sin+cos per call
  MultiToneExcitation(Axis axis, double max_displacement_m, double max_accel_mps2,
                      std::vector<double> frequencies_hz);
  StatorMotion motion(double t) const override;
  std::string describe() const override;
  // Acceleration amplitude of each tone (m/s^2), in the order given.
  const std::vector<double>& amplitudes() const { return amplitude_; }

 private:
  Axis axis_;
  double max_displacement_;
  double max_accel_;
  std::vector<double> frequency_, omega_, phase_, amplitude_;
  double position_at_zero_ = 0.0;
};

// Another excitation that starts at onset_s: the stator rests until then and
// moves as `inner` at (t - onset_s) after, so an operator can levitate and
// settle before the disturbance arrives. Position is continuous at the
// onset; velocity may step (an impulse), as when a station thruster fires.
class DelayedExcitation final : public StatorExcitation {
 public:
  DelayedExcitation(std::unique_ptr<StatorExcitation> inner, double onset_s);
  StatorMotion motion(double t) const override;
  std::string describe() const override;

 private:
  std::unique_ptr<StatorExcitation> inner_;
  double onset_;
};

// Section 2.2 / eq. 2: the largest recorded disturbance, 0.1 g at 3 Hz.
std::unique_ptr<StatorExcitation> worst_case_excitation(Axis axis);

// Builds an excitation from a textual spec. Forms (fields separated by ':'):
//   none
//   sine:<axis>:<amplitude m/s^2>:<frequency Hz>
//   sweep:<axis>:<amplitude m/s^2>:<f0 Hz>:<f1 Hz>:<duration s>
//   worst-case[:<axis>]                              (axis defaults to x)
//   impulse:<axis>:<peak m/s^2>:<interval s>[:<width s>]  (width defaults to 0.1)
//   random:<axis>:<rms m/s^2>:<f_lo Hz>:<f_hi Hz>[:<seed>] (seed defaults to 1)
//   tones:<axis>:<max displacement m>:<max accel m/s^2>:<f1>,<f2>,...  (MultiToneExcitation)
// Any of them may end in @<onset s> (e.g. sine:x:0.98:3@5): a DelayedExcitation.
// <axis> is x, y or z. Throws std::invalid_argument naming the bad field.
std::unique_ptr<StatorExcitation> make_excitation(std::string_view spec);

}  // namespace mvip::core
