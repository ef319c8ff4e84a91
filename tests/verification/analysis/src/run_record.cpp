#include "mvip/verification/run_record.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mvip::verification {

RunRecord RunRecord::window(double t0_s, double t1_s) const {
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || !(t1_s > t0_s)) {
    throw std::invalid_argument("RunRecord::window: need finite t0 < t1, got [" + std::to_string(t0_s) + ", " +
                                std::to_string(t1_s) + ")");
  }
  RunRecord out;
  out.rate_hz = rate_hz;
  for (const auto& f : frames) {
    const double t = time_of(f);
    if (t >= t0_s && t < t1_s) out.frames.push_back(f);
  }
  return out;
}

}  // namespace mvip::verification
