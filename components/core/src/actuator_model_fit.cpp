#include "mvip/core/actuator_model_fit.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace mvip::core {
namespace {

std::vector<CalibrationPoint> points_of(const std::vector<CalibrationPoint>& grid, int coil) {
  std::vector<CalibrationPoint> out;
  std::copy_if(grid.begin(), grid.end(), std::back_inserter(out),
               [coil](const CalibrationPoint& p) { return p.coil == coil; });
  return out;
}

// Scale so the largest |y| or |z| is 1: at 5 mm the raw 5th-order columns are
// ~1e-12 and the least-squares problem would lose most of its digits.
double coordinate_scale(const std::vector<CalibrationPoint>& pts) {
  double s = 0.0;
  for (const auto& p : pts) s = std::max({s, std::abs(p.y_m), std::abs(p.z_m)});
  return s > 0.0 ? s : 1.0;
}

// Undo the scaling: a coefficient of y^k z^(d-k) was fitted against (y/s)^k (z/s)^(d-k).
void unscale(Eigen::VectorXd& c, int order, double s) {
  int i = 0;
  for (int d = 0; d <= order; ++d) {
    for (int k = d; k >= 0; --k) c(i++) /= std::pow(s, d);
  }
}

void score(PolynomialFit& fit, const Eigen::VectorXd& q, const Eigen::VectorXd& residual) {
  const double ss_res = residual.squaredNorm();
  const double ss_tot = (q.array() - q.mean()).matrix().squaredNorm();
  fit.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res == 0.0 ? 1.0 : 0.0);
  fit.rmse_npa = std::sqrt(ss_res / static_cast<double>(q.size()));
}

}  // namespace

int polynomial_term_count(int order) { return (order + 1) * (order + 2) / 2; }

Eigen::VectorXd polynomial_basis(int order, double y, double z) {
  Eigen::VectorXd b(polynomial_term_count(order));
  int i = 0;
  for (int d = 0; d <= order; ++d) {
    for (int k = d; k >= 0; --k) b(i++) = std::pow(y, k) * std::pow(z, d - k);
  }
  return b;
}

PolynomialFit fit_actuator_model(const std::vector<CalibrationPoint>& grid, int coil, int order) {
  if (order < 1 || order > 8) throw std::invalid_argument("fit_actuator_model: order must be 1..8");
  const auto pts = points_of(grid, coil);
  const int n = static_cast<int>(pts.size());
  const int terms = polynomial_term_count(order);
  if (n < terms) {
    throw std::invalid_argument("fit_actuator_model: coil " + std::to_string(coil) + " has " +
                                std::to_string(n) + " points, order " + std::to_string(order) +
                                " needs at least " + std::to_string(terms));
  }
  const double s = coordinate_scale(pts);
  Eigen::MatrixXd a(n, terms);
  Eigen::VectorXd q(n);
  for (int r = 0; r < n; ++r) {
    const auto& p = pts[static_cast<std::size_t>(r)];
    a.row(r) = polynomial_basis(order, p.y_m / s, p.z_m / s).transpose();
    q(r) = p.force_n / p.current_a;
  }
  PolynomialFit fit;
  fit.order = order;
  fit.coefficients = a.householderQr().solve(q);
  score(fit, q, q - a * fit.coefficients);
  unscale(fit.coefficients, order, s);
  return fit;
}

std::vector<PolynomialFit> fit_orders(const std::vector<CalibrationPoint>& grid, int coil,
                                      int max_order) {
  std::vector<PolynomialFit> fits;
  for (int n = 1; n <= max_order; ++n) fits.push_back(fit_actuator_model(grid, coil, n));
  return fits;
}

ActuatorModel to_actuator_model(const PolynomialFit& fit) {
  if (fit.order > 3) throw std::invalid_argument("to_actuator_model: order must be <= 3 (eq. 11)");
  ActuatorModel m;
  for (int i = 0; i < fit.coefficients.size(); ++i) m.g[static_cast<std::size_t>(i)] = fit.coefficients(i);
  return m;
}

std::vector<CalibrationPoint> synthetic_calibration_grid(
    int coil, const std::function<double(double, double)>& field, const SyntheticGridSpec& spec) {
  if (spec.points_per_axis < 2) throw std::invalid_argument("synthetic grid: points_per_axis must be >= 2");
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.noise_sigma_n);
  const int n = spec.points_per_axis;
  const double step = 2.0 * spec.half_span_m / (n - 1);
  std::vector<CalibrationPoint> grid;
  grid.reserve(static_cast<std::size_t>(n * n * n));
  for (int ix = 0; ix < n; ++ix) {  // x: along the wires, repeats the (y, z) point
    for (int iy = 0; iy < n; ++iy) {
      for (int iz = 0; iz < n; ++iz) {
        const double y = -spec.half_span_m + iy * step, z = -spec.half_span_m + iz * step;
        const double f = field(y, z) * spec.current_a + (spec.noise_sigma_n > 0 ? noise(rng) : 0.0);
        grid.push_back({coil, y, z, spec.current_a, f});
      }
    }
  }
  return grid;
}

}  // namespace mvip::core
