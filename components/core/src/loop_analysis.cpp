#include "mvip/core/loop_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "mvip/core/feedback_linearisation.hpp"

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

void require_plant(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("LoopAnalysis: AxisPlant.") + what);
}

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

AxisPlant flown_axis_plant(const PlatformConfig& platform, int axis, double velocity_cutoff_hz) {
  if (axis < 0 || axis >= kDof) throw std::invalid_argument("flown_axis_plant: axis must be 0..5");
  if (!(std::isfinite(velocity_cutoff_hz) && velocity_cutoff_hz > 0.0))
    throw std::invalid_argument("flown_axis_plant: velocity_cutoff_hz must be finite and > 0");
  AxisPlant p;
  p.inertia = axis < 3 ? platform.mass_kg : platform.inertia_kgm2(axis - 3, axis - 3);
  // PlantModel::derivative applies platform.cable; the linearisation cancels
  // what FeedbackLinearisation models, read back from it per unit pose and rate.
  p.cable_stiffness = platform.cable.stiffness(axis);
  p.cable_damping = platform.cable.damping(axis);
  const FeedbackLinearisation linearisation(platform.cable, platform.mass_kg, false, 0.0);
  const Vec6 unit = Vec6::Unit(axis);
  p.compensated_stiffness = -linearisation.modelled_passive_wrench(unit, Vec6::Zero())(axis);
  p.compensated_damping = -linearisation.modelled_passive_wrench(Vec6::Zero(), unit)(axis);
  p.velocity_cutoff_hz = velocity_cutoff_hz;
  p.output_delay_samples = 0;        // the plant holds u[k] from t_k (docs/algorithms/control.md)
  p.accel_measured = axis < 3;       // one triaxial accelerometer: ControlLaw feeds 0 to rotations
  return p;
}

LoopAnalysis::LoopAnalysis(const AxisGains& gains, double inertia, double loop_rate_hz,
                           double cable_stiffness)
    : LoopAnalysis(gains, AxisPlant{inertia, cable_stiffness, 0.0, 0.0, 0.0, 0.0, 1, true}, loop_rate_hz) {}

LoopAnalysis::LoopAnalysis(const AxisGains& gains, const AxisPlant& plant, double loop_rate_hz)
    : gains_(gains), law_(discretise(gains, loop_rate_hz)), plant_(plant) {
  if (!(std::isfinite(plant.inertia) && plant.inertia > 0.0))
    throw std::invalid_argument("LoopAnalysis: inertia must be finite and > 0");
  if (!finite_nonneg(plant.cable_stiffness))
    throw std::invalid_argument("LoopAnalysis: cable_stiffness must be finite and >= 0");
  require_plant(finite_nonneg(plant.cable_damping), "cable_damping must be finite and >= 0");
  require_plant(finite_nonneg(plant.compensated_stiffness), "compensated_stiffness must be finite and >= 0");
  require_plant(finite_nonneg(plant.compensated_damping), "compensated_damping must be finite and >= 0");
  require_plant(plant.compensated_damping == 0.0 ||
                    (std::isfinite(plant.velocity_cutoff_hz) && plant.velocity_cutoff_hz > 0.0),
                "velocity_cutoff_hz must be > 0 when compensated_damping > 0");
  require_plant(plant.output_delay_samples >= 0 && plant.output_delay_samples <= 16,
                "output_delay_samples must be 0..16");
  if (gains.ka >= plant.inertia)
    throw std::invalid_argument("LoopAnalysis: AxisGains.ka must be < inertia (eq. 28 inner loop)");
  const double m = plant.inertia;
  plant_a_ << 0.0, 1.0, -plant.cable_stiffness / m, -plant.cable_damping / m;
  zoh_discretise(plant_a_, Eigen::Vector2d(0.0, 1.0 / m), law_.ts, plant_ad_, plant_bd_);
  if (plant.velocity_cutoff_hz > 0.0) {
    const double tau = 1.0 / (kTwoPi * plant.velocity_cutoff_hz);
    velocity_alpha_ = law_.ts / (tau + law_.ts);
  }
}

LoopAnalysis::Complex LoopAnalysis::z_of(double f_hz) const {
  return std::exp(Complex(0.0, kTwoPi * f_hz * law_.ts));
}

