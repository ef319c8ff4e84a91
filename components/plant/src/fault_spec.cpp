#include "mvip/plant/fault_spec.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace mvip::plant {
namespace {

[[noreturn]] void fail(std::string_view spec, const std::string& what) {
  throw std::invalid_argument("--fault '" + std::string(spec) + "': " + what +
                              " (forms: coil-open:<1-8>, coil-stuck:<1-8>:<A>, psd-frozen:<1-6>, "
                              "psd-noise:<1-6>:<sigma m>, each with an optional @<t s>)");
}

double number(std::string_view spec, const std::string& text, const char* field) {
  if (text.empty()) fail(spec, std::string(field) + " is empty");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    fail(spec, std::string(field) + " '" + text + "' is not a finite number");
  return v;
}

int index(std::string_view spec, const std::string& text, const char* field, int max) {
  const double v = number(spec, text, field);
  if (v != std::floor(v) || v < 1 || v > max)
    fail(spec, std::string(field) + " must be an integer 1.." + std::to_string(max) + ", got '" + text + "'");
  return static_cast<int>(v) - 1;
}

std::vector<std::string> split(std::string_view s) {
  std::vector<std::string> out{std::string{}};
  for (char c : s) {
    if (c == ':') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

}  // namespace

ScheduledFault parse_fault_spec(std::string_view spec) {
  ScheduledFault f;
  f.spec = std::string(spec);
  std::string_view body = spec;
  if (const auto at = spec.find('@'); at != std::string_view::npos) {
    f.at_s = number(spec, std::string(spec.substr(at + 1)), "time");
    if (f.at_s < 0) fail(spec, "time must be >= 0");
    body = spec.substr(0, at);
  }
  const auto fields = split(body);
  const std::string& kind = fields[0];
  const auto expect = [&](std::size_t n, const char* form) {
    if (fields.size() != n) fail(spec, "'" + kind + "' takes the form " + form);
  };
  if (kind == "coil-open") {
    expect(2, "coil-open:<coil 1-8>");
    f.index = index(spec, fields[1], "coil", core::kCoils);
    f.coil = core::CoilFault::open();
  } else if (kind == "coil-stuck") {
    expect(3, "coil-stuck:<coil 1-8>:<current A>");
    f.index = index(spec, fields[1], "coil", core::kCoils);
    f.coil = core::CoilFault::stuck(number(spec, fields[2], "current"));
  } else if (kind == "psd-frozen") {
    expect(2, "psd-frozen:<channel 1-6>");
    f.target = ScheduledFault::Target::kSensor;
    f.index = index(spec, fields[1], "channel", core::kPsdChannels);
    f.sensor = core::SensorChannelFault::frozen();
  } else if (kind == "psd-noise") {
    expect(3, "psd-noise:<channel 1-6>:<sigma m>");
    f.target = ScheduledFault::Target::kSensor;
    f.index = index(spec, fields[1], "channel", core::kPsdChannels);
    const double sigma = number(spec, fields[2], "sigma");
    if (sigma < 0) fail(spec, "sigma must be >= 0");
    f.sensor = core::SensorChannelFault::extra_noise(sigma);
  } else {
    fail(spec, "unknown fault kind '" + kind + "'");
  }
  return f;
}

}  // namespace mvip::plant
