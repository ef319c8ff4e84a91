#include "mvip/core/tone_fit.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace mvip::core {

ToneFit::ToneFit(double frequency_hz) : frequency_hz_(frequency_hz), omega_(2.0 * M_PI * frequency_hz) {
  if (!std::isfinite(frequency_hz) || frequency_hz <= 0.0) {
    throw std::invalid_argument("ToneFit: frequency_hz must be finite and > 0");
  }
}

void ToneFit::add(double t_s, double value) {
  if (!std::isfinite(t_s) || !std::isfinite(value)) throw std::invalid_argument("ToneFit: non-finite sample");
  const Vec3 basis(std::sin(omega_ * t_s), std::cos(omega_ * t_s), 1.0);
  normal_ += basis * basis.transpose();
  rhs_ += basis * value;
  ++samples_;
}

Vec3 ToneFit::solve() const {
  const Eigen::LDLT<Mat3> ldlt(normal_);
  // Relative pivot bound: below it the three basis functions were not
  // independent over the samples (too few, or one phase only).
  const double scale = normal_.diagonal().maxCoeff();
  if (samples_ < 3 || ldlt.info() != Eigen::Success || !(ldlt.vectorD().cwiseAbs().minCoeff() > 1e-9 * scale)) {
    throw std::runtime_error("ToneFit: the samples do not determine the tone (too few or all in phase)");
  }
  return ldlt.solve(rhs_);
}

double ToneFit::amplitude() const {
  const Vec3 x = solve();
  return std::hypot(x[0], x[1]);
}

double ToneFit::phase_rad() const {
  const Vec3 x = solve();
  return std::atan2(x[1], x[0]);
}

}  // namespace mvip::core
