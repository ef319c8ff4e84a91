#include "mvip/core/stator_excitation.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace mvip::core {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kWorstCaseAmplitude = 0.1 * 9.81;  // 0.1 g (section 2.2)
constexpr double kWorstCaseFrequency = 3.0;         // Hz

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("stator excitation: " + what);
}

void require_positive(double v, const char* name) {
  require(std::isfinite(v) && v > 0.0, std::string(name) + " must be finite and > 0");
}

void require_non_negative(double v, const char* name) {
  require(std::isfinite(v) && v >= 0.0, std::string(name) + " must be finite and >= 0");
}

void require_axis(Axis axis) {
  require(axis == kX || axis == kY || axis == kZ, "axis must be x, y or z (translations only)");
}

// Motion along one axis from scalar (x, v, a).
StatorMotion along(Axis axis, double x, double v, double a) {
  StatorMotion m;
  m.position[axis] = x;
  m.velocity[axis] = v;
  m.acceleration[axis] = a;
  return m;
}

const char* axis_name(Axis a) { return a == kX ? "x" : (a == kY ? "y" : "z"); }

// Uniform [0, 1) from 53 random bits: same stream on every standard library.
double unit_uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

}  // namespace

StatorMotion NoExcitation::motion(double) const { return StatorMotion{}; }

SineExcitation::SineExcitation(Axis axis, double amplitude_mps2, double frequency_hz)
    : axis_(axis), amplitude_(amplitude_mps2), omega_(kTwoPi * frequency_hz) {
  require_axis(axis);
  require_non_negative(amplitude_mps2, "amplitude_mps2");
  require_positive(frequency_hz, "frequency_hz");
}

StatorMotion SineExcitation::motion(double t) const {
  const double s = std::sin(omega_ * t);
  const double c = std::cos(omega_ * t);
  return along(axis_, -amplitude_ * s / (omega_ * omega_), -amplitude_ * c / omega_,
               amplitude_ * s);
}

std::string SineExcitation::describe() const {
  std::ostringstream o;
  o << "sine:" << axis_name(axis_) << ':' << amplitude_ << ':' << omega_ / kTwoPi;
  return o.str();
}

LogSweepExcitation::LogSweepExcitation(Axis axis, double amplitude_mps2, double f0_hz,
                                       double f1_hz, double duration_s)
    : axis_(axis),
      amplitude_(amplitude_mps2),
      omega0_(kTwoPi * f0_hz),
      omega1_(kTwoPi * f1_hz),
      duration_(duration_s),
      rate_(0.0) {
  require_axis(axis);
  require_non_negative(amplitude_mps2, "amplitude_mps2");
  require_positive(f0_hz, "f0_hz");
  require_positive(f1_hz, "f1_hz");
  require_positive(duration_s, "duration_s");
  rate_ = std::log(f1_hz / f0_hz) / duration_s;
}

// x = -A sin(phi) u^2 with u = 1/omega, omega = omega0 e^(lambda t), u' = -lambda u:
// v = -A (u cos(phi) - 2 lambda u^2 sin(phi))
// a = A (sin(phi) + 3 lambda u cos(phi) - 4 lambda^2 u^2 sin(phi)).
StatorMotion LogSweepExcitation::motion(double t) const {
  const double ts = std::min(t, duration_);
  const double omega = omega0_ * std::exp(rate_ * ts);
  const double sweep_phase =
      rate_ == 0.0 ? omega0_ * ts : (omega - omega0_) / rate_;  // integral of omega
  const double phi = sweep_phase + omega1_ * std::max(0.0, t - duration_);
  const double lambda = t < duration_ ? rate_ : 0.0;  // the frequency holds after the sweep
  const double u = 1.0 / omega;
  const double s = std::sin(phi);
  const double c = std::cos(phi);
  const double A = amplitude_;
  return along(axis_, -A * s * u * u, -A * (u * c - 2.0 * lambda * u * u * s),
               A * (s + 3.0 * lambda * u * c - 4.0 * lambda * lambda * u * u * s));
}

std::string LogSweepExcitation::describe() const {
  std::ostringstream o;
  o << "sweep:" << axis_name(axis_) << ':' << amplitude_ << ':' << omega0_ / kTwoPi << ':'
    << omega1_ / kTwoPi << ':' << duration_;
  return o.str();
}

ImpulseExcitation::ImpulseExcitation(Axis axis, double peak_mps2, double interval_s,
                                     double width_s)
    : axis_(axis), peak_(peak_mps2), interval_(interval_s), width_(width_s) {
  require_axis(axis);
  require_non_negative(peak_mps2, "peak_mps2");
  require_positive(interval_s, "interval_s");
  require_positive(width_s, "width_s");
  require(width_s <= interval_s, "width_s must not exceed interval_s");
}

