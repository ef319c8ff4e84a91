#include "process_cpu.hpp"

#include <unistd.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mvip::latency {

namespace {

std::optional<std::uint64_t> read_ticks(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return cpu_ticks_from_stat(text.str());
}

}  // namespace

std::optional<std::uint64_t> cpu_ticks_from_stat(std::string_view text) {
  const auto close = text.rfind(')');
  if (close == std::string_view::npos) return std::nullopt;
  std::istringstream fields{std::string(text.substr(close + 1))};
  // After the name: state (field 3) ... utime (14), stime (15).
  std::string field;
  std::uint64_t utime = 0, stime = 0;
  for (int index = 3; index <= 15 && fields >> field; ++index) {
    std::uint64_t* target = index == 14 ? &utime : index == 15 ? &stime : nullptr;
    if (target == nullptr) continue;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), *target);
    if (ec != std::errc{} || ptr != field.data() + field.size()) return std::nullopt;
    if (index == 15) return utime + stime;
  }
  return std::nullopt;
}

void ProcessCpuMeter::watch(const std::string& spec) {
  const auto eq = spec.find('=');
  int pid = 0;
  const char* begin = spec.data() + (eq == std::string::npos ? 0 : eq + 1);
  const char* end = spec.data() + spec.size();
  const auto [ptr, ec] = std::from_chars(begin, end, pid);
  if (eq == std::string::npos || eq == 0 || ec != std::errc{} || ptr != end || pid <= 0) {
    throw std::invalid_argument("--watch '" + spec + "': expected NAME=PID");
  }
  watched_.push_back({spec.substr(0, eq), static_cast<pid_t>(pid), std::nullopt});
}

void ProcessCpuMeter::start() {
  for (auto& w : watched_) w.start_ticks = read_ticks(w.pid);
}

std::vector<ProcessCpu> ProcessCpuMeter::stop(double seconds) const {
  const double ticks_per_s = static_cast<double>(::sysconf(_SC_CLK_TCK));
  std::vector<ProcessCpu> out;
  for (const auto& w : watched_) {
    const auto end = read_ticks(w.pid);
    double percent = -1.0;
    if (w.start_ticks && end && seconds > 0.0) {
      percent = 100.0 * static_cast<double>(*end - *w.start_ticks) / ticks_per_s / seconds;
    }
    out.push_back({w.name, w.pid, percent});
  }
  return out;
}

}  // namespace mvip::latency
