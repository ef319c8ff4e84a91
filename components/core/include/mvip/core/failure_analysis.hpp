// Which coil failures the platform survives (section 2.1, corrected): for a set of
// failed coils, does the healthy C_K still span all six wrench directions, and if
// not, which wrench direction is lost? Ground/initialisation use, not the hot path.
#pragma once

#include <string>
#include <vector>

#include "mvip/core/types.hpp"

namespace mvip::core {

struct FailureCase {
  CoilMask failed;                    // bit i: coil i+1 failed
  int rank = 0;                       // rank of the healthy C_K
  bool controllable = false;          // rank == 6
  Vec6 lost_direction = Vec6::Zero(); // unit, spans the left null space of healthy C_K
                                      // (if rank < 5: its first basis vector); zero if controllable
  std::string lost_label;             // "Fx" for an axis, else e.g. "+0.118 Fx -0.118 Fy +0.986 Tz"
};

// One failure set. Throws std::invalid_argument if c_k is not finite.
FailureCase analyse_failure(const Mat68& c_k, const CoilMask& failed);

// Every single (8) then every double (28) failure set, in lexicographic coil order.
std::vector<FailureCase> analyse_single_and_double_failures(const Mat68& c_k);

// Human label of a wrench direction in axis order [Fx Fy Fz Tx Ty Tz].
std::string wrench_direction_label(const Vec6& direction);

}  // namespace mvip::core
