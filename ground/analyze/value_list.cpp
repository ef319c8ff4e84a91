#include "value_list.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mvip::analyze {

namespace {
std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) parts.push_back(item);
  if (!text.empty() && text.back() == ',') parts.emplace_back();
  return parts;
}

double parse_one(const std::string& item, const std::string& option) {
  const char* begin = item.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  while (end && *end == ' ') ++end;
  if (item.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(option + ": '" + item + "' is not a finite number");
  }
  return v;
}
}  // namespace

std::vector<double> parse_numbers(const std::string& text, int count, const std::string& option) {
  const auto parts = split(text);
  if (count >= 0 && static_cast<int>(parts.size()) != count) {
    throw UsageError(option + ": expected " + std::to_string(count) + " comma-separated values, got " +
                     std::to_string(parts.size()) + " ('" + text + "')");
  }
  if (parts.empty()) throw UsageError(option + ": expected at least one value");
  std::vector<double> values;
  for (const auto& p : parts) values.push_back(parse_one(p, option));
  return values;
}

std::vector<int> parse_coil_numbers(const std::string& text, const std::string& option) {
  std::vector<int> coils;
  for (const double v : parse_numbers(text, -1, option)) {
    if (v != std::floor(v) || v < 1 || v > 8) {
      throw UsageError(option + ": coil numbers are whole numbers 1..8, got '" + std::to_string(v) + "'");
    }
    const int c = static_cast<int>(v);
    if (std::find(coils.begin(), coils.end(), c) != coils.end()) {
      throw UsageError(option + ": coil " + std::to_string(c) + " is listed twice");
    }
    coils.push_back(c);
  }
  return coils;
}

}  // namespace mvip::analyze
