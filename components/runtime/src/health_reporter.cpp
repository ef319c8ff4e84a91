#include "mvip/runtime/health_reporter.hpp"

#include <cstdlib>
#include <string>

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

HealthReporter::HealthReporter(bus::Participant& participant, std::string component_name, std::uint64_t period_ns)
    : writer_(participant.create_writer(bus::topics::kHealthStatus)), period_ns_(period_ns) {
  status_.component_name = std::move(component_name);
  status_.coil_health_mask = 0xFF;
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
