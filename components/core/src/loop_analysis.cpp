#include "mvip/core/loop_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mvip::core {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kLowestHz = 1e-3;
constexpr int kScanPoints = 600;

using Complex = std::complex<double>;

Complex resolvent_gain(const Eigen::RowVector2d& c, const Eigen::Matrix2d& a,
                       const Eigen::Vector2d& b, Complex z) {
  // c (zI - A)^{-1} b for a 2x2 A, by the explicit inverse.
  const Complex m00 = z - a(0, 0), m01 = -a(0, 1), m10 = -a(1, 0), m11 = z - a(1, 1);
  const Complex det = m00 * m11 - m01 * m10;
  const Complex x0 = (m11 * b(0) - m01 * b(1)) / det;
  const Complex x1 = (-m10 * b(0) + m00 * b(1)) / det;
  return c(0) * x0 + c(1) * x1;
}

double wrap_to_negative(double phase_rad) {
  return phase_rad > 0.0 ? phase_rad - kTwoPi : phase_rad;  // (-2pi, 0]
}

}  // namespace

LoopAnalysis::LoopAnalysis(const AxisGains& gains, double inertia, double loop_rate_hz,
                           double cable_stiffness)
    : gains_(gains), law_(discretise(gains, loop_rate_hz)), inertia_(inertia), cable_(cable_stiffness) {
  if (!(std::isfinite(inertia) && inertia > 0.0))
    throw std::invalid_argument("LoopAnalysis: inertia must be finite and > 0");
  if (!(std::isfinite(cable_stiffness) && cable_stiffness >= 0.0))
    throw std::invalid_argument("LoopAnalysis: cable_stiffness must be finite and >= 0");
  if (gains.ka >= inertia)
    throw std::invalid_argument("LoopAnalysis: AxisGains.ka must be < inertia (eq. 28 inner loop)");
  Eigen::Matrix2d a;
  a << 0.0, 1.0, -cable_ / inertia_, 0.0;
  zoh_discretise(a, Eigen::Vector2d(0.0, 1.0 / inertia_), law_.ts, plant_ad_, plant_bd_);
}

LoopAnalysis::Complex LoopAnalysis::z_of(double f_hz) const {
  return std::exp(Complex(0.0, kTwoPi * f_hz * law_.ts));
}

LoopAnalysis::Complex LoopAnalysis::controller(double f_hz, LoopModel model) const {
  if (model == LoopModel::kDigital) {
    const Complex z = z_of(f_hz);
    return law_.kp + law_.ki_ts / (z - 1.0) + law_.kd_n * (z - 1.0) / (z - law_.d_pole);
  }
  const Complex s(0.0, kTwoPi * f_hz);
  Complex c = gains_.kp + gains_.ki / s;
  if (gains_.kd > 0.0) {
    const double n = kTwoPi * gains_.d_filter_hz;
    c += gains_.kd * s * n / (s + n);
  }
  return c;
}

LoopAnalysis::Complex LoopAnalysis::band_pass(double f_hz, LoopModel model) const {
  if (gains_.ka <= 0.0) return 0.0;
  if (model == LoopModel::kDigital) return resolvent_gain(law_.wa_c, law_.wa_ad, law_.wa_bd, z_of(f_hz));
  const Complex s(0.0, kTwoPi * f_hz);
  const double wn = kTwoPi * gains_.wa_center_hz;
  return 2.0 * gains_.wa_xi * wn * s / (s * s + 2.0 * gains_.wa_xi * wn * s + wn * wn);
}

LoopAnalysis::Complex LoopAnalysis::plant(double f_hz, LoopModel model) const {
  if (model == LoopModel::kDigital)
    return resolvent_gain(Eigen::RowVector2d(1.0, 0.0), plant_ad_, plant_bd_, z_of(f_hz));
  const Complex s(0.0, kTwoPi * f_hz);
  return 1.0 / (inertia_ * s * s + cable_);
}

LoopAnalysis::Complex LoopAnalysis::open_loop(double f_hz, LoopModel model) const {
  const Complex c = controller(f_hz, model), w = band_pass(f_hz, model), g = plant(f_hz, model);
  if (model == LoopModel::kDigital) {
    // Sampled accelerometer: a[k] = (u_applied[k] - k_c y[k]) / m, and
    // u_applied = z^{-1} u (computation delay).
    const Complex delay = 1.0 / z_of(f_hz);
    const Complex accel_per_force = (1.0 - cable_ * g) / inertia_;
    return delay * c * g / (1.0 + delay * gains_.ka * w * accel_per_force);
  }
  const Complex s(0.0, kTwoPi * f_hz);
  const Complex delay = std::exp(-s * law_.ts);  // eq. 28 keeps e^{-Ts} on the accel path only
  return c / (inertia_ * s * s + cable_ + gains_.ka * w * delay * s * s);
}

LoopAnalysis::Complex LoopAnalysis::complementary_sensitivity(double f_hz, LoopModel model) const {
  const Complex l = open_loop(f_hz, model);
  return l / (1.0 + l);
}

LoopAnalysis::Complex LoopAnalysis::transmissibility(double f_hz, LoopModel model) const {
  const Complex c = controller(f_hz, model), w = gains_.ka * band_pass(f_hz, model);
  const double k = cable_, m = inertia_;
  if (model == LoopModel::kDigital) {
    // x_f = G (D u + k x_b), a = (D u - k (x_f - x_b))/m, u = -C (x_f - x_b) - K_A W a,
    // with the base entering through the cable as if zero-order held.
    const Complex g = plant(f_hz, model), d = 1.0 / z_of(f_hz);
    const Complex u = (1.0 - g * k) * (c - w * k / m) / (1.0 + c * g * d + w * d * (1.0 - k * g) / m);
    return g * d * u + g * k;
  }
  const Complex s(0.0, kTwoPi * f_hz);
  const Complex delay = std::exp(-s * law_.ts);
  return (c + k) / (c + k + s * s * (m + w * delay));
}

