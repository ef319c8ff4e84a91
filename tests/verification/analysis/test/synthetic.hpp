// Synthetic records with known answers for the metric tests.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <functional>

#include "mvip/verification/run_record.hpp"

namespace mvip::verification::test {

inline constexpr double kRate = 2000.0;

// A record of `seconds` at 2 kHz whose frame k is filled by fill(frame, t).
inline RunRecord make_record(double seconds, const std::function<void(FrameRecord&, double)>& fill) {
  RunRecord rec;
  rec.rate_hz = kRate;
  const auto n = static_cast<std::uint64_t>(std::llround(seconds * kRate));
  rec.frames.resize(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    rec.frames[k].frame = k;
    fill(rec.frames[k], static_cast<double>(k) / kRate);
  }
  return rec;
}

// The second-order low-pass wn^2 / (s^2 + 2 zeta wn s + wn^2): the shape of a
// transmissibility with a resonance and a -40 dB/decade roll-off.
struct SecondOrder {
  double fn_hz, zeta;
  std::complex<double> at(double f_hz) const {
    const std::complex<double> s(0.0, 2.0 * M_PI * f_hz);
    const double wn = 2.0 * M_PI * fn_hz;
    return wn * wn / (s * s + 2.0 * zeta * wn * s + wn * wn);
  }
  // Where |H| = 1/sqrt(2): (w/wn)^2 = 1 - 2 zeta^2 + sqrt((1 - 2 zeta^2)^2 + 1).
  double cutoff_hz() const {
    const double a = 1.0 - 2.0 * zeta * zeta;
    return fn_hz * std::sqrt(a + std::sqrt(a * a + 1.0));
  }
};

// SecondOrder discretised by Tustin at kRate, to filter a time signal; its
// own response at z = e^{jwT} is the known answer for estimators fed by it.
class Biquad {
 public:
  explicit Biquad(const SecondOrder& p) {
    const double wn = 2.0 * M_PI * p.fn_hz, k = 2.0 * kRate;
    const double a0 = k * k + 2.0 * p.zeta * wn * k + wn * wn;
    b_ = {wn * wn / a0, 2.0 * wn * wn / a0, wn * wn / a0};
    a_ = {2.0 * (wn * wn - k * k) / a0, (k * k - 2.0 * p.zeta * wn * k + wn * wn) / a0};
  }
  double step(double x) {
    const double y = b_[0] * x + s1_;
    s1_ = b_[1] * x - a_[0] * y + s2_;
    s2_ = b_[2] * x - a_[1] * y;
    return y;
  }
  std::complex<double> at(double f_hz) const {
    const auto z = std::polar(1.0, -2.0 * M_PI * f_hz / kRate);  // z^-1
    return (b_[0] + b_[1] * z + b_[2] * z * z) / (1.0 + a_[0] * z + a_[1] * z * z);
  }

 private:
  std::array<double, 3> b_{};
  std::array<double, 2> a_{};
  double s1_ = 0.0, s2_ = 0.0;
};

// Stator: a logarithmic sine sweep f0 -> f1 over `seconds` of constant
// acceleration amplitude; floater: the stator through `plant`.
inline RunRecord log_sweep(const SecondOrder& plant, double f0, double f1, double seconds, int axis = 0) {
  Biquad filter(plant);
  const double k = std::log(f1 / f0);
  return make_record(seconds, [&](FrameRecord& f, double t) {
    const double phase = 2.0 * M_PI * f0 * seconds / k * (std::exp(k * t / seconds) - 1.0);
    const auto a = static_cast<std::size_t>(axis);
    f.stator_accel[a] = 0.01 * std::sin(phase);
    f.floater_accel[a] = filter.step(f.stator_accel[a]);
  });
}

}  // namespace mvip::verification::test
