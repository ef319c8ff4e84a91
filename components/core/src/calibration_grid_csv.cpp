// Reading and writing the calibration grid CSV of actuator_model_fit.hpp.
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "mvip/core/actuator_model_fit.hpp"

namespace mvip::core {
namespace {

constexpr std::string_view kHeader = "coil,y_m,z_m,current_a,force_n";

[[noreturn]] void fail(const std::string& origin, int line, const std::string& why) {
  throw CalibrationError(origin + ":" + std::to_string(line) + ": " + why);
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  for (std::size_t pos = 0;;) {
    const auto comma = s.find(',', pos);
    out.push_back(trim(s.substr(pos, comma == std::string_view::npos ? comma : comma - pos)));
    if (comma == std::string_view::npos) return out;
    pos = comma + 1;
  }
}

template <typename T>
T field(std::string_view text, const char* name, const std::string& origin, int line) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) {
    fail(origin, line, std::string("column ") + name + ": '" + std::string(text) + "' is not a number");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) fail(origin, line, std::string("column ") + name + " must be finite");
  }
  return v;
}

CalibrationPoint parse_row(std::string_view row, const std::string& origin, int line) {
  const auto cols = split(row);
  if (cols.size() != 5) {
    fail(origin, line, "expected 5 columns (" + std::string(kHeader) + "), got " + std::to_string(cols.size()));
  }
  CalibrationPoint p;
  p.coil = field<int>(cols[0], "coil", origin, line);
  if (p.coil < 1 || p.coil > kCoils) fail(origin, line, "column coil must be 1..8");
  p.y_m = field<double>(cols[1], "y_m", origin, line);
  p.z_m = field<double>(cols[2], "z_m", origin, line);
  p.current_a = field<double>(cols[3], "current_a", origin, line);
  if (p.current_a == 0.0) fail(origin, line, "column current_a must be non-zero");
  p.force_n = field<double>(cols[4], "force_n", origin, line);
  return p;
}

}  // namespace

std::vector<CalibrationPoint> parse_calibration_grid(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string raw;
  std::vector<CalibrationPoint> grid;
  bool header_seen = false;
  for (int line = 1; std::getline(in, raw); ++line) {
    const auto row = trim(raw);
    if (row.empty() || row.front() == '#') continue;
    if (!header_seen) {
      if (row != kHeader) fail(origin, line, "header must be '" + std::string(kHeader) + "'");
      header_seen = true;
      continue;
    }
    grid.push_back(parse_row(row, origin, line));
  }
  if (!header_seen) fail(origin, 1, "empty file: missing header '" + std::string(kHeader) + "'");
  return grid;
}

std::vector<CalibrationPoint> read_calibration_grid(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw CalibrationError(path + ": cannot open calibration grid");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_calibration_grid(ss.str(), path);
}

std::string to_calibration_csv(const std::vector<CalibrationPoint>& grid) {
  std::ostringstream out;
  out.precision(17);
  out << kHeader << '\n';
  for (const auto& p : grid) {
    out << p.coil << ',' << p.y_m << ',' << p.z_m << ',' << p.current_a << ',' << p.force_n << '\n';
  }
  return out.str();
}

}  // namespace mvip::core
