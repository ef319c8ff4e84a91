// One-pole low-pass, y += alpha (x - y) with alpha = 1 - exp(-2 pi fc / fs),
// from a zero state. The calibration applies the SAME filter, started on the
// same sample, to the regressor and to every measured channel: a static linear
// relation y = R phi then holds exactly between the filtered signals, so the
// filter's lag cannot bias the estimate (docs/components/calibration.md).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mvip::calibration {

// Throws std::invalid_argument naming `what` unless 0 < cutoff < rate / 2.
inline double low_pass_alpha(double cutoff_hz, double sample_rate_hz, const std::string& what) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0)) {
    throw std::invalid_argument(what + ": sample rate must be finite and > 0");
  }
  if (!(std::isfinite(cutoff_hz) && cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument(what + ": cutoff_hz must lie in (0, sample rate / 2)");
  }
  return 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz / sample_rate_hz);
}

template <int N>
class LowPass {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  explicit LowPass(double alpha) : alpha_(alpha) {}
  const Vector& step(const Vector& x) {
    y_ += alpha_ * (x - y_);
    return y_;
  }
  void reset() { y_.setZero(); }
  const Vector& value() const { return y_; }

 private:
  double alpha_;
  Vector y_ = Vector::Zero();
};

}  // namespace mvip::calibration
