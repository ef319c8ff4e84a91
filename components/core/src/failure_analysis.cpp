#include "mvip/core/failure_analysis.hpp"

#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mvip/core/actuation_matrix.hpp"

namespace mvip::core {

std::string wrench_direction_label(const Vec6& direction) {
  static constexpr std::array<const char*, kDof> kNames{"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
  const Vec6 u = direction.normalized();
  for (int k = 0; k < kDof; ++k) {
    if (std::abs(u(k)) > 1.0 - 1e-9) return std::string(u(k) < 0 ? "-" : "") + kNames[k];
  }
  std::string label;
  for (int k = 0; k < kDof; ++k) {
    if (std::abs(u(k)) < 1e-9) continue;
    char term[24];
    std::snprintf(term, sizeof term, "%s%+.3f %s", label.empty() ? "" : " ", u(k), kNames[k]);
    label += term;
  }
  return label;
}

FailureCase analyse_failure(const Mat68& c_k, const CoilMask& failed) {
  if (!c_k.allFinite()) throw std::invalid_argument("analyse_failure: c_k must be finite");
  FailureCase fc;
  fc.failed = failed;
  const Mat68 healthy_ck = restrict_to_healthy(c_k, ~failed);
  const Eigen::JacobiSVD<Mat68> svd(healthy_ck, Eigen::ComputeFullU);
  const Vec6 s = svd.singularValues();
  const double tol = 1e-9 * std::max(s(0), 1e-300);
  fc.rank = static_cast<int>((s.array() > tol).count());
  fc.controllable = fc.rank == kDof;
  if (fc.controllable) return fc;
  // U's columns beyond the rank span the left null space: wrenches no coil can make.
  Vec6 u = svd.matrixU().col(fc.rank);
  Eigen::Index big = 0;
  u.cwiseAbs().maxCoeff(&big);
  if (u(big) < 0) u = -u;  // sign convention: largest component positive
  for (int k = 0; k < kDof; ++k) {
    if (std::abs(u(k)) < 1e-12) u(k) = 0.0;  // exact zeros make axis labels exact
  }
  fc.lost_direction = u.normalized();
  fc.lost_label = wrench_direction_label(fc.lost_direction);
  return fc;
}

std::vector<FailureCase> analyse_single_and_double_failures(const Mat68& c_k) {
  std::vector<FailureCase> cases;
  cases.reserve(kCoils + kCoils * (kCoils - 1) / 2);
  for (int i = 0; i < kCoils; ++i) cases.push_back(analyse_failure(c_k, CoilMask().set(i)));
  for (int i = 0; i < kCoils; ++i) {
    for (int j = i + 1; j < kCoils; ++j) cases.push_back(analyse_failure(c_k, CoilMask().set(i).set(j)));
  }
  return cases;
}

}  // namespace mvip::core
