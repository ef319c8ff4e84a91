#include "mvip/core/psd_pose_solver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mvip::core {
namespace {

// Position of each of our axes inside the eq. 8 vector [dx dy dphi dz dpsi dtheta].
constexpr std::array<int, kDof> kEq8IndexOfAxis{0, 1, 3, 4, 5, 2};

void require_positive_arms(const std::array<double, 3>& d) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(d[i] > 0.0) || !std::isfinite(d[i])) {
      throw std::invalid_argument("PsdPoseSolver: psd arm d" + std::to_string(i + 1) +
                                  " must be > 0 and finite");
    }
  }
}

Mat6 eq8_matrix(double d1, double d2, double d3) {
  Mat6 a;
  // clang-format off
  a <<  1, 0, -d1, 0,   0,  0,
        0, 1, -d2, 0,   0,  0,
       -1, 0, -d3, 0,   0,  0,
        0, 0,   0, 1,  d1,  0,
        0, 0,   0, 1,   0, d2,
        0, 0,   0, 1, -d3,  0;
  // clang-format on
  return a;
}

// Eq. 9. The in-plane block (rows dx dy dphi) and the out-of-plane block
// (rows dz dpsi dtheta) are each solved by hand from eq. 8; the paper's matrix
// is correct for unequal arms.
Mat6 eq9_matrix(double d1, double d2, double d3) {
  const double s = d1 + d3;
  Mat6 b;
  // clang-format off
  b <<  d3 / s,  0, -d1 / s,  0,               0,        0,
       -d2 / s,  1, -d2 / s,  0,               0,        0,
       -1 / s,   0, -1 / s,   0,               0,        0,
        0,       0,  0,       d3 / s,          0,        d1 / s,
        0,       0,  0,       1 / s,           0,       -1 / s,
        0,       0,  0,      -d3 / (d2 * s),   1 / d2,  -d1 / (d2 * s);
  // clang-format on
  return b;
}

}  // namespace

Vec6 eq8_to_axis_order(const Vec6& eq8) {
  Vec6 axes;
  for (int a = 0; a < kDof; ++a) axes(a) = eq8(kEq8IndexOfAxis[static_cast<std::size_t>(a)]);
  return axes;
}

Vec6 axis_to_eq8_order(const Vec6& axes) {
  Vec6 eq8;
  for (int a = 0; a < kDof; ++a) eq8(kEq8IndexOfAxis[static_cast<std::size_t>(a)]) = axes(a);
  return eq8;
}

PsdPoseSolver::PsdPoseSolver(const std::array<double, 3>& d) {
  require_positive_arms(d);
  measurement_ = eq8_matrix(d[0], d[1], d[2]);
  solution_ = eq9_matrix(d[0], d[1], d[2]);
}

}  // namespace mvip::core
