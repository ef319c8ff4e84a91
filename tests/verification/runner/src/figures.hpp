// The campaign's plots: the analysis library's gnuplot plots (a missing
// gnuplot is an error, never a skipped plot), plus thinning so a 2 kHz record
// makes a plot of a few thousand points.
#pragma once

#include <string>
#include <vector>

#include "mvip/verification/plots.hpp"

namespace mvip::verification {

// Every n-th point, at most max_points of them. Throws std::invalid_argument
// if xs and ys differ in length.
Series thinned(std::string label, const std::vector<double>& xs, const std::vector<double>& ys, std::size_t max_points);

}  // namespace mvip::verification
