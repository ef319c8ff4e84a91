#include "mvip/core/current_allocator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mvip/core/actuation_matrix.hpp"

namespace mvip::core {
namespace {

using Mat8 = Eigen::Matrix<double, 8, 8>;

// Solves the symmetric positive SEMI-definite system m x = b by LDL^T with
// diagonal (complete, for PSD) pivoting, stopping at the first pivot below 1e-12
// of the largest diagonal: everything left is then numerically zero. For a
// consistent b this is an exact solution even when m is singular (failed coils,
// dependent rows), which lets one code path serve every healthy set. Hand-written
// because Eigen's generic LDLT + triangular solves cost more than the whole
// unsaturated allocation budget at this size.
template <int N>
Eigen::Matrix<double, N, 1> solve_semidefinite(Eigen::Matrix<double, N, N> m,
                                               const Eigen::Matrix<double, N, 1>& b, int& rank) {
  std::array<int, N> perm{};
  for (int i = 0; i < N; ++i) perm[i] = i;
  const double tol = 1e-12 * std::max(m.diagonal().maxCoeff(), 0.0);
  rank = 0;
  for (int k = 0; k < N; ++k) {
    int piv = k;
    for (int i = k + 1; i < N; ++i) {
      if (m(i, i) > m(piv, piv)) piv = i;
    }
    if (!(m(piv, piv) > tol)) break;
    if (piv != k) {
      m.row(k).swap(m.row(piv));
      m.col(k).swap(m.col(piv));
      std::swap(perm[k], perm[piv]);
    }
    const double d = m(k, k);
    // Keep the trailing block fully symmetric so later symmetric swaps stay valid.
    for (int j = k + 1; j < N; ++j) {
      const double ljk = m(k, j) / d;
      for (int i = k + 1; i < N; ++i) m(i, j) -= ljk * m(i, k);
    }
    for (int i = k + 1; i < N; ++i) m(i, k) /= d;  // column k now holds L
    ++rank;
  }
  Eigen::Matrix<double, N, 1> z;
  for (int i = 0; i < N; ++i) z(i) = b(perm[i]);
  for (int i = 0; i < rank; ++i) {
    for (int j = 0; j < i; ++j) z(i) -= m(i, j) * z(j);
  }
  for (int i = 0; i < N; ++i) z(i) = i < rank ? z(i) / m(i, i) : 0.0;
  for (int i = rank - 1; i >= 0; --i) {
    for (int j = i + 1; j < rank; ++j) z(i) -= m(j, i) * z(j);
  }
  Eigen::Matrix<double, N, 1> x;
  for (int i = 0; i < N; ++i) x(perm[i]) = z(i);
  return x;
}

// One call's problem in weighted units: rows of A and F_T scaled by W so that
// forces and torques are comparable (torques divided by the moment arm).
struct Problem {
  Mat68 a;          // W * C_K * diag(Q); failed columns are zero
  Mat6 gram;        // a * a^T, formed once per call; subproblems downdate it
  Vec6 target;      // W * F_T
  CoilMask usable;  // healthy coils
  double limit;     // A
  double step_tol;  // A: a step this small is "no step"
  double mu_tol_norm;   // A: multiplier tolerance of the norm phase
  double mu_tol_resid;  // N^2/A: multiplier tolerance of the residual phase
  double feas_tol;      // N (weighted): residual accepted as zero
};

Vec8 clip(const Vec8& x, double limit) { return x.cwiseMax(-limit).cwiseMin(limit); }

double bound_towards(double step, double limit) { return step > 0.0 ? limit : -limit; }

// Longest step in [0, 1] along `step` that keeps the free coils in the box;
// ties go to the lowest coil index (part of the anti-cycling rule).
double ratio_test(const Problem& p, const CoilMask& fixed, const Vec8& x, const Vec8& step,
                  int& blocking) {
  double alpha = 1.0;
  blocking = -1;
  for (int i = 0; i < kCoils; ++i) {
    if (fixed.test(static_cast<std::size_t>(i)) || step(i) == 0.0) continue;
    const double ai = std::max(0.0, (bound_towards(step(i), p.limit) - x(i)) / step(i));
    if (ai < alpha) {
      alpha = ai;
      blocking = i;
    }
  }
  return alpha;
}

// Takes the step and, if a bound blocked it, pins that coil exactly on the bound.
void advance(const Problem& p, const Vec8& step, Vec8& x, CoilMask& fixed) {
  int blocking = -1;
  const double alpha = ratio_test(p, fixed, x, step, blocking);
  x += alpha * step;
  if (blocking >= 0) {
    x(blocking) = bound_towards(step(blocking), p.limit);
    fixed.set(static_cast<std::size_t>(blocking));
  }
}

// Bland's rule: release the LOWEST-index pinned coil whose multiplier is negative.
// `pull(i)` is the signed desire of coil i to move further outwards.
template <typename Pull>
int coil_to_release(const Problem& p, const CoilMask& fixed, const Vec8& x, double tol, Pull pull) {
  for (int i = 0; i < kCoils; ++i) {
    const auto bit = static_cast<std::size_t>(i);
    if (!fixed.test(bit) || !p.usable.test(bit)) continue;
    const double sign = x(i) > 0.0 ? 1.0 : -1.0;
    if (pull(i, sign) < -tol) return i;
  }
  return -1;
}

struct FreeSolve {
  Vec8 x;     // fixed coils kept, free coils at the minimum-norm values
  Vec8 want;  // (W A)^T lambda: the current each coil would take if it were free
  int rank;   // rank of the free columns
};

// Minimum-norm free currents with A I = target while the fixed coils hold their values.
FreeSolve min_norm_free(const Problem& p, const CoilMask& fixed, const Vec8& x, const Vec6& target) {
  Mat6 m = p.gram;  // A_f A_f^T = A A^T minus the pinned coils' outer products
  Vec6 rhs = target;
  for (int i = 0; i < kCoils; ++i) {
    const auto bit = static_cast<std::size_t>(i);
    if (!fixed.test(bit) || !p.usable.test(bit)) continue;  // failed columns are already zero
    rhs -= p.a.col(i) * x(i);
    m.noalias() -= p.a.col(i) * p.a.col(i).transpose();
  }
  FreeSolve s;
  const Vec6 lambda = solve_semidefinite<6>(m, rhs, s.rank);
  s.want = p.a.transpose() * lambda;
  s.x = x;
  for (int i = 0; i < kCoils; ++i) {
    if (!fixed.test(static_cast<std::size_t>(i))) s.x(i) = s.want(i);
  }
  return s;
}

// Phase 2: primal active set for min 1/2|I|^2 s.t. A I = target, box. x must be
// feasible; `first`, if given, is the subproblem already solved for (x, fixed).
int minimise_norm(const Problem& p, const Vec6& target, Vec8& x, CoilMask fixed,
                  const FreeSolve* first = nullptr) {
  for (int it = 1; it <= CurrentAllocator::kMaxPhaseIterations; ++it) {
    const FreeSolve s = (it == 1 && first) ? *first : min_norm_free(p, fixed, x, target);
    const Vec8 step = s.x - x;
    if (step.cwiseAbs().maxCoeff() > p.step_tol) {
      advance(p, step, x, fixed);
      continue;
    }
    x = s.x;
    // KKT for a coil pinned at sign*limit: mu = sign*want - limit >= 0.
    const int release = coil_to_release(p, fixed, x, p.mu_tol_norm,
                                        [&](int i, double sign) { return sign * s.want(i) - p.limit; });
    if (release < 0) return it;
    fixed.reset(static_cast<std::size_t>(release));
  }
  return CurrentAllocator::kMaxPhaseIterations;
}

// Phase 1: primal active set for min 1/2|target - A I|^2 over the box (bounded least squares).
int minimise_residual(const Problem& p, Vec8& x, CoilMask fixed) {
  const Mat8 full_gram = p.a.transpose() * p.a;
  for (int it = 1; it <= CurrentAllocator::kMaxPhaseIterations; ++it) {
    Mat8 gram = full_gram;  // A_f^T A_f: the pinned coils' rows and columns removed
    Vec6 rhs = p.target;
    for (int i = 0; i < kCoils; ++i) {
      if (!fixed.test(static_cast<std::size_t>(i))) continue;
      rhs -= p.a.col(i) * x(i);
      gram.row(i).setZero();
      gram.col(i).setZero();
    }
    Vec8 grhs = p.a.transpose() * rhs;
    for (int i = 0; i < kCoils; ++i) {
      if (fixed.test(static_cast<std::size_t>(i))) grhs(i) = 0.0;
    }
    int rank = 0;
    Vec8 target_x = solve_semidefinite<8>(gram, grhs, rank);
    for (int i = 0; i < kCoils; ++i) {
      if (fixed.test(static_cast<std::size_t>(i))) target_x(i) = x(i);
    }
    const Vec8 step = target_x - x;
    if (step.cwiseAbs().maxCoeff() > p.step_tol) {
      advance(p, step, x, fixed);
      continue;
    }
    x = clip(target_x, p.limit);  // land exactly on the subproblem optimum
    // KKT for a pinned coil: pushing it outwards must not reduce the residual.
    const Vec8 outward = p.a.transpose() * (p.target - p.a * x);
    const int release = coil_to_release(p, fixed, x, p.mu_tol_resid,
                                        [&](int i, double sign) { return sign * outward(i); });
    if (release < 0) return it;
    fixed.reset(static_cast<std::size_t>(release));
  }
  return CurrentAllocator::kMaxPhaseIterations;
}

CoilMask beyond_limit(const Vec8& x, double limit) {
  CoilMask m;
  for (int i = 0; i < kCoils; ++i) m.set(static_cast<std::size_t>(i), std::abs(x(i)) > limit);
  return m;
}

void check_finite(const Mat68& c_k) {
  if (!c_k.allFinite()) throw std::invalid_argument("CurrentAllocator: c_k must be finite");
}

}  // namespace

CurrentAllocator::CurrentAllocator(const Mat68& c_k, double current_limit_a)
    : c_k_(c_k), limit_a_(current_limit_a) {
  check_finite(c_k);
  if (!std::isfinite(current_limit_a) || !(current_limit_a > 0.0)) {
    throw std::invalid_argument("CurrentAllocator: current_limit_a must be finite and > 0, got " +
                                std::to_string(current_limit_a));
  }
  if (!spans_all_wrenches(c_k, all_coils_healthy())) {
    throw std::invalid_argument("CurrentAllocator: c_k must span all 6 wrench directions");
  }
  // A torque tau made by a force pair on the largest arm "costs" the force tau/arm.
  const double arm = c_k.bottomRows<3>().cwiseAbs().maxCoeff();
  weights_ << 1.0, 1.0, 1.0, 1.0 / arm, 1.0 / arm, 1.0 / arm;
  for (unsigned long m = 0; m < 256; ++m) {
    controllable_.set(m, spans_all_wrenches(c_k, CoilMask(m)));
  }
}

AllocationResult CurrentAllocator::allocate(const Vec6& wrench, const Vec8& force_constants_npa,
                                            const CoilMask& healthy) const {
  return allocate(wrench, force_constants_npa, healthy, limit_a_);
}

AllocationResult CurrentAllocator::allocate(const Vec6& wrench, const Vec8& q,
                                            const CoilMask& healthy, double limit) const {
  if (!wrench.allFinite()) throw std::invalid_argument("CurrentAllocator::allocate: wrench must be finite");
  if (!std::isfinite(limit) || !(limit > 0.0) || limit > limit_a_) {
    throw std::invalid_argument("CurrentAllocator::allocate: limit_a must be in (0, current_limit_a]");
  }
  Problem p;
  p.usable = healthy;
  p.limit = limit;
  for (int i = 0; i < kCoils; ++i) {
    const bool ok = std::isfinite(q(i)) && q(i) > 0.0;
    if (healthy.test(static_cast<std::size_t>(i)) && !ok) {
      throw std::invalid_argument("CurrentAllocator::allocate: force_constants_npa[" + std::to_string(i) +
                                  "] must be finite and > 0 for healthy coil " + std::to_string(i + 1));
    }
    p.a.col(i) = healthy.test(static_cast<std::size_t>(i)) ? Vec6(weights_.cwiseProduct(c_k_.col(i)) * q(i))
                                                           : Vec6::Zero();
  }
  p.target = weights_.cwiseProduct(wrench);
  p.gram.noalias() = p.a * p.a.transpose();
  const double a_max = std::max(p.a.cwiseAbs().maxCoeff(), 1e-300);
  const double f_scale = a_max * limit;
  p.step_tol = 1e-10 * limit;
  p.mu_tol_norm = 1e-10 * limit;
  p.mu_tol_resid = 1e-10 * a_max * f_scale;
  p.feas_tol = 1e-11 * (f_scale + p.target.cwiseAbs().maxCoeff());

  AllocationResult r;
  r.controllable = controllable_[healthy.to_ulong()];
  const CoilMask failed = ~healthy;
  const FreeSolve s0 = min_norm_free(p, failed, Vec8::Zero(), p.target);  // eq. 25
  r.iterations = 1;
  Vec8 x = s0.x;
  const CoilMask over = beyond_limit(s0.x, limit);
  bool solved = r.controllable && over.none();
  if (r.controllable && !solved) {
    // Cheap feasible start: pin the coils the unconstrained optimum pushes past the
    // limit and re-solve the rest. If that fits, phase 1 is unnecessary.
    const FreeSolve s1 = min_norm_free(p, failed | over, clip(s0.x, limit), p.target);
    ++r.iterations;
    if (s1.rank == kDof && s1.x.cwiseAbs().maxCoeff() <= limit * (1.0 + 1e-12)) {
      x = s1.x;
      r.iterations += minimise_norm(p, p.target, x, failed | over, &s1) - 1;  // s1 is its first solve
      solved = true;
    }
  }
  if (!solved) {
    x = clip(s0.x, limit);
    r.iterations += minimise_residual(p, x, failed | over);
    const Vec6 reached = p.a * x;
    const bool exact = (p.target - reached).cwiseAbs().maxCoeff() <= p.feas_tol;
    r.iterations += minimise_norm(p, exact ? p.target : reached, x, failed);
  }
  // Guard against round-off: the hardware must never see more than the limit or a failed coil driven.
  x = clip(x, limit);
  for (int i = 0; i < kCoils; ++i) {
    if (failed.test(static_cast<std::size_t>(i)) || !std::isfinite(x(i))) x(i) = 0.0;
    r.saturated.set(static_cast<std::size_t>(i), std::abs(x(i)) >= limit * (1.0 - 1e-9));
  }
  r.currents = x;
  const Vec6 weighted_residual = p.target - p.a * x;
  r.feasible = weighted_residual.cwiseAbs().maxCoeff() <= p.feas_tol;
  r.residual = weighted_residual.cwiseQuotient(weights_);
  return r;
}

}  // namespace mvip::core
