#include "scenario.hpp"

#include <cmath>
#include <cstdio>

namespace mvip::verification {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string met_if(bool ok, double v) { return std::isfinite(v) ? (ok ? "yes" : "no") : "—"; }

FigureRow failed_run_row(const std::string& run, const RunOutcome& out) {
  return FigureRow{"run " + run, "—", "failed", "", "no", out.failure};
}

}  // namespace mvip::verification
