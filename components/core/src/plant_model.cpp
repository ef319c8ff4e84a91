#include "mvip/core/plant_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace mvip::core {
namespace {

// End stops: stiff enough that a 0.1 m/s impact penetrates ~0.3 mm, soft enough
// that RK4 at 10 kHz resolves the bounce (omega h ~ 0.04). Damping ratio 0.3,
// compression only, so the stop pushes but never pulls.
constexpr double kStopStiffness = 1e6;       // N/m
constexpr double kStopDampingRatio = 0.3;
constexpr double kStopLeverArm = 0.1;        // m: rotational stop = linear stop at 0.1 m
constexpr std::size_t kContactCapacity = 256;
constexpr double kMinCosPitch = 1e-9;        // keeps Euler rates finite at theta = +/-90 deg

// `what` is a literal: a std::string parameter would allocate on every call,
// and advance() calls this at every step of the plant's loop thread.
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("PlantModel: ") + what);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

void validate(const PlatformConfig& c) {
  require(finite_positive(c.mass_kg), "mass_kg must be > 0");
  const Mat3& J = c.inertia_kgm2;
  require(J.allFinite() && (J - J.transpose()).norm() <= 1e-12 * J.norm(),
          "inertia_kgm2 must be symmetric");
  require(Eigen::LLT<Mat3>(J).info() == Eigen::Success, "inertia_kgm2 must be positive definite");
  require(finite_positive(c.truth.integrator_rate_hz), "truth.integrator_rate_hz must be > 0");
  require(c.truth.com_offset_m.allFinite(), "truth.com_offset_m must be finite");
  require(finite_positive(c.limits.current_limit_a), "limits.current_limit_a must be > 0");
  require(c.sensors.dac_bits >= 2 && c.sensors.dac_bits <= 30, "sensors.dac_bits must be 2..30");
  require(c.limits.stroke_m.minCoeff() > 0.0 && c.limits.stroke_m.allFinite(),
          "limits.stroke_m must be > 0");
  require(finite_positive(c.limits.rotation_limit_rad), "limits.rotation_limit_rad must be > 0");
  require(c.cable.stiffness.minCoeff() >= 0.0 && c.cable.stiffness.allFinite(),
          "cable.stiffness must be >= 0");
  require(c.cable.damping.minCoeff() >= 0.0 && c.cable.damping.allFinite(),
          "cable.damping must be >= 0");
  require(std::isfinite(c.gravity_mps2), "gravity_mps2 must be finite");
}

