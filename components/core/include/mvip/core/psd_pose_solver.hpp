// The PSD measurement model (eq. 8) and its closed-form inverse (eq. 9).
// Both work in the paper's PSD order, pose [dx dy dphi dz dpsi dtheta] and
// readings [p1y p2y p3y p1z p2z p3z]; the converters below map that pose
// order to the flight core's [x y z rx ry rz] (psi = rx, theta = ry, phi = rz).
// Small-angle model: valid for the +/-0.1 rad rotation range of the platform.
#pragma once

#include <array>

#include "mvip/core/types.hpp"

namespace mvip::core {

// [dx dy dphi dz dpsi dtheta] -> [x y z rx ry rz]
Vec6 eq8_to_axis_order(const Vec6& eq8);
// [x y z rx ry rz] -> [dx dy dphi dz dpsi dtheta]
Vec6 axis_to_eq8_order(const Vec6& axes);

class PsdPoseSolver {
 public:
  // d1 d2 d3: distances of the three PSDs from the floater centre, m.
  // Throws std::invalid_argument unless all three are > 0 and finite.
  explicit PsdPoseSolver(const std::array<double, 3>& arms_m);

  // Eq. 8: PSD readings for a pose given in eq. 8 order.
  Vec6 measure(const Vec6& pose_eq8_order) const { return measurement_ * pose_eq8_order; }
  // Eq. 9: pose in eq. 8 order from the PSD readings.
  Vec6 solve(const Vec6& psd) const { return solution_ * psd; }
  // Eq. 9 followed by the reorder: what the controller consumes.
  Pose solve_pose(const Vec6& psd) const { return Pose::from_vector(eq8_to_axis_order(solve(psd))); }

  const Mat6& measurement_matrix() const { return measurement_; }
  const Mat6& solution_matrix() const { return solution_; }

 private:
  Mat6 measurement_;  // eq. 8
  Mat6 solution_;     // eq. 9, written out (not a numerical inverse) so it is exact
};

}  // namespace mvip::core