LoopAnalysis::Complex LoopAnalysis::held_delay(double f_hz) const {
  return std::pow(z_of(f_hz), -plant_.output_delay_samples);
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

LoopAnalysis::Complex LoopAnalysis::accel_band_pass(double f_hz, LoopModel model) const {
  return plant_.accel_measured ? gains_.ka * band_pass(f_hz, model) : Complex(0.0);
}

LoopAnalysis::Complex LoopAnalysis::velocity_estimate(double f_hz) const {
  // v[k] = v[k-1] + alpha ((y[k] - y[k-1])/T - v[k-1]), against y' = jw y.
  const Complex zi = 1.0 / z_of(f_hz), jw(0.0, kTwoPi * f_hz);
  const Complex per_position = velocity_alpha_ * (1.0 - zi) / law_.ts / (1.0 - (1.0 - velocity_alpha_) * zi);
  return per_position / jw;
}

LoopAnalysis::Complex LoopAnalysis::compensation(double f_hz) const {
  const Complex jw(0.0, kTwoPi * f_hz);
  const Complex v = plant_.compensated_damping > 0.0 ? velocity_estimate(f_hz) * jw : Complex(0.0);
  return plant_.compensated_stiffness + plant_.compensated_damping * v;
}

LoopAnalysis::Complex LoopAnalysis::plant(double f_hz, LoopModel model) const {
  if (model == LoopModel::kDigital)
    return resolvent_gain(Eigen::RowVector2d(1.0, 0.0), plant_ad_, plant_bd_, z_of(f_hz));
  const Complex s(0.0, kTwoPi * f_hz);
  return 1.0 / (plant_.inertia * s * s + plant_.cable_damping * s + plant_.cable_stiffness);
}

// Digital, per unit force u[k] (the loop's output after the linearisation):
//   position  y = G z^-d u                       (ZOH plant with the whole cable)
//   accel     a[k] = (u held over [t_k-1, t_k] - k y[k] - c v[k]) / m
//                  = (z^-1 z^-d - k G z^-d - c G_v z^-d) u / m
//   u = -C y - K_A W_A a + k_m y + c_m v_est(y).
LoopAnalysis::Complex LoopAnalysis::open_loop(double f_hz, LoopModel model) const {
  const Complex c = controller(f_hz, model), w = accel_band_pass(f_hz, model);
  const double m = plant_.inertia;
  if (model == LoopModel::kDigital) {
    const Complex z = z_of(f_hz), d = held_delay(f_hz);
    const Complex g = plant(f_hz, model) * d;
    const Complex gv = resolvent_gain(Eigen::RowVector2d(0.0, 1.0), plant_ad_, plant_bd_, z) * d;
    const Complex accel_per_force = (d / z - plant_.cable_stiffness * g - plant_.cable_damping * gv) / m;
    return c * g / (1.0 + w * accel_per_force - compensation(f_hz) * g);
  }
  // Continuous: the compensation cancels its share exactly (ideal velocity);
  // eq. 28 keeps e^{-Ts} on the acceleration path only.
  const Complex s(0.0, kTwoPi * f_hz);
  const Complex delay = std::exp(-s * law_.ts);
  const double k = plant_.cable_stiffness - plant_.compensated_stiffness;
  const double b = plant_.cable_damping - plant_.compensated_damping;
  return c / (m * s * s + b * s + k + w * delay * s * s);
}

LoopAnalysis::Complex LoopAnalysis::complementary_sensitivity(double f_hz, LoopModel model) const {
  const Complex l = open_loop(f_hz, model);
  return l / (1.0 + l);
}

LoopAnalysis::Complex LoopAnalysis::transmissibility(double f_hz, LoopModel model) const {
  const Complex c = controller(f_hz, model), w = accel_band_pass(f_hz, model);
  const double m = plant_.inertia, k = plant_.cable_stiffness, b = plant_.cable_damping;
  const Complex jw(0.0, kTwoPi * f_hz);
  if (model == LoopModel::kDigital) {
    // Base x_b = e^{jwt}: over one hold it drives the plant through the cable,
    // (k x_b + b x_b')/m, which adds (jwI - A)^-1 (zI - Ad) g e^{jw t_k} to the
    // next state (the exact integral). States per unit x_b at the samples:
    // s = (zI - Ad)^-1 (Bd z^-d u + gamma).
    const Complex z = z_of(f_hz), d = held_delay(f_hz);
    const Eigen::Vector2cd g(Complex(0.0), (k + b * jw) / m);
    const Eigen::Matrix2cd a = plant_a_.cast<Complex>(), ad = plant_ad_.cast<Complex>();
    const Eigen::Matrix2cd eye = Eigen::Matrix2cd::Identity();
    const Eigen::Vector2cd gamma = (jw * eye - a).inverse() * ((z * eye - ad) * g);
    const Eigen::Matrix2cd r = (z * eye - ad).inverse();
    const Eigen::Vector2cd per_u = r * plant_bd_.cast<Complex>() * d, per_base = r * gamma;
    // y = x_f - x_b = ay u + by;  v_f - v_b = av u + bv;  a = aa u + ba.
    const Complex ay = per_u(0), by = per_base(0) - 1.0;
    const Complex av = per_u(1), bv = per_base(1) - jw;
    const Complex aa = (d / z - k * ay - b * av) / m, ba = (-k * by - b * bv) / m;
    const Complex p = compensation(f_hz) - c;  // u = p y - K_A W_A a
    const Complex u = (p * by - w * ba) / (1.0 - p * ay + w * aa);
    return ay * u + per_base(0);
  }
  const Complex s(0.0, kTwoPi * f_hz);
  const Complex delay = std::exp(-s * law_.ts);
  const Complex residual = (k - plant_.compensated_stiffness) + (b - plant_.compensated_damping) * s;
  return (c + residual) / (c + residual + s * s * (m + w * delay));
}

double LoopAnalysis::find_crossing(const std::function<double(double)>& gain, double level, const char* what) const {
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
  throw std::runtime_error(std::string("LoopAnalysis: ") + what);
}

double LoopAnalysis::crossover_hz(LoopModel model) const {
  return find_crossing([&](double f) { return std::abs(open_loop(f, model)); }, 1.0, "|L| never crosses 1");
}

double LoopAnalysis::phase_margin_deg(LoopModel model) const {
  const double phase = wrap_to_negative(std::arg(open_loop(crossover_hz(model), model)));
  return 180.0 + phase * 180.0 / std::numbers::pi;
}

double LoopAnalysis::closed_loop_cutoff_hz(LoopModel model) const {
  return find_crossing([&](double f) { return std::abs(complementary_sensitivity(f, model)); },
                       1.0 / std::sqrt(2.0), "|T| never falls below -3 dB");
}

double LoopAnalysis::transmissibility_peak_hz(LoopModel model) const {
  // On the scan grid, refined by golden-section search between its neighbours.
  const double top = 0.499 / law_.ts;
  const double ratio = std::pow(top / kLowestHz, 1.0 / (kScanPoints - 1));
  auto mag = [&](double f) { return std::abs(transmissibility(f, model)); };
  double best_f = kLowestHz, best = mag(kLowestHz);
  for (double f = kLowestHz * ratio; f <= top; f *= ratio) {
    if (const double v = mag(f); v > best) best = v, best_f = f;
  }
  double lo = std::max(kLowestHz, best_f / ratio), hi = std::min(top, best_f * ratio);
  constexpr double kGolden = 0.6180339887498949;
  for (int it = 0; it < 60; ++it) {
    const double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
    if (mag(a) > mag(b)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return 0.5 * (lo + hi);
}

double LoopAnalysis::transmissibility_cutoff_hz(LoopModel model) const {
  const double from = transmissibility_peak_hz(model);
  return find_crossing(
      [&](double f) { return f < from ? 1.0 : std::abs(transmissibility(f, model)); },
      1.0 / std::sqrt(2.0), "|x_f/x_b| never falls below -3 dB");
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
  // One sample of the code closed around the ZOH plant (setpoint and base at
  // 0). State: [x v | u[k-1] .. u[k-1-d] | i d[k-1] y[k-1] w1 w2 v_est[k-1]].
  const int d = plant_.output_delay_samples, line = d + 1, n = 2 + line + 6;
  const int iu = 2, ii = iu + line, id = ii + 1, iy = id + 1, iw = iy + 1, iv = iw + 2;
  using Row = Eigen::RowVectorXd;
  auto unit = [&](int j) { Row r = Row::Zero(n); r(j) = 1.0; return r; };
  const double m = plant_.inertia, alpha = velocity_alpha_, ts = law_.ts;
  const Row y = unit(0), dy = y - unit(iy);
  const Row deriv = law_.d_pole * unit(id) + law_.kd_n * dy;
  const Row vest = (1.0 - alpha) * unit(iv) + (alpha / ts) * dy;
  Row u = unit(ii) - law_.kp * y - deriv + plant_.compensated_stiffness * y + plant_.compensated_damping * vest;
  if (plant_.accel_measured && law_.ka > 0.0)
    u -= law_.ka * (law_.wa_c(0) * unit(iw) + law_.wa_c(1) * unit(iw + 1));
  const Row held = d == 0 ? u : unit(iu + d - 1);  // u[k-d]: held over [t_k, t_k+1]
  const Row accel = (unit(iu + d) - plant_.cable_stiffness * y - plant_.cable_damping * unit(1)) / m;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a.row(0) = plant_ad_(0, 0) * unit(0) + plant_ad_(0, 1) * unit(1) + plant_bd_(0) * held;
  a.row(1) = plant_ad_(1, 0) * unit(0) + plant_ad_(1, 1) * unit(1) + plant_bd_(1) * held;
  a.row(iu) = u;
  for (int j = 1; j < line; ++j) a.row(iu + j) = unit(iu + j - 1);
  a.row(ii) = unit(ii) - law_.ki_ts * y;
  a.row(id) = deriv;
  a.row(iy) = y;
  a.row(iw) = law_.wa_ad(0, 0) * unit(iw) + law_.wa_ad(0, 1) * unit(iw + 1) + law_.wa_bd(0) * accel;
  a.row(iw + 1) = law_.wa_ad(1, 0) * unit(iw) + law_.wa_ad(1, 1) * unit(iw + 1) + law_.wa_bd(1) * accel;
  if (plant_.compensated_damping > 0.0) a.row(iv) = vest;  // else unused: left at 0, not a mode at 1
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues().cwiseAbs().maxCoeff();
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
