#include "mvip/core/plant_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "mvip/core/actuation_matrix.hpp"

using namespace mvip::core;

namespace {

// No cable, no gravity, stops out of reach: a free rigid body.
PlatformConfig free_config() {
  PlatformConfig c;
  c.limits.stroke_m = Vec3::Constant(1e3);
  c.limits.rotation_limit_rad = 10.0;
  return c;
}

void run(PlantModel& plant, double seconds) {
  const int periods = static_cast<int>(std::lround(seconds / 0.0005));
  for (int i = 0; i < periods; ++i) plant.advance(0.0005);
}

double centre_force_per_ampere(const PlatformConfig& c, int coil) {
  return c.truth.force_scale * c.force_constant_npa * (1.0 + 0.015 * std::sin(1.7 * (coil + 1)));
}

Vec8 unit_current(int coil) {
  Vec8 i = Vec8::Zero();
  i[coil] = 1.0;
  return i;
}

template <typename F>
void expect_error_naming(F&& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "expected an error naming " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(PlantModel, FreeTumbleConservesEnergyAndMomentum) {
  PlatformConfig c = free_config();
  c.inertia_kgm2 << 0.060, 0.004, -0.003, 0.004, 0.075, 0.005, -0.003, 0.005, 0.090;
  PlantModel plant(c);
  const Vec3 p0(0.01, -0.02, 0.03), v0(0.01, -0.02, 0.005), w0(1.5, -0.7, 2.3);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  plant.set_absolute_state(p0, v0, q0, w0);
  const auto energy = [&](const PlantState& s) {
    const Vec3& w = s.angular_velocity_body_radps;
    return 0.5 * c.mass_kg * s.com_velocity_mps.squaredNorm() + 0.5 * w.dot(c.inertia_kgm2 * w);
  };
  const auto momentum = [&](const PlantState& s) {
    return Vec3(s.orientation.toRotationMatrix() * c.inertia_kgm2 * s.angular_velocity_body_radps);
  };
  const PlantState s0 = plant.state();
  run(plant, 10.0);
  const PlantState s1 = plant.state();
  EXPECT_NEAR(s1.time_s, 10.0, 1e-9);
  EXPECT_NEAR(energy(s1), energy(s0), 1e-9 * energy(s0));
  EXPECT_LT((momentum(s1) - momentum(s0)).norm(), 1e-9 * momentum(s0).norm());
  EXPECT_LT((s1.com_velocity_mps - v0).norm(), 1e-12);
  EXPECT_LT((s1.com_position_m - (p0 + 10.0 * v0)).norm(), 1e-10);
  EXPECT_NEAR(s1.orientation.norm(), 1.0, 1e-12);
  EXPECT_GT((s1.angular_velocity_body_radps - w0).norm(), 0.1);  // it really tumbled
}

TEST(PlantModel, ConstantForceGivesTheAnalyticParabola) {
  PlatformConfig c = free_config();
  c.gravity_on = true;
  PlantModel plant(c);
  plant.set_relative_state(Pose{}, (Vec6() << 0.01, 0, 0.2, 0, 0, 0).finished());
  for (double t = 0.1; t <= 1.0 + 1e-9; t += 0.1) {
    run(plant, 0.1);
    const PlantState s = plant.state();
    EXPECT_NEAR(s.relative.position.z(), 0.2 * t - 0.5 * 9.81 * t * t, 1e-10) << t;
    EXPECT_NEAR(s.relative.position.x(), 0.01 * t, 1e-12);
    EXPECT_NEAR(s.com_acceleration_mps2.z(), -9.81, 1e-12);
  }
}

TEST(PlantModel, CableAloneOscillatesAtSqrtKOverM) {
  PlatformConfig c = free_config();
  c.cable.stiffness[kX] = 800.0;  // omega = sqrt(800 / 8) = 10 rad/s
  c.inertia_kgm2 = Vec3(0.06, 0.062, 0.085).asDiagonal();
  c.cable.stiffness[kRz] = 0.085 * 36.0;  // omega = 6 rad/s about a principal axis
  PlantModel plant(c);
  Pose start;
  start.position.x() = 1e-3;
  start.angles.z() = 2e-3;
  plant.set_relative_state(start);
  for (int k = 1; k <= 30; ++k) {
    run(plant, 0.1);
    const double t = 0.1 * k;
    EXPECT_NEAR(plant.state().relative.position.x(), 1e-3 * std::cos(10.0 * t), 1e-10) << t;
    EXPECT_NEAR(plant.state().relative.angles.z(), 2e-3 * std::cos(6.0 * t), 1e-10) << t;
  }
}

TEST(PlantModel, CoilWrenchesAreTheActuationMatrixColumnsAtTheCentre) {
  const PlatformConfig c;
  const TrueForceField field(c);
  const Mat68 ck = actuation_matrix(c.l1_m, c.l2_m);
  for (int i = 0; i < kCoils; ++i) {
    const CoilWrench w = field.wrench(unit_current(i), Mat3::Identity(), Vec3::Zero(), Vec3::Zero());
    const double q = centre_force_per_ampere(c, i);
    EXPECT_NEAR(q / (0.92 * c.force_constant_npa), 1.0, 0.0151) << "coil " << i + 1;
    Vec6 wrench;
    wrench << w.force, w.torque;
    EXPECT_LT((wrench / q - ck.col(i)).norm(), 1e-12) << "coil " << i + 1;
  }
}

TEST(PlantModel, CoilCurrentAcceleratesTheFloaterAlongItsColumn) {
  const PlatformConfig c;
  PlantModel plant(c);
  plant.set_currents(unit_current(1));  // coil 2: +z
  const Vec3 a = plant.state().com_acceleration_mps2;
  EXPECT_NEAR(a.z() * c.mass_kg, centre_force_per_ampere(c, 1), 1e-12);
  EXPECT_NEAR(a.head<2>().norm(), 0.0, 1e-15);
}

TEST(PlantModel, TrueFieldUsesTheTruthConfig) {
  PlatformConfig c;
  const TrueForceField nominal(c);
  const double k = c.force_constant_npa, s1 = 0.015 * std::sin(1.7);
  EXPECT_NEAR(nominal.force_per_ampere(0, 0.005, 0.0),
              0.92 * k * ((1 + s1) * (1 - 0.06) - 2e7 * std::pow(0.005, 4)), 1e-12);
  EXPECT_GT(nominal.force_per_ampere(0, 0.0, 0.003), nominal.force_per_ampere(0, 0.0, 0.0));
  EXPECT_LT(nominal.force_per_ampere(0, 0.003, 0.0), nominal.force_per_ampere(0, 0.0, 0.0));
  c.truth.force_scale = 1.0;
  c.truth.field_variation = 0.0;
  const TrueForceField flat(c);
  EXPECT_NEAR(flat.force_per_ampere(0, 0.005, 0.004), k * (1 + s1), 1e-12);
}

TEST(PlantModel, YokePositionFollowsTheRigidMotion) {
  const PlatformConfig c;
  const TrueForceField field(c);
  const Eigen::Vector2d shifted = field.yoke_position(2, Mat3::Identity(), Vec3(1e-3, 0, 0));
  EXPECT_NEAR(shifted[0], 0.0, 1e-15);  // coil 3 pushes along y ...
  EXPECT_NEAR(shifted[1], 1e-3, 1e-15);  // ... and x is across its gap
  const Mat3 yaw = Eigen::AngleAxisd(0.01, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(field.yoke_position(0, yaw, Vec3::Zero())[0], -c.l1_m * std::sin(0.01), 1e-15);
}

TEST(PlantModel, OffsetCentreOfMassAddsLeverArm) {
  PlatformConfig c;
  const TrueForceField field(c);
  const Vec3 com(0, 0, 0.01);
  const CoilWrench w = field.wrench(unit_current(0), Mat3::Identity(), Vec3::Zero(), com);
  const double f = centre_force_per_ampere(c, 0);
  EXPECT_NEAR(w.torque.y(), -0.01 * f, 1e-12);
  EXPECT_NEAR(w.torque.z(), -c.l1_m * f, 1e-12);
}

TEST(PlantModel, OpenCoilGivesNoForceAndStuckCoilDrivesItsCurrent) {
  const PlatformConfig c;
  PlantModel plant(c);
  plant.set_coil_fault(0, CoilFault::open());
  plant.set_currents(unit_current(0));
  EXPECT_EQ(plant.state().com_acceleration_mps2.norm(), 0.0);
  EXPECT_EQ(plant.electrical_power_w(), 0.0);
  plant.set_coil_fault(2, CoilFault::stuck(0.5));
  EXPECT_NEAR(plant.state().com_acceleration_mps2.y() * c.mass_kg,
              0.5 * centre_force_per_ampere(c, 2), 1e-12);
  plant.set_coil_fault(0, CoilFault::none());
  EXPECT_EQ(plant.state().applied_currents_a[0], 1.0);
}

TEST(PlantModel, CurrentsAreClampedAndQuantisedByTheDac) {
  PlantModel plant{PlatformConfig{}};
  const double lsb = 2.0 * 2.0 / 65536.0;
  Vec8 cmd = Vec8::Zero();
  cmd << 3.0, -3.0, 0.1234567, 0, 0, 0, 0, 0;
  plant.set_currents(cmd);
  const Vec8 i = plant.state().applied_currents_a;
  EXPECT_EQ(i[0], 2.0 - lsb);
  EXPECT_EQ(i[1], -2.0);
  EXPECT_NEAR(i[2], 0.1234567, lsb / 2);
  EXPECT_EQ(std::round(i[2] / lsb) * lsb, i[2]);
}

TEST(PlantModel, PowerIsISquaredROfTheFlowingCurrents) {
  PlantModel plant{PlatformConfig{}};
  plant.set_currents(Vec8::Constant(1.0));
  EXPECT_NEAR(plant.electrical_power_w(), 8 * 6.85 / 4.0, 1e-12);
}

TEST(PlantModel, ReachingTheStrokeRaisesOneContactAndBouncesBack) {
  PlantModel plant{PlatformConfig{}};  // stroke x = 5 mm
  plant.set_relative_state(Pose{}, (Vec6() << 0.05, 0, 0, 0, 0, 0).finished());
  run(plant, 0.095);
  EXPECT_TRUE(plant.take_contacts().empty());
  run(plant, 0.1);
  const auto contacts = plant.take_contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].axis, kX);
  EXPECT_EQ(contacts[0].direction, 1);
  EXPECT_NEAR(contacts[0].time_s, 0.1, 2e-4);  // within a substep or two
  EXPECT_GE(contacts[0].penetration, 0.0);
  EXPECT_LT(contacts[0].penetration, 0.05 * 1e-4);
  const PlantState s = plant.state();
  EXPECT_LT(s.relative_rates[kX], -0.01);  // a spring-damper stop, not a clamp
  ASSERT_TRUE(s.last_contact.has_value());
  EXPECT_EQ(s.last_contact->axis, kX);
  EXPECT_TRUE(plant.take_contacts().empty());
}

TEST(PlantModel, ReachingTheRotationLimitRaisesAContact) {
  PlantModel plant{PlatformConfig{}};
  plant.set_relative_state(Pose{}, (Vec6() << 0, 0, 0, 0, 0, -0.5).finished());
  run(plant, 0.25);
  const auto contacts = plant.take_contacts();
  ASSERT_FALSE(contacts.empty());
  EXPECT_EQ(contacts[0].axis, kRz);
  EXPECT_EQ(contacts[0].direction, -1);
  EXPECT_NEAR(contacts[0].time_s, 0.2, 2e-3);
}

TEST(PlantModel, FreeFloaterStaysInertialWhileTheStatorShakes) {
  PlantModel plant(free_config());
  plant.set_excitation(make_excitation("worst-case:x"));
  const PlantState s0 = plant.state();
  EXPECT_LT(s0.relative_rates.norm(), 1e-15);  // starts co-moving
  run(plant, 1.3);
  const PlantState s = plant.state();
  const double v0 = s0.stator.velocity.x();
  EXPECT_NEAR(s.relative.position.x(), v0 * 1.3 - s.stator.position.x(), 1e-12);
}

TEST(PlantModel, LockHoldsTheFloaterAtTheCentreOfTheMovingStator) {
  PlatformConfig c;
  c.gravity_on = true;
  PlantModel plant(c);
  plant.set_excitation(make_excitation("sine:y:0.2:5"));
  plant.engage_lock();
  run(plant, 0.37);
  PlantState s = plant.state();
  EXPECT_TRUE(s.locked);
  EXPECT_LT(s.relative.as_vector().norm(), 1e-15);
  EXPECT_EQ(s.com_acceleration_mps2, s.stator.acceleration);
  plant.release_lock();
  run(plant, 0.01);
  s = plant.state();
  EXPECT_FALSE(s.locked);
  EXPECT_NEAR(s.relative.position.z(), -0.5 * 9.81 * 0.01 * 0.01, 1e-9);  // falls once free
}

TEST(PlantModel, RelativeStateRoundTripsThroughTheBodyState) {
  PlatformConfig c;
  c.truth.com_offset_m = Vec3(0.002, -0.001, 0.01);
  PlantModel plant(c);
  const Pose p{Vec3(1e-3, -2e-3, 0.5e-3), Vec3(0.03, -0.02, 0.05)};
  const Vec6 rates = (Vec6() << 0.01, 0.02, -0.03, 0.1, -0.2, 0.3).finished();
  plant.set_relative_state(p, rates);
  const PlantState s = plant.state();
  EXPECT_LT((s.relative.as_vector() - p.as_vector()).norm(), 1e-14);
  EXPECT_LT((s.relative_rates - rates).norm(), 1e-14);
}

TEST(PlantModel, BadInputIsRejectedAndLeavesStateIntact) {
  PlatformConfig bad;
  bad.mass_kg = 0.0;
  expect_error_naming([&] { PlantModel p(bad); }, "mass_kg");
  bad = PlatformConfig{};
  bad.inertia_kgm2(0, 1) = 0.5;
  expect_error_naming([&] { PlantModel p(bad); }, "inertia_kgm2");
  PlantModel plant{PlatformConfig{}};
  plant.set_currents(unit_current(3));
  Vec8 nan = Vec8::Zero();
  nan[2] = std::nan("");
  expect_error_naming([&] { plant.set_currents(nan); }, "currents");
  expect_error_naming([&] { plant.set_coil_fault(8, CoilFault::open()); }, "coil index");
  expect_error_naming([&] { plant.advance(-1e-3); }, "dt_s");
  EXPECT_EQ(plant.state().applied_currents_a, unit_current(3));
  EXPECT_EQ(plant.state().time_s, 0.0);
}

TEST(PlantModel, AdvanceIntegratesWholeSubsteps) {
  PlantModel plant{PlatformConfig{}};  // 10 kHz physics
  plant.advance(0.0005);
  EXPECT_NEAR(plant.state().time_s, 0.0005, 1e-15);
  plant.advance(0.00015);  // 1.5 substeps: one now, the half carries over
  EXPECT_NEAR(plant.state().time_s, 0.0006, 1e-15);
  plant.advance(0.00005);
  EXPECT_NEAR(plant.state().time_s, 0.0007, 1e-15);
}