double LoopAnalysis::find_crossing(LoopModel model, double level, bool use_t) const {
  auto gain = [&](double f) {
    return std::abs(use_t ? complementary_sensitivity(f, model) : open_loop(f, model));
  };
  const double top = 0.499 / law_.ts;
  const double ratio = std::pow(top / kLowestHz, 1.0 / (kScanPoints - 1));
  double lo = kLowestHz;
  for (int i = 1; i < kScanPoints; ++i) {
    double hi = lo * ratio;
    if (gain(lo) >= level && gain(hi) < level) {
      for (int it = 0; it < 60; ++it) {
        const double mid = std::sqrt(lo * hi);
        (gain(mid) >= level ? lo : hi) = mid;
      }
      return std::sqrt(lo * hi);
    }
    lo = hi;
  }
  throw std::runtime_error(use_t ? "LoopAnalysis: |T| never falls below -3 dB"
                                 : "LoopAnalysis: |L| never crosses 1");
}

double LoopAnalysis::crossover_hz(LoopModel model) const { return find_crossing(model, 1.0, false); }

double LoopAnalysis::phase_margin_deg(LoopModel model) const {
  const double phase = wrap_to_negative(std::arg(open_loop(crossover_hz(model), model)));
  return 180.0 + phase * 180.0 / std::numbers::pi;
}

double LoopAnalysis::closed_loop_cutoff_hz(LoopModel model) const {
  return find_crossing(model, 1.0 / std::sqrt(2.0), true);
}

double LoopAnalysis::transmissibility_slope_db_per_decade(double f1_hz, double f2_hz,
                                                          LoopModel model) const {
  if (!(f1_hz > 0.0 && f2_hz > f1_hz))
    throw std::invalid_argument("transmissibility_slope: need 0 < f1_hz < f2_hz");
  constexpr int kPoints = 50;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < kPoints; ++i) {
    const double x = std::log10(f1_hz) + (std::log10(f2_hz / f1_hz) * i) / (kPoints - 1);
    const double y = 20.0 * std::log10(std::abs(transmissibility(std::pow(10.0, x), model)));
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (kPoints * sxy - sx * sy) / (kPoints * sxx - sx * sx);
}

double LoopAnalysis::spectral_radius() const {
  // State [x v u_applied i d y_prev w1 w2], one sample of the code in
  // AxisController::step() closed around the ZOH plant (setpoint and base at 0).
  using Mat8 = Eigen::Matrix<double, 8, 8>;
  Mat8 a = Mat8::Zero();
  const double p = law_.d_pole, kdn = law_.kd_n, ka = law_.ka;
  a.block<2, 2>(0, 0) = plant_ad_;
  a.block<2, 1>(0, 2) = plant_bd_;
  a.row(2) << -law_.kp - kdn, 0, 0, 1, -p, kdn, -ka * law_.wa_c(0), -ka * law_.wa_c(1);
  a(3, 0) = -law_.ki_ts;
  a(3, 3) = 1.0;
  a.row(4) << kdn, 0, 0, 0, p, -kdn, 0, 0;
  a(5, 0) = 1.0;
  a.block<2, 2>(6, 6) = law_.wa_ad;
  a.block<2, 1>(6, 2) = law_.wa_bd / inertia_;            // a = (u_applied - k x)/m
  a.block<2, 1>(6, 0) = -law_.wa_bd * cable_ / inertia_;
  return Eigen::EigenSolver<Mat8>(a, false).eigenvalues().cwiseAbs().maxCoeff();
}

AxisGains tune_axis(const TuningTarget& t, double inertia, double loop_rate_hz) {
  for (double lead = 2.0; lead <= 30.0; lead *= 1.02) {
    // Lead zero and pole placed geometrically around the crossover:
    // C = K_P [1 + (lead-1) s/(s+N)] has its zero at N/lead.
    AxisGains g;
    g.d_filter_hz = t.crossover_hz * std::sqrt(lead);
    g.kp = inertia * std::pow(kTwoPi * t.crossover_hz, 2) / std::sqrt(lead);
    g.kd = g.kp * (lead - 1.0) / (kTwoPi * g.d_filter_hz);
    g.ki = g.kp * kTwoPi * t.crossover_hz * t.integrator_ratio;
    g.ka = t.ka_fraction * inertia;
    g.wa_center_hz = t.wa_center_hz;
    g.wa_xi = t.wa_xi;
    g.integrator_limit = t.integrator_limit;
    // |L| is proportional to a common scale of K_P, K_I, K_D: one rescale puts
    // the digital crossover exactly on target.
    const double scale = 1.0 / std::abs(LoopAnalysis(g, inertia, loop_rate_hz)
                                            .open_loop(t.crossover_hz, LoopModel::kDigital));
    g.kp *= scale; g.ki *= scale; g.kd *= scale;
    const LoopAnalysis loop(g, inertia, loop_rate_hz);
    if (loop.spectral_radius() < 1.0 &&
        loop.phase_margin_deg(LoopModel::kDigital) >= t.min_phase_margin_deg)
      return g;
  }
  throw std::runtime_error("tune_axis: no lead ratio up to 30 meets min_phase_margin_deg");
}

}  // namespace mvip::core