Mat3 rotation_of(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// XYZ Euler angles of R = Rx(psi) Ry(theta) Rz(phi) (eq. 12).
Vec3 euler_xyz(const Mat3& R) {
  const double theta = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  return {std::atan2(-R(1, 2), R(2, 2)), theta, std::atan2(-R(0, 1), R(0, 0))};
}

// Body rates from Euler rates: omega_F = T q_dot (eq. 15b with lambda read as gamma).
Vec3 body_rates(const Vec3& a, const Vec3& q_dot) {
  const double ct = std::cos(a[1]), st = std::sin(a[1]), cp = std::cos(a[2]), sp = std::sin(a[2]);
  return {ct * cp * q_dot[0] + sp * q_dot[1], -ct * sp * q_dot[0] + cp * q_dot[1],
          st * q_dot[0] + q_dot[2]};
}

// The inverse of eq. 15a in closed form, with the angles' sines and cosines
// read off R (eq. 12) instead of recomputed: c_theta = |R(0, 0:1)|.
Vec3 euler_rates(const Mat3& R, const Vec3& w) {
  const double ct = std::max(std::hypot(R(0, 0), R(0, 1)), kMinCosPitch);
  const double st = R(0, 2), cp = R(0, 0) / ct, sp = -R(0, 1) / ct;
  const double psi_dot = (cp * w[0] - sp * w[1]) / ct;
  return {psi_dot, sp * w[0] + cp * w[1], w[2] - st * psi_dot};
}

Mat3 rotation_xyz(const Vec3& a) {
  return (Eigen::AngleAxisd(a[0], Vec3::UnitX()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(a[2], Vec3::UnitZ()))
      .toRotationMatrix();
}

}  // namespace

struct PlantModel::Kinematics {
  StatorMotion stator;
  Mat3 R;
  Vec3 origin;     // floater frame origin, inertial
  Vec6 pose;       // relative [position; Euler angles]
  Vec6 rates;      // relative [velocity; Euler rates]
};

PlantModel::PlantModel(const PlatformConfig& config)
    : config_((validate(config), config)),
      field_(config),
      excitation_(std::make_unique<NoExcitation>()),
      inertia_inv_(config.inertia_kgm2.inverse()),
      gravity_(config.gravity_on ? Vec3(0.0, 0.0, -config.gravity_mps2) : Vec3::Zero()),
      h_(1.0 / config.truth.integrator_rate_hz) {
  contacts_.reserve(kContactCapacity);
  set_relative_state(Pose{});
}

// ---- inputs ----------------------------------------------------------------

void PlantModel::set_currents(const Vec8& commanded) {
  require(commanded.allFinite(), "set_currents: commanded currents must be finite");
  commanded_ = commanded;
  applied_ = applied_currents();
}

void PlantModel::set_coil_fault(int coil, const CoilFault& fault) {
  require(coil >= 0 && coil < kCoils, "set_coil_fault: coil index must be 0..7");
  require(std::isfinite(fault.stuck_current_a), "set_coil_fault: stuck_current_a must be finite");
  faults_[coil] = fault;
  applied_ = applied_currents();
}

// DAC: clamp at the current limit, then round to the 16-bit code; the top code
// is one LSB below +limit as on a two's-complement converter.
Vec8 PlantModel::applied_currents() const {
  const double limit = config_.limits.current_limit_a;
  const double half_codes = std::ldexp(1.0, config_.sensors.dac_bits - 1);
  const double lsb = limit / half_codes;
  Vec8 out;
  for (int i = 0; i < kCoils; ++i) {
    const double code = std::round(std::clamp(commanded_[i], -limit, limit) / lsb);
    out[i] = std::clamp(code, -half_codes, half_codes - 1.0) * lsb;
    if (faults_[i].kind == CoilFault::Kind::open) out[i] = 0.0;
    if (faults_[i].kind == CoilFault::Kind::stuck) out[i] = faults_[i].stuck_current_a;
  }
  return out;
}

void PlantModel::set_excitation(std::unique_ptr<StatorExcitation> excitation) {
  const PlantState s = state();
  excitation_ = excitation ? std::move(excitation) : std::make_unique<NoExcitation>();
  cached_step_ = ~std::uint64_t{0};
  if (locked_) {
    lock_to_stator();
  } else {
    set_relative_state(s.relative, s.relative_rates);
  }
}

void PlantModel::set_relative_state(const Pose& relative, const Vec6& rates) {
  require(relative.as_vector().allFinite() && rates.allFinite(),
          "set_relative_state: pose and rates must be finite");
  const StatorMotion st = excitation_->motion(steps_ * h_);
  const Mat3 R = rotation_xyz(relative.angles);
  const Vec3& c = config_.truth.com_offset_m;
  const Vec3 w = body_rates(relative.angles, rates.tail<3>());
  const Eigen::Quaterniond q(R);
  body_.p = st.position + relative.position + R * c;
  body_.v = st.velocity + rates.head<3>() + R * w.cross(c);
  body_.q = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  body_.w = w;
}

void PlantModel::set_absolute_state(const Vec3& p, const Vec3& v, const Eigen::Quaterniond& q,
                                    const Vec3& w) {
  require(p.allFinite() && v.allFinite() && w.allFinite() && q.coeffs().allFinite() &&
              q.norm() > 0.0,
          "set_absolute_state: state must be finite with a non-zero quaternion");
  const Eigen::Quaterniond n = q.normalized();
  body_ = Body{p, v, Eigen::Vector4d(n.w(), n.x(), n.y(), n.z()), w};
}

// ---- dynamics --------------------------------------------------------------

PlantModel::Kinematics PlantModel::kinematics(const StatorMotion& stator, const Body& b) const {
  Kinematics k;
  k.stator = stator;
  k.R = rotation_of(b.q);
  const Vec3& c = config_.truth.com_offset_m;
  k.origin = b.p - k.R * c;
  const Vec3 origin_velocity = b.v - k.R * b.w.cross(c);
  const Vec3 angles = euler_xyz(k.R);
  k.pose << k.origin - k.stator.position, angles;
  k.rates << origin_velocity - k.stator.velocity, euler_rates(k.R, b.w);
  return k;
}

// End stops as compression-only spring-dampers: [force at the origin; torque], S_B axes.
Vec6 PlantModel::stop_wrench(const Kinematics& k) const {
  const double m = config_.mass_kg;
  const double kr = kStopStiffness * kStopLeverArm * kStopLeverArm;
  const double jr = config_.inertia_kgm2.diagonal().maxCoeff();
  Vec6 w = Vec6::Zero();
  for (int j = 0; j < kDof; ++j) {
    const bool linear = j < 3;
    const double limit = linear ? config_.limits.stroke_m[j] : config_.limits.rotation_limit_rad;
    const double penetration = std::abs(k.pose[j]) - limit;
    if (penetration <= 0.0) continue;
    const double stiffness = linear ? kStopStiffness : kr;
    const double damping = 2.0 * kStopDampingRatio * std::sqrt(stiffness * (linear ? m : jr));
    const double dir = k.pose[j] > 0.0 ? 1.0 : -1.0;
    const double push = stiffness * penetration + damping * dir * k.rates[j];
    if (push > 0.0) w[j] = -dir * push;
  }
  return w;
}

PlantModel::Body PlantModel::derivative(const StatorMotion& stator, const Body& b) const {
  const Kinematics k = kinematics(stator, b);
  const Vec3& c = config_.truth.com_offset_m;
  const CoilWrench coils = field_.wrench(applied_, k.R, k.origin, c);
  // Cable (eq. 13 with the restoring sign) and stops act at the floater origin.
  const Vec6 at_origin = -config_.cable.stiffness.cwiseProduct(k.pose) -
                         config_.cable.damping.cwiseProduct(k.rates) + stop_wrench(k);
  const Vec3 force = coils.force + at_origin.head<3>() + config_.mass_kg * gravity_;
  const Vec3 torque_b = k.R.transpose() *
                        (coils.torque + at_origin.tail<3>() + (-k.R * c).cross(at_origin.head<3>()));
  const Eigen::Quaterniond q(b.q[0], b.q[1], b.q[2], b.q[3]);
  Body d;
  d.p = b.v;
  d.v = force / config_.mass_kg;
  // q_dot = 1/2 q (x) (0, w): scalar -v.w, vector s w + v x w.
  d.q << -0.5 * q.vec().dot(b.w), 0.5 * (q.w() * b.w + q.vec().cross(b.w));
  d.w = inertia_inv_ * (torque_b - b.w.cross(config_.inertia_kgm2 * b.w));
  return d;
}

const StatorMotion& PlantModel::stator_at_step(std::uint64_t step) {
  if (cached_step_ != step) {
    cached_stator_ = excitation_->motion(step * h_);
    cached_step_ = step;
  }
  return cached_stator_;
}

void PlantModel::step() {
  const double t = steps_ * h_;
  const auto along = [](const Body& b, const Body& d, double s) {
    return Body{b.p + s * d.p, b.v + s * d.v, b.q + s * d.q, b.w + s * d.w};
  };
  const StatorMotion start = stator_at_step(steps_);
  const StatorMotion middle = excitation_->motion(t + 0.5 * h_);
  const StatorMotion& end = stator_at_step(steps_ + 1);
  const Body k1 = derivative(start, body_);
  const Body k2 = derivative(middle, along(body_, k1, 0.5 * h_));
  const Body k3 = derivative(middle, along(body_, k2, 0.5 * h_));
  const Body k4 = derivative(end, along(body_, k3, h_));
  const double s = h_ / 6.0;
  body_.p += s * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
  body_.v += s * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  body_.q += s * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
  body_.q.normalize();  // RK4 drifts off the unit sphere at O(h^5) per step
  body_.w += s * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
  ++steps_;
}

void PlantModel::lock_to_stator() { set_relative_state(Pose{}, Vec6::Zero()); }

void PlantModel::step_locked() {
  ++steps_;
  lock_to_stator();
}

void PlantModel::detect_contacts(const StatorMotion& stator) {
  const Kinematics k = kinematics(stator, body_);
  for (int j = 0; j < kDof; ++j) {
    const double limit = j < 3 ? config_.limits.stroke_m[j] : config_.limits.rotation_limit_rad;
    const double penetration = std::abs(k.pose[j]) - limit;
    if (penetration < 0.0) {
      in_contact_.reset(j);
      continue;
    }
    if (in_contact_.test(j)) continue;
    in_contact_.set(j);
    last_contact_ = ContactEvent{steps_ * h_, j, penetration, k.pose[j] > 0.0 ? 1 : -1};
    if (contacts_.size() < kContactCapacity) {
      contacts_.push_back(*last_contact_);
    } else {
      ++dropped_contacts_;
    }
  }
}

void PlantModel::advance(double dt) {
  require(std::isfinite(dt) && dt >= 0.0, "advance: dt_s must be finite and >= 0");
  pending_s_ += dt;
  // Tolerate round-off so that advance(0.0005) at 10 kHz is exactly 5 substeps.
  const double tolerance = 1e-9 * h_;
  while (pending_s_ >= h_ - tolerance) {
    pending_s_ -= h_;
    if (locked_) {
      step_locked();
    } else {
      step();
      detect_contacts(stator_at_step(steps_));
    }
  }
  pending_s_ = std::max(pending_s_, 0.0);
}

// ---- outputs ---------------------------------------------------------------

PlantState PlantModel::state() const {
  const double t = steps_ * h_;
  const StatorMotion stator =
      cached_step_ == steps_ ? cached_stator_ : excitation_->motion(t);
  const Kinematics k = kinematics(stator, body_);
  PlantState s;
  s.time_s = t;
  s.com_position_m = body_.p;
  s.com_velocity_mps = body_.v;
  s.com_acceleration_mps2 = locked_ ? k.stator.acceleration : derivative(stator, body_).v;
  s.orientation = Eigen::Quaterniond(body_.q[0], body_.q[1], body_.q[2], body_.q[3]);
  s.angular_velocity_body_radps = body_.w;
  s.stator = k.stator;
  s.relative = Pose::from_vector(k.pose);
  s.relative_rates = k.rates;
  s.applied_currents_a = applied_;
  s.locked = locked_;
  s.in_contact = in_contact_;
  s.last_contact = last_contact_;
  return s;
}

std::vector<ContactEvent> PlantModel::take_contacts() {
  std::vector<ContactEvent> out = contacts_;
  contacts_.clear();
  return out;
}

void PlantModel::engage_lock() {
  locked_ = true;
  in_contact_.reset();
  lock_to_stator();
}

void PlantModel::release_lock() { locked_ = false; }

double PlantModel::electrical_power_w() const {
  return kCoilResistanceOhm * applied_.squaredNorm();
}

}  // namespace mvip::core
