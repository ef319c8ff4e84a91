// Low-pass of `stages` cascaded one-poles, each y += alpha (x - y) with
// alpha = 1 - exp(-2 pi fc / fs), from a zero state. The calibration uses
// three: the rotational acceleration is a differentiated rate whose noise
// rises with frequency, and one pole would leave it broadband (white-like
// noise up to the Nyquist rate, which the estimator's standard error treats
// wrongly); three make every channel's noise band-limited alike. The calibration applies the SAME filter, started on the
// same sample, to the regressor and to every measured channel: a static linear
// relation y = R phi then holds exactly between the filtered signals, so the
// filter's lag cannot bias the estimate (docs/components/calibration.md).
#pragma once

#include <Eigen/Core>
#include <array>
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

inline constexpr int kMaxLowPassStages = 4;

// Throws std::invalid_argument naming `what` unless 1 <= stages <= kMaxLowPassStages.
inline int low_pass_stages(int stages, const std::string& what) {
  if (stages < 1 || stages > kMaxLowPassStages) {
    throw std::invalid_argument(what + ": filter_stages must lie in 1.." + std::to_string(kMaxLowPassStages));
  }
  return stages;
}

// The variance inflation of white noise through the filter, (sum h)^2 / sum h^2
// over its impulse response h: a sum of N filtered noise samples has the
// variance of N / inflation independent ones.
inline double low_pass_noise_inflation(double alpha, int stages) {
  std::array<double, kMaxLowPassStages> state{};
  double sum = 0.0, sum_squares = 0.0;
  for (int k = 0; k < 200000; ++k) {  // h decays as (1 - alpha)^k: ample for alpha >= 1e-3
    double x = k == 0 ? 1.0 : 0.0;
    for (int s = 0; s < stages; ++s) x = state[static_cast<std::size_t>(s)] += alpha * (x - state[static_cast<std::size_t>(s)]);
    sum += x;
    sum_squares += x * x;
  }
  return sum * sum / sum_squares;
}

template <int N>
class LowPass {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  explicit LowPass(double alpha, int stages = 1) : alpha_(alpha), stages_(low_pass_stages(stages, "LowPass")) { reset(); }
  const Vector& step(const Vector& x) {
    const Vector* in = &x;
    for (int s = 0; s < stages_; ++s) {
      Vector& y = y_[static_cast<std::size_t>(s)];
      y += alpha_ * (*in - y);
      in = &y;
    }
    return *in;
  }
  void reset() {
    for (auto& y : y_) y.setZero();
  }
  const Vector& value() const { return y_[static_cast<std::size_t>(stages_ - 1)]; }

 private:
  double alpha_;
  int stages_;
  std::array<Vector, kMaxLowPassStages> y_{};  // fixed size: no allocation on the hot path
};

}  // namespace mvip::calibration
