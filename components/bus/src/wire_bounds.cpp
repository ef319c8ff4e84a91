#include <string>

#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::bus::wire {

namespace {
template <class E>
void check_sequence_bound(const std::vector<E>& s, std::size_t bound, const char* field) {
  if (s.size() > bound) {
    throw UnrepresentableSample(std::string(field) + ": sequence of " + std::to_string(s.size()) +
                                " elements exceeds its IDL bound " + std::to_string(bound));
  }
}
void check_string_bound(const std::string& s, std::size_t bound, const char* field) {
  if (s.size() > bound) {
    throw UnrepresentableSample(std::string(field) + ": string of " + std::to_string(s.size()) +
                                " characters exceeds its IDL bound " + std::to_string(bound));
  }
}
}  // namespace

void check_bounds(const msg::HealthStatus& m) {
  check_string_bound(m.component_name, msg::kComponentNameMax, "HealthStatus.component_name");
  check_string_bound(m.detail, msg::kDetailMax, "HealthStatus.detail");
  check_sequence_bound(m.fault_codes, msg::kFaultCodesMax, "HealthStatus.fault_codes");
}
void check_bounds(const msg::ModeCommand& m) {
  check_string_bound(m.issuer, msg::kIssuerMax, "ModeCommand.issuer");
}
void check_bounds(const msg::CommandAck& m) {
  check_string_bound(m.issuer, msg::kIssuerMax, "CommandAck.issuer");
  check_string_bound(m.reason, msg::kReasonMax, "CommandAck.reason");
}
void check_bounds(const msg::Event& m) {
  check_string_bound(m.source, msg::kEventSourceMax, "Event.source");
  check_string_bound(m.text, msg::kEventTextMax, "Event.text");
}
void check_bounds(const msg::CalibrationResult& m) {
  check_sequence_bound(m.residual_history, msg::kResidualHistoryMax, "CalibrationResult.residual_history");
}

}  // namespace mvip::bus::wire
