#include <bit>
#include <cmath>
#include <cstdio>

#include "mvip/archive/field_text.hpp"

namespace mvip::archive {

std::string exact_text(double value) {
  char text[48];
  if (std::isnan(value)) {
    std::snprintf(text, sizeof text, "nan(0x%016llx)", static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(value)));
  } else {
    std::snprintf(text, sizeof text, "%.17g", value);
  }
  return text;
}

}  // namespace mvip::archive
