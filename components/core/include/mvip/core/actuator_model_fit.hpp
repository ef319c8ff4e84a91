// Fitting Q_i(y, z) (eq. 11, generalised to order n) to a calibration grid
// (section 3.1, Fig. 6b). Offline code: allocates freely, never on the hot path.
//
// Calibration grid CSV: header line exactly `coil,y_m,z_m,current_a,force_n`,
// then one measurement per line: coil number 1..8, coil position (m) in its
// yoke frame, the (non-zero) current in A, the measured force in N. Blank
// lines and lines starting with '#' are skipped.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mvip/core/platform_config.hpp"

namespace mvip::core {

struct CalibrationPoint {
  int coil = 1;  // 1..8
  double y_m = 0.0;
  double z_m = 0.0;
  double current_a = 1.0;
  double force_n = 0.0;
};

// A malformed calibration file; the message names the file and line.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PolynomialFit {
  int order = 0;
  Eigen::VectorXd coefficients;  // eq. 11 order generalised: by degree, then y^k z^(d-k), k falling
  double r_squared = 0.0;        // of Q = F / I
  double rmse_npa = 0.0;         // root-mean-square residual of Q, N/A
};

// Number of monomials of total degree <= order: (n+1)(n+2)/2.
int polynomial_term_count(int order);
// The monomial basis at (y, z) in coefficient order.
Eigen::VectorXd polynomial_basis(int order, double y, double z);

// Least-squares fit (Householder QR on coordinates scaled to [-1, 1]) of coil
// `coil`'s points. Throws std::invalid_argument if order is outside 1..8 or
// the coil has fewer points than coefficients.
PolynomialFit fit_actuator_model(const std::vector<CalibrationPoint>& grid, int coil, int order);

// Fig. 6b: the fit for each order in 1..max_order.
std::vector<PolynomialFit> fit_orders(const std::vector<CalibrationPoint>& grid, int coil,
                                      int max_order = 5);

// Eq. 11 coefficients from a fit of order <= 3 (higher terms zero).
// Throws std::invalid_argument for order > 3.
ActuatorModel to_actuator_model(const PolynomialFit& fit);

std::vector<CalibrationPoint> read_calibration_grid(const std::string& path);
std::vector<CalibrationPoint> parse_calibration_grid(const std::string& csv_text,
                                                     const std::string& origin);
std::string to_calibration_csv(const std::vector<CalibrationPoint>& grid);

// How a synthetic calibration run is laid out (defaults: section 3.1's
// 10 x 10 x 10 points over +/-5 mm at 1 A). The x axis runs along the wires,
// where the field does not vary, so it only repeats each (y, z) point.
struct SyntheticGridSpec {
  int points_per_axis = 10;
  double half_span_m = 0.005;
  double current_a = 1.0;
  double noise_sigma_n = 0.0;  // white noise added to each force reading
  std::uint64_t seed = 1;
};

// field(y, z) -> Q in N/A. Deterministic for a given spec.
std::vector<CalibrationPoint> synthetic_calibration_grid(
    int coil, const std::function<double(double, double)>& field, const SyntheticGridSpec& spec);

}  // namespace mvip::core
