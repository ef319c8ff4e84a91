#include "mvip/runtime/health_reporter.hpp"

#include "mvip/bus/topics.hpp"

namespace mvip::runtime {

HealthReporter::HealthReporter(bus::Participant& participant, std::string component_name, std::uint64_t period_ns)
    : writer_(participant.create_writer(bus::topics::kHealthStatus)), period_ns_(period_ns) {
  status_.component_name = std::move(component_name);
  status_.coil_health_mask = 0xFF;
}

void HealthReporter::set_state(msg::ComponentState state, std::string detail) {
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
