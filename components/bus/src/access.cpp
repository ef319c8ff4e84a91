#include "mvip/bus/access.hpp"

#include <algorithm>
#include <array>

namespace mvip::bus {

namespace {

using R = Role;

// Flight components that report their own health.
const std::vector<Role> kFlight = {R::kPlant, R::kSensing, R::kControl, R::kAllocation, R::kHealth, R::kCalibration};

template <class T>
TopicAccess row(const Topic<T>& t, std::vector<Role> writers, Protection p) {
  writers.push_back(R::kReplay);  // replay re-publishes every topic (on its own domain only)
  return TopicAccess{t.spec, std::move(writers), p};
}

std::vector<TopicAccess> make_table() {
  namespace t = topics;
  using P = Protection;
  return {
      // Loop and status topics: access-controlled (only their writer's role
      // matches) but not payload-signed: Fast DDS 2.9 failed to decode SIGN
      // payloads across processes ("Error decoding encoded payload", every
      // loop sample lost; docs/security.md).
      row(t::kSensorFrame, {R::kPlant}, P::kNone),
      row(t::kStateEstimate, {R::kSensing}, P::kNone),
      row(t::kWrenchCommand, {R::kControl}, P::kNone),
      row(t::kCoilCurrents, {R::kAllocation}, P::kNone),
      row(t::kStateEstimateMonitor, {R::kSensing}, P::kNone),
      row(t::kWrenchCommandMonitor, {R::kControl}, P::kNone),
      row(t::kCoilCurrentsMonitor, {R::kAllocation}, P::kNone),
      row(t::kPlatformTelemetry, {R::kControl}, P::kNone),
      row(t::kHealthStatus, kFlight, P::kNone),
      // The command path: who commands, who governs, and what they say.
      row(t::kModeCommand, {R::kGround}, P::kEncrypt),
      row(t::kCommandAck, {R::kHealth}, P::kEncrypt),
      row(t::kModeState, {R::kHealth}, P::kEncrypt),
      row(t::kEvent, {R::kHealth, R::kPlant, R::kCalibration}, P::kEncrypt),
      row(t::kCalibrationResult, {R::kCalibration}, P::kEncrypt),
  };
}

constexpr std::array<std::pair<Role, const char*>, 9> kRoleNames{{{R::kPlant, "plant"},
                                                                  {R::kSensing, "sensing"},
                                                                  {R::kControl, "control"},
                                                                  {R::kAllocation, "allocation"},
                                                                  {R::kHealth, "health"},
                                                                  {R::kCalibration, "calibration"},
                                                                  {R::kGround, "ground"},
                                                                  {R::kRecorder, "recorder"},
                                                                  {R::kReplay, "replay"}}};

}  // namespace

const std::vector<TopicAccess>& access_table() {
  static const std::vector<TopicAccess> table = make_table();
  return table;
}

std::optional<Role> parse_role(std::string_view name) {
  for (const auto& [role, text] : kRoleNames) {
    if (name == text) return role;
  }
  return std::nullopt;
}

const char* to_string(Role role) {
  for (const auto& [r, text] : kRoleNames) {
    if (r == role) return text;
  }
  return "?";
}

const char* to_string(Protection protection) {
  switch (protection) {
    case Protection::kNone: return "NONE";
    case Protection::kSign: return "SIGN";
    case Protection::kEncrypt: return "ENCRYPT";
  }
  return "?";
}

std::vector<std::string> topics_written_by(std::span<const Role> roles) {
  std::vector<std::string> out;
  for (const auto& row : access_table()) {
    const bool may = std::any_of(roles.begin(), roles.end(), [&](Role r) {
      return std::find(row.writers.begin(), row.writers.end(), r) != row.writers.end();
    });
    if (may) out.emplace_back(row.topic.name);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace mvip::bus
