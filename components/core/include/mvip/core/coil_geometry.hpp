// Where the eight coils are, and how far each has moved inside its yoke (eq. 20).
//
// Coil centres in S_F (all at z = 0) and force directions, from eq. 1b:
//   c1 (0, L1) +x   c2 (L2, L1) +z   c3 (L1, 0) +y    c4 (L1, -L2) +z
//   c5 (0,-L1) -x   c6 (-L2,-L1) +z  c7 (-L1, 0) -y   c8 (-L1, L2) +z
// Yoke frame m (fixed to the stator): origin at coil m's centre at the centred
// pose; y_yoke = force direction; z_yoke = outward normal of the wall the coil
// sits on (across the air gap); x_yoke = y_yoke x z_yoke, along the active wires.
#pragma once

#include <array>

#include "mvip/core/rigid_transform.hpp"
#include "mvip/core/types.hpp"

namespace mvip::core {

using Yz = Eigen::Vector2d;  // (y, z) of a coil centre in its yoke frame, m
using CoilYz = std::array<Yz, kCoils>;

class CoilGeometry {
 public:
  // Throws std::invalid_argument unless both arms are > 0 and finite.
  CoilGeometry(double l1_m, double l2_m);

  // ^{S_F}P_m: coil m's centre in the floater frame (index 0 = coil 1).
  const Vec3& position_in_floater(int coil_index) const { return position_[idx(coil_index)]; }
  // Direction of coil m's force for positive current, in S_F.
  const Vec3& force_direction(int coil_index) const { return direction_[idx(coil_index)]; }
  // ^{S_B}_{S_yoke}T_m as a rotation (columns x_yoke y_yoke z_yoke) and origin.
  const Mat3& yoke_rotation(int coil_index) const { return yoke_rotation_[idx(coil_index)]; }
  Mat4 yoke_transform(int coil_index) const;

  // Eq. 20 for all eight coils: (y_m, z_m) of each coil centre in its yoke.
  // Hot path: no allocation.
  CoilYz coil_positions_in_yokes(const Pose& pose) const;

  // C_K rebuilt from the geometry (r_m x f_m); equals actuation_matrix(L1, L2).
  Mat68 actuation_matrix_from_geometry() const;

 private:
  static std::size_t idx(int coil_index) { return static_cast<std::size_t>(coil_index); }

  std::array<Vec3, kCoils> position_;
  std::array<Vec3, kCoils> direction_;
  std::array<Mat3, kCoils> yoke_rotation_;
};

}  // namespace mvip::core
