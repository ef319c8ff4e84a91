// The physics the simulator runs in place of the hardware: the floater as a
// 6-DOF rigid body (Newton in the inertial frame, Euler in the body frame)
// driven by the true coil forces, the umbilical cable, optional gravity and
// the mechanical end stops, inside a stator that moves with a StatorExcitation.
// Fixed-step RK4 at truth.integrator_rate_hz. See docs/algorithms/plant.md.
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "mvip/core/platform_config.hpp"
#include "mvip/core/stator_excitation.hpp"
#include "mvip/core/true_force_field.hpp"
#include "mvip/core/types.hpp"

namespace mvip::core {

// Table 2: 6.85 W of heat per coil at the 2 A current limit -> R = 6.85 / 2^2.
inline constexpr double kCoilResistanceOhm = 6.85 / (2.0 * 2.0);

struct CoilFault {
  enum class Kind { none, open, stuck };
  Kind kind = Kind::none;
  double stuck_current_a = 0.0;  // the current that flows whatever is commanded (stuck)

  static CoilFault none() { return {}; }
  static CoilFault open() { return {Kind::open, 0.0}; }
  static CoilFault stuck(double current_a) { return {Kind::stuck, current_a}; }
};

// The floater touched an end stop: raised once when an axis enters contact.
struct ContactEvent {
  double time_s = 0.0;
  int axis = 0;               // Axis index [x y z rx ry rz]
  double penetration = 0.0;   // m or rad beyond the limit (> 0), at detection
  int direction = 0;          // +1 hit the positive stop, -1 the negative one
};

// Absolute state of the floater (inertial frame; its CoM) and its relative
// pose with respect to the stator (the floater frame origin, as the PSDs see it).
struct PlantState {
  double time_s = 0.0;
  Vec3 com_position_m = Vec3::Zero();        // inertial
  Vec3 com_velocity_mps = Vec3::Zero();      // inertial
  Vec3 com_acceleration_mps2 = Vec3::Zero(); // coordinate acceleration incl. gravity
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // S_F -> inertial (= S_B axes)
  Vec3 angular_velocity_body_radps = Vec3::Zero();                  // in S_F
  StatorMotion stator{};
  Pose relative{};                  // floater origin w.r.t. the stator, XYZ Euler angles
  Vec6 relative_rates = Vec6::Zero();  // [d/dt position (S_B axes), d/dt Euler angles]
  Vec8 applied_currents_a = Vec8::Zero();  // after DAC, clamp and coil faults
  bool locked = false;
  std::bitset<kDof> in_contact{};
  std::optional<ContactEvent> last_contact{};
};

class PlantModel {
 public:
  // Floater centred and at rest relative to the stator (excitation none).
  // Throws std::invalid_argument on a non-physical config (naming the field).
  explicit PlantModel(const PlatformConfig& config);

  // Commanded coil currents (A), held until the next call (zero-order hold of the
  // DAC): clamped to +/- current_limit_a, then quantised to dac_bits. Throws on NaN/inf.
  void set_currents(const Vec8& commanded_a);
  // coil is 0-based. Throws on a bad index or a non-finite stuck current.
  void set_coil_fault(int coil, const CoilFault& fault);
  // Replaces the stator motion; the floater keeps its pose and rates relative to
  // the stator (so it starts co-moving with it). Null -> none.
  void set_excitation(std::unique_ptr<StatorExcitation> excitation);
  // Places the floater at `relative` pose with relative `rates` ([v, Euler rates]).
  void set_relative_state(const Pose& relative, const Vec6& rates = Vec6::Zero());
  // Sets the absolute rigid-body state (CoM position/velocity, orientation, body rates).
  void set_absolute_state(const Vec3& com_position, const Vec3& com_velocity,
                          const Eigen::Quaterniond& orientation, const Vec3& body_rates);

  // Integrates as many whole RK4 substeps as fit in the accumulated time
  // (remainders carry to the next call). Throws on negative or non-finite dt.
  void advance(double dt_s);

  PlantState state() const;
  std::vector<ContactEvent> take_contacts();
  std::size_t dropped_contacts() const { return dropped_contacts_; }

  // Mechanical lock: clamps the floater to the stator at the centre (it then
  // moves rigidly with the stator); release frees it from there at rest relative.
  void engage_lock();
  void release_lock();

  // I^2 R of the currents that actually flow, W.
  double electrical_power_w() const;
  double substep_s() const { return h_; }
  const TrueForceField& force_field() const { return field_; }

 private:
  struct Body {
    Vec3 p = Vec3::Zero();  // CoM, inertial
    Vec3 v = Vec3::Zero();
    Eigen::Vector4d q{1.0, 0.0, 0.0, 0.0};  // w x y z
    Vec3 w = Vec3::Zero();                  // body rates
  };
  struct Kinematics;  // relative pose and rates of one Body at time t

  Body derivative(const StatorMotion& stator, const Body& b) const;
  Kinematics kinematics(const StatorMotion& stator, const Body& b) const;
  Vec6 stop_wrench(const Kinematics& k) const;
  // RK4 needs the stator at t, t + h/2 and t + h; t + h is the next step's t.
  const StatorMotion& stator_at_step(std::uint64_t step);
  void step();
  void step_locked();
  void detect_contacts(const StatorMotion& stator);
  void lock_to_stator();
  Vec8 applied_currents() const;

  PlatformConfig config_;
  TrueForceField field_;
  std::unique_ptr<StatorExcitation> excitation_;
  Mat3 inertia_inv_;
  Vec3 gravity_;
  double h_;
  double pending_s_ = 0.0;
  std::uint64_t steps_ = 0;
  Body body_{};
  StatorMotion cached_stator_{};
  std::uint64_t cached_step_ = ~std::uint64_t{0};
  Vec8 commanded_ = Vec8::Zero();
  std::array<CoilFault, kCoils> faults_{};
  Vec8 applied_ = Vec8::Zero();
  bool locked_ = false;
  std::bitset<kDof> in_contact_{};
  std::optional<ContactEvent> last_contact_{};
  std::vector<ContactEvent> contacts_;
  std::size_t dropped_contacts_ = 0;
};

}  // namespace mvip::core
