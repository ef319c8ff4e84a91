#include "figures.hpp"

#include <algorithm>
#include <stdexcept>

namespace mvip::verification {

Series thinned(std::string label, const std::vector<double>& xs, const std::vector<double>& ys, std::size_t max_points) {
  if (xs.size() != ys.size()) throw std::invalid_argument("thinned '" + label + "': xs and ys differ in length");
  Series out{std::move(label), {}, {}};
  const std::size_t step = std::max<std::size_t>(1, (xs.size() + max_points - 1) / std::max<std::size_t>(1, max_points));
  for (std::size_t i = 0; i < xs.size(); i += step) {
    out.xs.push_back(xs[i]);
    out.ys.push_back(ys[i]);
  }
  return out;
}

}  // namespace mvip::verification
