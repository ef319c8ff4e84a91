// The bus messages as components see them: plain C++ types with Eigen where
// it fits. Each mirrors one IDL struct in idl/ field by field (same names,
// same order); the MVIP_*_FIELDS lists below are the one place that says so,
// and both DDS backends convert through them, so a field added to the IDL and
// here is carried by both stacks with no backend change.
//
// Bounded strings and sequences carry their IDL bound as a constant; the
// backends check the constants against the generated code at compile time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mvip/core/types.hpp"

namespace mvip::msg {

using core::Vec3;
using core::Vec6;
using core::Vec8;
using Mat6 = core::Mat6;
using Coeffs80 = Eigen::Matrix<double, 80, 1>;

// ---- enumerations (values in IDL order; backends static_assert the match)
enum class Mode : std::uint32_t { kLocked, kLevitate, kIsolate, kCalibrate, kLocking, kEmergencyLocked };
enum class ComponentState : std::uint32_t { kStarting, kNominal, kDegraded, kFault, kStopping };
enum class AckStage : std::uint32_t { kAccepted, kRejected, kExecuting, kCompleted, kFailed };
enum class Severity : std::uint32_t { kInfo, kWarning, kError, kCritical };
enum class CommandKind : std::uint32_t { kModeChange, kAckFault };

// X(domain enumerator, IDL enumerator without module prefix)
#define MVIP_MODE_VALUES(X)                                                         \
  X(Mode::kLocked, MODE_LOCKED) X(Mode::kLevitate, MODE_LEVITATE)                   \
  X(Mode::kIsolate, MODE_ISOLATE) X(Mode::kCalibrate, MODE_CALIBRATE)               \
  X(Mode::kLocking, MODE_LOCKING) X(Mode::kEmergencyLocked, MODE_EMERGENCY_LOCKED)
#define MVIP_COMPONENT_STATE_VALUES(X)                                                   \
  X(ComponentState::kStarting, COMPONENT_STARTING) X(ComponentState::kNominal, COMPONENT_NOMINAL) \
  X(ComponentState::kDegraded, COMPONENT_DEGRADED) X(ComponentState::kFault, COMPONENT_FAULT)     \
  X(ComponentState::kStopping, COMPONENT_STOPPING)
#define MVIP_ACK_STAGE_VALUES(X)                                                       \
  X(AckStage::kAccepted, ACK_ACCEPTED) X(AckStage::kRejected, ACK_REJECTED)            \
  X(AckStage::kExecuting, ACK_EXECUTING) X(AckStage::kCompleted, ACK_COMPLETED)        \
  X(AckStage::kFailed, ACK_FAILED)
#define MVIP_SEVERITY_VALUES(X)                                                        \
  X(Severity::kInfo, SEVERITY_INFO) X(Severity::kWarning, SEVERITY_WARNING)            \
  X(Severity::kError, SEVERITY_ERROR) X(Severity::kCritical, SEVERITY_CRITICAL)
#define MVIP_COMMAND_KIND_VALUES(X) \
  X(CommandKind::kModeChange, COMMAND_MODE_CHANGE) X(CommandKind::kAckFault, COMMAND_ACK_FAULT)

// Number of enumerators, for range checks of values read off the wire.
template <class E> constexpr std::uint32_t enum_count();
template <> constexpr std::uint32_t enum_count<Mode>() { return 6; }
template <> constexpr std::uint32_t enum_count<ComponentState>() { return 5; }
template <> constexpr std::uint32_t enum_count<AckStage>() { return 5; }
template <> constexpr std::uint32_t enum_count<Severity>() { return 4; }
template <> constexpr std::uint32_t enum_count<CommandKind>() { return 2; }

// ---- IDL bounds
inline constexpr std::size_t kComponentNameMax = 32;
inline constexpr std::size_t kDetailMax = 128;
inline constexpr std::size_t kFaultCodesMax = 16;
inline constexpr std::size_t kIssuerMax = 32;
inline constexpr std::size_t kReasonMax = 200;
inline constexpr std::size_t kEventSourceMax = 32;
inline constexpr std::size_t kEventTextMax = 200;
inline constexpr std::size_t kResidualHistoryMax = 512;

// ---- structs (see the IDL file named in each comment for units and meaning)
struct LoopStatistics {  // common.idl
  std::uint64_t cycles = 0;
  std::uint64_t deadline_misses = 0;
  double period_jitter_rms_us = 0.0;
  double latency_max_us = 0.0;
  std::uint64_t last_second_end_ns = 0;
  std::uint32_t last_second_cycles = 0;
  std::uint32_t last_second_misses = 0;
  double last_second_p50_us = 0.0;
  double last_second_p99_us = 0.0;
  double last_second_p999_us = 0.0;
  double last_second_max_us = 0.0;
  double loop_thread_cpu_percent = 0.0;
  bool operator==(const LoopStatistics&) const = default;
};
#define MVIP_LOOP_STATISTICS_FIELDS(F)                                                          \
  F(cycles) F(deadline_misses) F(period_jitter_rms_us) F(latency_max_us) F(last_second_end_ns) \
  F(last_second_cycles) F(last_second_misses) F(last_second_p50_us) F(last_second_p99_us)       \
  F(last_second_p999_us) F(last_second_max_us) F(loop_thread_cpu_percent)

// Channel bits of SensorFrame::valid_mask and StateEstimate::valid_mask
// (sensor_frame.idl): sensing sets them, health and calibration read them.
inline constexpr std::uint16_t kPsdBits = 0x003F;           // bits 0-5, eq. 8 order
inline constexpr std::uint16_t kFloaterAccelBits = 0x01C0;  // bits 6-8, x y z
inline constexpr std::uint16_t kStatorAccelBits = 0x0E00;   // bits 9-11, x y z
inline constexpr std::uint16_t kAllChannelBits = 0x0FFF;

struct SensorFrame {  // sensor_frame.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  Vec6 psd = Vec6::Zero();
  Vec3 floater_accel = Vec3::Zero();
  Vec3 stator_accel = Vec3::Zero();
  std::uint16_t valid_mask = 0;
  std::uint32_t source_id = 0;
  bool operator==(const SensorFrame&) const = default;
};
#define MVIP_SENSOR_FRAME_FIELDS(F) \
  F(seq) F(stamp_ns) F(psd) F(floater_accel) F(stator_accel) F(valid_mask) F(source_id)

struct StateEstimate {  // state_estimate.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  std::uint64_t sensor_seq = 0;
  Vec6 pose = Vec6::Zero();
  Vec6 velocity = Vec6::Zero();
  Vec3 floater_accel = Vec3::Zero();
  Vec3 stator_accel = Vec3::Zero();
  std::uint16_t valid_mask = 0;
  bool operator==(const StateEstimate&) const = default;
};
#define MVIP_STATE_ESTIMATE_FIELDS(F) \
  F(seq) F(stamp_ns) F(sensor_seq) F(pose) F(velocity) F(floater_accel) F(stator_accel) F(valid_mask)

struct WrenchCommand {  // wrench_command.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  Vec6 wrench = Vec6::Zero();
  Vec6 pose = Vec6::Zero();
  Mode mode = Mode::kLocked;
  std::uint64_t sensor_seq = 0;
  std::uint64_t sensor_stamp_ns = 0;
  bool operator==(const WrenchCommand&) const = default;
};
#define MVIP_WRENCH_COMMAND_FIELDS(F) \
  F(seq) F(stamp_ns) F(wrench) F(pose) F(mode) F(sensor_seq) F(sensor_stamp_ns)

struct CoilCurrents {  // coil_currents.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  Vec8 current = Vec8::Zero();
  std::uint8_t saturated_mask = 0;
  std::uint8_t healthy_mask = 0;
  Vec6 residual = Vec6::Zero();
  std::uint64_t wrench_seq = 0;
  std::uint64_t sensor_seq = 0;
  std::uint64_t sensor_stamp_ns = 0;
  bool operator==(const CoilCurrents&) const = default;
};
#define MVIP_COIL_CURRENTS_FIELDS(F)                                                    \
  F(seq) F(stamp_ns) F(current) F(saturated_mask) F(healthy_mask) F(residual) F(wrench_seq) \
  F(sensor_seq) F(sensor_stamp_ns)

struct HealthStatus {  // health_status.idl; keyed by component_name
  std::string component_name;
  std::uint64_t stamp_ns = 0;
  ComponentState state = ComponentState::kStarting;
  Mode mode = Mode::kLocked;
  std::uint64_t heartbeat = 0;
  std::uint32_t fault_bits = 0;
  std::uint8_t coil_health_mask = 0;
  LoopStatistics loop;
  double process_cpu_percent = 0.0;
  std::uint64_t loop_exceptions = 0;
  std::uint64_t callback_exceptions = 0;
  std::uint64_t samples_rejected = 0;
  std::vector<std::uint32_t> fault_codes;
  std::string detail;
  bool operator==(const HealthStatus&) const = default;
};
#define MVIP_HEALTH_STATUS_FIELDS(F)                                                      \
  F(component_name) F(stamp_ns) F(state) F(mode) F(heartbeat) F(fault_bits) F(coil_health_mask) \
  F(loop) F(process_cpu_percent) F(loop_exceptions) F(callback_exceptions) F(samples_rejected) F(fault_codes) \
  F(detail)

// requested_mode and kind travel as numbers (mode.idl says why): read off
// the wire they may hold any value, which the mode manager rejects.
struct ModeCommand {  // mode.idl
  std::uint64_t command_id = 0;
  Mode requested_mode = Mode::kLocked;
  std::string issuer;
  std::uint64_t issued_ns = 0;
  double timeout_s = 0.0;
  CommandKind kind = CommandKind::kModeChange;
  bool operator==(const ModeCommand&) const = default;
};
#define MVIP_MODE_COMMAND_FIELDS(F) F(command_id) F(requested_mode) F(issuer) F(issued_ns) F(timeout_s) F(kind)

// CommandAck instances: the key is the command id modulo kAckSlots, so a
// writer or reader never holds more than kAckSlots instances (mode.idl).
inline constexpr std::uint64_t kAckSlots = 64;
constexpr std::uint16_t ack_slot_of(std::uint64_t command_id) {
  return static_cast<std::uint16_t>(command_id % kAckSlots);
}

struct CommandAck {  // mode.idl; keyed by ack_slot
  std::uint64_t command_id = 0;
  AckStage stage = AckStage::kAccepted;
  Mode requested_mode = Mode::kLocked;  // as sent: any value (a number on the wire)
  Mode current_mode = Mode::kLocked;
  std::uint64_t stamp_ns = 0;
  std::string issuer;
  std::string reason;
  CommandKind kind = CommandKind::kModeChange;  // as sent: any value
  std::uint16_t ack_slot = 0;                   // ack_slot_of(command_id)
  bool operator==(const CommandAck&) const = default;
};
#define MVIP_COMMAND_ACK_FIELDS(F) \
  F(command_id) F(stage) F(requested_mode) F(current_mode) F(stamp_ns) F(issuer) F(reason) F(kind) F(ack_slot)

struct ModeState {  // mode.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  Mode mode = Mode::kLocked;
  std::uint8_t coil_health_mask = 0;
  std::uint64_t active_command_id = 0;
  std::uint64_t epoch = 0;
  std::uint64_t clock_ns = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t commands_rate_limited = 0;
  std::uint64_t commands_stale = 0;
  std::uint64_t commands_duplicate = 0;
  bool operator==(const ModeState&) const = default;
};
#define MVIP_MODE_STATE_FIELDS(F)                                                                         \
  F(seq) F(stamp_ns) F(mode) F(coil_health_mask) F(active_command_id) F(epoch) F(clock_ns)                \
  F(commands_received) F(commands_accepted) F(commands_rejected) F(commands_rate_limited) F(commands_stale) \
  F(commands_duplicate)

struct PlatformTelemetry {  // telemetry.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  Mode mode = Mode::kLocked;
  Vec6 pose = Vec6::Zero();
  Vec6 velocity = Vec6::Zero();
  Vec3 floater_accel = Vec3::Zero();
  Vec3 stator_accel = Vec3::Zero();
  Vec6 wrench = Vec6::Zero();
  Vec8 current = Vec8::Zero();
  double power_w = 0.0;
  std::uint8_t coil_health_mask = 0;
  LoopStatistics loop;
  bool operator==(const PlatformTelemetry&) const = default;
};
#define MVIP_PLATFORM_TELEMETRY_FIELDS(F)                                                 \
  F(seq) F(stamp_ns) F(mode) F(pose) F(velocity) F(floater_accel) F(stator_accel) F(wrench) \
  F(current) F(power_w) F(coil_health_mask) F(loop)

struct Event {  // telemetry.idl
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  Severity severity = Severity::kInfo;
  std::string source;
  std::uint32_t code = 0;
  std::string text;
  bool operator==(const Event&) const = default;
};
#define MVIP_EVENT_FIELDS(F) F(seq) F(stamp_ns) F(severity) F(source) F(code) F(text)

struct CalibrationResult {  // calibration.idl
  std::uint64_t run_id = 0;
  std::uint64_t stamp_ns = 0;
  bool converged = false;
  Mat6 rectification = Mat6::Identity();  // carried row-major on the wire
  Mat6 coupling = Mat6::Identity();
  Coeffs80 actuator_coefficients = Coeffs80::Zero();
  double convergence = 0.0;
  std::vector<double> residual_history;
  bool operator==(const CalibrationResult&) const = default;
};
#define MVIP_CALIBRATION_RESULT_FIELDS(F)                                                 \
  F(run_id) F(stamp_ns) F(converged) F(rectification) F(coupling) F(actuator_coefficients) \
  F(convergence) F(residual_history)

// Every top-level message: X(C++ and IDL type name, its field list).
// Nested structs (LoopStatistics) are listed in MVIP_NESTED_TYPES.
#define MVIP_MESSAGE_TYPES(X)                                                       \
  X(SensorFrame, MVIP_SENSOR_FRAME_FIELDS)                                          \
  X(StateEstimate, MVIP_STATE_ESTIMATE_FIELDS)                                      \
  X(WrenchCommand, MVIP_WRENCH_COMMAND_FIELDS)                                      \
  X(CoilCurrents, MVIP_COIL_CURRENTS_FIELDS)                                        \
  X(HealthStatus, MVIP_HEALTH_STATUS_FIELDS)                                        \
  X(ModeCommand, MVIP_MODE_COMMAND_FIELDS)                                          \
  X(CommandAck, MVIP_COMMAND_ACK_FIELDS)                                            \
  X(ModeState, MVIP_MODE_STATE_FIELDS)                                              \
  X(PlatformTelemetry, MVIP_PLATFORM_TELEMETRY_FIELDS)                              \
  X(Event, MVIP_EVENT_FIELDS)                                                       \
  X(CalibrationResult, MVIP_CALIBRATION_RESULT_FIELDS)
#define MVIP_NESTED_TYPES(X) X(LoopStatistics, MVIP_LOOP_STATISTICS_FIELDS)

// Messages whose enum fields travel as unsigned long (mode.idl): a value
// read off the wire is kept as it is, out of range or not, for the receiver
// to judge; every other message's enums are range-checked on arrival.
template <class T>
inline constexpr bool kEnumsAsNumbers = false;
template <>
inline constexpr bool kEnumsAsNumbers<ModeCommand> = true;
template <>
inline constexpr bool kEnumsAsNumbers<CommandAck> = true;

// Human-readable names, for logs, CLI options and error messages.
const char* to_string(Mode m);
const char* to_string(ComponentState s);
const char* to_string(AckStage s);
const char* to_string(Severity s);
const char* to_string(CommandKind k);

}  // namespace mvip::msg
