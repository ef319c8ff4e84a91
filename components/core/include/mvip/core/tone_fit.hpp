// Amplitude and phase of one known frequency in a sampled signal: the
// least-squares fit of y(t) = a sin(w t) + b cos(w t) + c, accumulated sample
// by sample in its 3x3 normal equations (no storage). This is the lock-in
// measurement a transmissibility test makes at each excitation frequency:
// broadband sensor noise and other tones average out, the mean is removed.
#pragma once

#include <cstddef>

#include "mvip/core/types.hpp"

namespace mvip::core {

class ToneFit {
 public:
  // Throws std::invalid_argument unless frequency_hz is finite and > 0.
  explicit ToneFit(double frequency_hz);

  // Non-finite samples are refused (std::invalid_argument) and not counted.
  void add(double t_s, double value);

  // sqrt(a^2 + b^2) and atan2(b, a) (phase of a sine). Throw
  // std::runtime_error while the samples do not determine the fit (fewer
  // than three, or all at the same phase).
  double amplitude() const;
  double phase_rad() const;
  std::size_t samples() const { return samples_; }
  double frequency_hz() const { return frequency_hz_; }

 private:
  Vec3 solve() const;
  double frequency_hz_;
  double omega_;
  Mat3 normal_ = Mat3::Zero();
  Vec3 rhs_ = Vec3::Zero();
  std::size_t samples_ = 0;
};

}  // namespace mvip::core
