#include "mvip/runtime/health_reporter.hpp"

#include <time.h>

#include <cstdlib>
#include <string>

#include "mvip/bus/fault_counters.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::runtime {
namespace {

constexpr std::size_t kDetailMax = 128;  // health_status.idl: string<128>

}  // namespace

std::uint32_t restart_count_from_environment() {
  const char* text = std::getenv("MVIP_RESTART_COUNT");
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const unsigned long n = std::strtoul(text, &end, 10);
  return (*end == '\0' && n <= 1'000'000ul) ? static_cast<std::uint32_t>(n) : 0;  // garbage: not a restart
}

double CpuShareMeter::sample(std::uint64_t wall_ns, std::uint64_t cpu_ns) {
  if (!have_mark_ || wall_ns < mark_wall_ns_ || cpu_ns < mark_cpu_ns_) {  // first, or a clock went back: restart
    have_mark_ = true;
    mark_wall_ns_ = wall_ns;
    mark_cpu_ns_ = cpu_ns;
    return percent_;
  }
  if (wall_ns - mark_wall_ns_ < min_interval_ns_) return percent_;  // too short to say anything steady
  percent_ = 100.0 * static_cast<double>(cpu_ns - mark_cpu_ns_) / static_cast<double>(wall_ns - mark_wall_ns_);
  mark_wall_ns_ = wall_ns;
  mark_cpu_ns_ = cpu_ns;
  return percent_;
}

std::uint64_t process_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

HealthReporter::HealthReporter(bus::Participant& participant, std::string component_name, std::uint64_t period_ns)
    : writer_(participant.create_writer(bus::topics::kHealthStatus)), period_ns_(period_ns), process_cpu_(period_ns) {
  status_.component_name = std::move(component_name);
  status_.coil_health_mask = 0xFF;
  status_.process_cpu_percent = -1.0;
  const std::uint32_t restarts = restart_count_from_environment();
  if (restarts > 0) restart_note_ = " [restart " + std::to_string(restarts) + "]";
  status_.detail = restart_note_.empty() ? std::string() : restart_note_.substr(1);
}

void HealthReporter::set_state(msg::ComponentState state, std::string detail) {
  if (!restart_note_.empty()) {
    detail = detail.substr(0, kDetailMax - restart_note_.size()) + restart_note_;
    if (detail.front() == ' ') detail.erase(0, 1);
  }
  if (state != status_.state || detail != status_.detail) mark_changed();
  status_.state = state;
  status_.detail = std::move(detail);
}

void HealthReporter::set_mode(msg::Mode mode) {
  if (mode != status_.mode) mark_changed();
  status_.mode = mode;
}

void HealthReporter::set_faults(std::uint32_t fault_bits, std::vector<std::uint32_t> codes) {
  if (fault_bits != status_.fault_bits || codes != status_.fault_codes) mark_changed();
  status_.fault_bits = fault_bits;
  status_.fault_codes = std::move(codes);
}

void HealthReporter::set_coil_health(std::uint8_t mask) {
  if (mask != status_.coil_health_mask) mark_changed();
  status_.coil_health_mask = mask;
}

void HealthReporter::set_loop(const msg::LoopStatistics& loop) { status_.loop = loop; }

bool HealthReporter::tick(std::uint64_t now_ns) {
  if (!changed_ && now_ns - last_sent_ns_ < period_ns_) return false;
  status_.process_cpu_percent = process_cpu_.sample(now_ns, process_cpu_ns());
  const bus::FaultCounts faults = bus::process_fault_counts();
  status_.callback_exceptions = faults.callback_exceptions;
  status_.samples_rejected = faults.samples_rejected;
  bus::flush_fault_log();
  status_.stamp_ns = now_ns;
  ++status_.heartbeat;
  writer_->write(status_);
  last_sent_ns_ = now_ns;
  changed_ = false;
  return true;
}

void HealthReporter::report_stopping(std::uint64_t now_ns) {
  set_state(msg::ComponentState::kStopping, "stopping");
  tick(now_ns);
}

}  // namespace mvip::runtime