// Pulse j (sign s_j) started tau ago contributes, during the pulse,
//   a = s A sin(pi tau / w), v = s A w/pi (1 - cos), x = s A w/pi (tau - w/pi sin),
// and afterwards v = s dv, x = s dv (tau - w/2) with dv = 2 A w / pi. With signs
// + - - + the four contributions cancel after a full cycle, so the motion is
// periodic with period 4 * interval and only one cycle needs summing.
StatorMotion ImpulseExcitation::motion(double t) const {
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const double w = width_;
  const double dv = 2.0 * peak_ * w / std::numbers::pi;
  const double tau_cycle = std::fmod(std::max(t, 0.0), 4.0 * interval_);
  double x = 0.0, v = 0.0, a = 0.0;
  for (int j = 0; j < 4; ++j) {
    const double tau = tau_cycle - j * interval_;
    if (tau < 0.0) break;
    const double s = kSign[j];
    if (tau < w) {
      const double arg = std::numbers::pi * tau / w;
      a += s * peak_ * std::sin(arg);
      v += s * peak_ * w / std::numbers::pi * (1.0 - std::cos(arg));
      x += s * peak_ * w / std::numbers::pi * (tau - w / std::numbers::pi * std::sin(arg));
    } else {
      v += s * dv;
      x += s * dv * (tau - 0.5 * w);
    }
  }
  return along(axis_, x, v, a);
}

std::string ImpulseExcitation::describe() const {
  std::ostringstream o;
  o << "impulse:" << axis_name(axis_) << ':' << peak_ << ':' << interval_ << ':' << width_;
  return o.str();
}

RandomExcitation::RandomExcitation(Axis axis, double rms_mps2, double f_lo_hz, double f_hi_hz,
                                   std::uint64_t seed)
    : axis_(axis), rms_(rms_mps2), f_lo_(f_lo_hz), f_hi_(f_hi_hz), seed_(seed) {
  require_axis(axis);
  require_non_negative(rms_mps2, "rms_mps2");
  require_positive(f_lo_hz, "f_lo_hz");
  require_positive(f_hi_hz, "f_hi_hz");
  require(f_hi_hz >= f_lo_hz, "f_hi_hz must be >= f_lo_hz");
  std::mt19937_64 gen(seed);
  omega_.resize(kTones);
  phase_.resize(kTones);
  for (int k = 0; k < kTones; ++k) {
    omega_[k] = kTwoPi * f_lo_hz * std::pow(f_hi_hz / f_lo_hz, unit_uniform(gen));
    phase_[k] = kTwoPi * unit_uniform(gen);
  }
  // Each tone has mean square amp^2 / 2; kTones of them give rms^2.
  tone_amplitude_ = rms_mps2 * std::sqrt(2.0 / kTones);
}

StatorMotion RandomExcitation::motion(double t) const {
  double x = 0.0, v = 0.0, a = 0.0;
  for (int k = 0; k < kTones; ++k) {
    const double w = omega_[k];
    const double s = std::sin(w * t + phase_[k]);
    const double c = std::cos(w * t + phase_[k]);
    a += s;
    v -= c / w;
    x -= s / (w * w);
  }
  return along(axis_, tone_amplitude_ * x, tone_amplitude_ * v, tone_amplitude_ * a);
}

std::string RandomExcitation::describe() const {
  std::ostringstream o;
  o << "random:" << axis_name(axis_) << ':' << rms_ << ':' << f_lo_ << ':' << f_hi_ << ':'
    << seed_;
  return o.str();
}

std::unique_ptr<StatorExcitation> worst_case_excitation(Axis axis) {
  return std::make_unique<SineExcitation>(axis, kWorstCaseAmplitude, kWorstCaseFrequency);
}

// ---- textual specs -------------------------------------------------------

namespace {

struct SpecFields {
  std::string spec;
  std::vector<std::string> fields;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("excitation spec '" + spec + "': " + what);
  }

  void expect_count(std::size_t lo, std::size_t hi, const char* usage) const {
    if (fields.size() < lo || fields.size() > hi) fail(std::string("expected ") + usage);
  }

  Axis axis(std::size_t i) const {
    const std::string& f = fields[i];
    if (f == "x") return kX;
    if (f == "y") return kY;
    if (f == "z") return kZ;
    fail("axis '" + f + "' must be x, y or z");
  }

