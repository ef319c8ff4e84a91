#include "mvip/core/true_force_field.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace mvip::core {
namespace {

// The FEM field varies by field_variation (12%) across +/-5 mm: a y^2 at 5 mm
// is half of it, so a = 0.12 / (2 * 0.005^2) = 2400 1/m^2 at the nominal 12%.
constexpr double kNominalVariation = 0.12;
constexpr double kNominalQuadratic = 2400.0;  // 1/m^2
constexpr double kNominalQuartic = 2e7;       // 1/m^4: the part the cubic fit cannot follow

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("TrueForceField: " + what);
}

}  // namespace

TrueForceField::TrueForceField(const PlatformConfig& c) {
  require(std::isfinite(c.l1_m) && c.l1_m > 0.0, "l1_m must be > 0");
  require(std::isfinite(c.l2_m) && c.l2_m > 0.0, "l2_m must be > 0");
  require(std::isfinite(c.force_constant_npa) && c.force_constant_npa > 0.0,
          "force_constant_npa must be > 0");
  require(std::isfinite(c.truth.force_scale) && c.truth.force_scale > 0.0,
          "truth.force_scale must be > 0");
  require(std::isfinite(c.truth.field_variation) && c.truth.field_variation >= 0.0,
          "truth.field_variation must be >= 0");
  constant_ = c.truth.force_scale * c.force_constant_npa;
  quadratic_ = kNominalQuadratic * c.truth.field_variation / kNominalVariation;
  quartic_ = kNominalQuartic * c.truth.field_variation / kNominalVariation;
  for (int i = 0; i < kCoils; ++i) spread_[i] = 0.015 * std::sin(1.7 * (i + 1));

  // Eq. 1b read as geometry: position (z = 0), force direction, wall normal.
  const double L1 = c.l1_m, L2 = c.l2_m;
  const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
  position_ = {Vec3(0, L1, 0), Vec3(L2, L1, 0),  Vec3(L1, 0, 0),  Vec3(L1, -L2, 0),
               Vec3(0, -L1, 0), Vec3(-L2, -L1, 0), Vec3(-L1, 0, 0), Vec3(-L1, L2, 0)};
  direction_ = {ex, ez, ey, ez, -ex, ez, -ey, ez};
  normal_ = {ey, ey, ex, ex, -ey, -ey, -ex, -ex};
}

double TrueForceField::force_per_ampere(int coil, double y, double z) const {
  const double y2 = y * y;
  const double fem = 1.0 - quadratic_ * y2 + quadratic_ * z * z;
  return constant_ * ((1.0 + spread_[coil]) * fem - quartic_ * y2 * y2);
}

// Eq. 20 with the yoke frame at the coil's centred position (S_F = S_B there):
// P_yoke = R_yoke^T (R p_F + origin - p_F); only its y and z rows matter.
Eigen::Vector2d TrueForceField::yoke_position(int coil, const Mat3& rotation,
                                              const Vec3& origin) const {
  const Vec3 displacement = rotation * position_[coil] + origin - position_[coil];
  return {direction_[coil].dot(displacement), normal_[coil].dot(displacement)};
}

CoilWrench TrueForceField::wrench(const Vec8& currents, const Mat3& rotation, const Vec3& origin,
                                  const Vec3& com_offset) const {
  CoilWrench w;
  for (int i = 0; i < kCoils; ++i) {
    if (currents[i] == 0.0) continue;
    const Eigen::Vector2d yz = yoke_position(i, rotation, origin);
    const Vec3 force = currents[i] * force_per_ampere(i, yz[0], yz[1]) * (rotation * direction_[i]);
    const Vec3 arm = rotation * (position_[i] - com_offset);
    w.force += force;
    w.torque += arm.cross(force);
  }
  return w;
}

}  // namespace mvip::core
