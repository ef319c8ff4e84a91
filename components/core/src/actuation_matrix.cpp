#include "mvip/core/actuation_matrix.hpp"

#include <Eigen/SVD>
#include <stdexcept>

namespace mvip::core {

Mat68 actuation_matrix(double l1, double l2) {
  if (!(l1 > 0.0) || !(l2 > 0.0)) {
    throw std::invalid_argument("actuation_matrix: moment arms L1, L2 must be > 0");
  }
  Mat68 c;
  // clang-format off
  //    f1   f2   f3   f4   f5   f6   f7   f8
  c <<  1,   0,   0,   0,  -1,   0,   0,   0,
        0,   0,   1,   0,   0,   0,  -1,   0,
        0,   1,   0,   1,   0,   1,   0,   1,
        0,  l1,   0, -l2,   0, -l1,   0,  l2,
        0, -l2,   0, -l1,   0,  l2,   0,  l1,
      -l1,   0,  l1,   0, -l1,   0,  l1,   0;
  // clang-format on
  return c;
}

Mat68 restrict_to_healthy(const Mat68& c_k, const CoilMask& healthy) {
  Mat68 r = c_k;
  for (int m = 0; m < kCoils; ++m) {
    if (!healthy.test(static_cast<std::size_t>(m))) r.col(m).setZero();
  }
  return r;
}

bool spans_all_wrenches(const Mat68& c_k, const CoilMask& healthy) {
  const Mat68 r = restrict_to_healthy(c_k, healthy);
  Eigen::JacobiSVD<Mat68> svd(r);
  const auto& s = svd.singularValues();
  // Relative threshold: the smallest singular value against the largest.
  return s(kDof - 1) > 1e-9 * s(0);
}

}  // namespace mvip::core