  double number(std::size_t i, const char* name) const {
    const std::string& f = fields[i];
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc{} || end != f.data() + f.size() || !std::isfinite(v)) {
      fail(std::string(name) + " '" + f + "' is not a finite number");
    }
    return v;
  }

  // "f1,f2,...": each a finite number (positivity is the constructor's check).
  std::vector<double> frequency_list(std::size_t i) const {
    std::vector<double> out;
    const std::string& f = fields[i];
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = f.find(',', start);
      const SpecFields one{spec, {f.substr(start, comma == std::string::npos ? comma : comma - start)}};
      try {
        out.push_back(one.number(0, "frequency"));
      } catch (const std::invalid_argument&) {
        fail("frequency " + std::to_string(out.size() + 1) + " '" + one.fields[0] + "' is not a finite number");
      }
      if (comma == std::string::npos) return out;
      start = comma + 1;
    }
  }

  std::uint64_t seed(std::size_t i) const {
    const std::string& f = fields[i];
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc{} || end != f.data() + f.size()) {
      fail("seed '" + f + "' is not a non-negative integer");
    }
    return v;
  }
};

SpecFields split_spec(std::string_view spec) {
  SpecFields s{std::string(spec), {}};
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = spec.find(':', start);
    s.fields.emplace_back(spec.substr(start, colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  return s;
}

// Constructor errors (e.g. a negative frequency) are re-thrown with the spec.
template <typename Build>
std::unique_ptr<StatorExcitation> build(const SpecFields& s, Build&& b) {
  try {
    return b();
  } catch (const std::invalid_argument& e) {
    s.fail(e.what());
  }
}

}  // namespace

std::unique_ptr<StatorExcitation> make_excitation(std::string_view spec) {
  if (const auto at = spec.rfind('@'); at != std::string_view::npos) {
    const SpecFields onset{std::string(spec), {std::string(spec.substr(at + 1))}};
    const double onset_s = onset.number(0, "onset_s");
    return build(onset, [&] { return std::make_unique<DelayedExcitation>(make_excitation(spec.substr(0, at)), onset_s); });
  }
  const SpecFields s = split_spec(spec);
  const std::string& kind = s.fields[0];
  if (kind == "none") {
    s.expect_count(1, 1, "'none' with no parameters");
    return std::make_unique<NoExcitation>();
  }
  if (kind == "sine") {
    s.expect_count(4, 4, "sine:<axis>:<amplitude_mps2>:<frequency_hz>");
    return build(s, [&] {
      return std::make_unique<SineExcitation>(s.axis(1), s.number(2, "amplitude_mps2"),
                                              s.number(3, "frequency_hz"));
    });
  }
  if (kind == "sweep") {
    s.expect_count(6, 6, "sweep:<axis>:<amplitude_mps2>:<f0_hz>:<f1_hz>:<duration_s>");
    return build(s, [&] {
      return std::make_unique<LogSweepExcitation>(
          s.axis(1), s.number(2, "amplitude_mps2"), s.number(3, "f0_hz"),
          s.number(4, "f1_hz"), s.number(5, "duration_s"));
    });
  }
  if (kind == "worst-case") {
    s.expect_count(1, 2, "worst-case[:<axis>]");
    return worst_case_excitation(s.fields.size() == 2 ? s.axis(1) : kX);
  }
  if (kind == "impulse") {
    s.expect_count(4, 5, "impulse:<axis>:<peak_mps2>:<interval_s>[:<width_s>]");
    return build(s, [&] {
      const double width = s.fields.size() == 5 ? s.number(4, "width_s") : 0.1;
      return std::make_unique<ImpulseExcitation>(s.axis(1), s.number(2, "peak_mps2"),
                                                 s.number(3, "interval_s"), width);
    });
  }
  if (kind == "random") {
    s.expect_count(5, 6, "random:<axis>:<rms_mps2>:<f_lo_hz>:<f_hi_hz>[:<seed>]");
    return build(s, [&] {
      const std::uint64_t seed = s.fields.size() == 6 ? s.seed(5) : 1;
      return std::make_unique<RandomExcitation>(s.axis(1), s.number(2, "rms_mps2"),
                                                s.number(3, "f_lo_hz"), s.number(4, "f_hi_hz"),
                                                seed);
    });
  }
  if (kind == "tones") {
    s.expect_count(5, 5, "tones:<axis>:<max_displacement_m>:<max_accel_mps2>:<f1>,<f2>,...");
    return build(s, [&] {
      return std::make_unique<MultiToneExcitation>(s.axis(1), s.number(2, "max_displacement_m"),
                                                   s.number(3, "max_accel_mps2"), s.frequency_list(4));
    });
  }
  s.fail("unknown kind '" + kind + "' (expected none, sine, sweep, worst-case, impulse, random, tones)");
}

}  // namespace mvip::core
