#include "mvip/core/coil_geometry.hpp"

#include <cmath>
#include <stdexcept>

namespace mvip::core {
namespace {

struct CoilLayout {
  Vec3 position;
  Vec3 force;
  Vec3 wall_normal;
};

// The table in the header, coil 1 first.
std::array<CoilLayout, kCoils> layout(double l1, double l2) {
  const Vec3 ex = Vec3::UnitX(), ey = Vec3::UnitY(), ez = Vec3::UnitZ();
  return {{{Vec3(0, l1, 0), ex, ey},
           {Vec3(l2, l1, 0), ez, ey},
           {Vec3(l1, 0, 0), ey, ex},
           {Vec3(l1, -l2, 0), ez, ex},
           {Vec3(0, -l1, 0), -ex, -ey},
           {Vec3(-l2, -l1, 0), ez, -ey},
           {Vec3(-l1, 0, 0), -ey, -ex},
           {Vec3(-l1, l2, 0), ez, -ex}}};
}

Mat3 yoke_axes(const Vec3& force, const Vec3& wall_normal) {
  Mat3 r;
  r.col(1) = force;
  r.col(2) = wall_normal;
  r.col(0) = force.cross(wall_normal);
  return r;
}

}  // namespace

CoilGeometry::CoilGeometry(double l1, double l2) {
  if (!(l1 > 0.0) || !(l2 > 0.0) || !std::isfinite(l1) || !std::isfinite(l2)) {
    throw std::invalid_argument("CoilGeometry: moment arms l1_m, l2_m must be > 0 and finite");
  }
  const auto coils = layout(l1, l2);
  for (std::size_t m = 0; m < coils.size(); ++m) {
    position_[m] = coils[m].position;
    direction_[m] = coils[m].force;
    yoke_rotation_[m] = yoke_axes(coils[m].force, coils[m].wall_normal);
  }
}

Mat4 CoilGeometry::yoke_transform(int coil_index) const {
  Mat4 t = Mat4::Identity();
  t.topLeftCorner<3, 3>() = yoke_rotation_[idx(coil_index)];
  t.topRightCorner<3, 1>() = position_[idx(coil_index)];
  return t;
}

CoilYz CoilGeometry::coil_positions_in_yokes(const Pose& pose) const {
  // Eq. 20 with the yoke inverse written as R_yoke^T (p - origin): the same
  // product without forming 4x4 matrices on the hot path.
  const Mat3 r = rotation_from_angles(pose.angles);
  CoilYz yz;
  for (std::size_t m = 0; m < position_.size(); ++m) {
    const Vec3 in_stator = r * position_[m] + pose.position;
    const Vec3 in_yoke = yoke_rotation_[m].transpose() * (in_stator - position_[m]);
    yz[m] = in_yoke.tail<2>();
  }
  return yz;
}

Mat68 CoilGeometry::actuation_matrix_from_geometry() const {
  Mat68 c;
  for (std::size_t m = 0; m < position_.size(); ++m) {
    c.col(static_cast<int>(m)) << direction_[m], position_[m].cross(direction_[m]);
  }
  return c;
}

}  // namespace mvip::core
