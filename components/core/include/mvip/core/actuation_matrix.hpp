// C_K of eq. 1b: maps the eight coil forces to the wrench on the floater's
// centre of mass. Column m is coil m+1; rows are [Fx Fy Fz tau_x tau_y tau_z].
#pragma once

#include "mvip/core/types.hpp"

namespace mvip::core {

// L1, L2: moment arms in metres (eq. 1b). Throws std::invalid_argument unless both > 0.
Mat68 actuation_matrix(double l1_m, double l2_m);

// C_K with the columns of unhealthy coils set to zero.
Mat68 restrict_to_healthy(const Mat68& c_k, const CoilMask& healthy);

// True when the healthy columns span all six wrench directions (full row rank).
bool spans_all_wrenches(const Mat68& c_k, const CoilMask& healthy);

}  // namespace mvip::core
