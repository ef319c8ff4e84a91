// Every topic on the MVIP bus: its name, its message type and its QoS
// profile. docs/icd.md is the human version of this file (rates, writers,
// readers); keep the two in step.
#pragma once

#include <array>
#include <string_view>

#include "mvip/bus/messages.hpp"
#include "mvip/bus/qos.hpp"

namespace mvip::bus {

struct TopicSpec {
  std::string_view name;
  std::string_view type_name;  // the IDL type, e.g. "mvip::SensorFrame"
  QosProfile profile;
};

template <class T>
struct Topic {
  TopicSpec spec;
};

namespace topics {
inline constexpr Topic<msg::SensorFrame> kSensorFrame{{"mvip/sensor_frame", "mvip::SensorFrame", QosProfile::kControlLoop}};
inline constexpr Topic<msg::StateEstimate> kStateEstimate{{"mvip/state_estimate", "mvip::StateEstimate", QosProfile::kControlLoop}};
inline constexpr Topic<msg::WrenchCommand> kWrenchCommand{{"mvip/wrench_command", "mvip::WrenchCommand", QosProfile::kControlLoop}};
inline constexpr Topic<msg::CoilCurrents> kCoilCurrents{{"mvip/coil_currents", "mvip::CoilCurrents", QosProfile::kControlLoop}};
inline constexpr Topic<msg::HealthStatus> kHealthStatus{{"mvip/health_status", "mvip::HealthStatus", QosProfile::kHealth}};
inline constexpr Topic<msg::ModeCommand> kModeCommand{{"mvip/mode_command", "mvip::ModeCommand", QosProfile::kCommand}};
inline constexpr Topic<msg::CommandAck> kCommandAck{{"mvip/command_ack", "mvip::CommandAck", QosProfile::kCommandStatus}};
inline constexpr Topic<msg::ModeState> kModeState{{"mvip/mode_state", "mvip::ModeState", QosProfile::kCommandStatus}};
inline constexpr Topic<msg::PlatformTelemetry> kPlatformTelemetry{{"mvip/platform_telemetry", "mvip::PlatformTelemetry", QosProfile::kTelemetry}};
inline constexpr Topic<msg::Event> kEvent{{"mvip/event", "mvip::Event", QosProfile::kEvent}};
inline constexpr Topic<msg::CalibrationResult> kCalibrationResult{{"mvip/calibration_result", "mvip::CalibrationResult", QosProfile::kCommandStatus}};

// 100 Hz decimations of the loop outputs (every 20th sample, written by the
// loop component off its loop thread): what health's FDIR and the ground
// read, so that nothing but the next loop stage pays for 2 kHz. Same types as
// the full-rate topics; not in kAll, since they repeat samples kAll records.
inline constexpr Topic<msg::StateEstimate> kStateEstimateMonitor{{"mvip/monitor/state_estimate", "mvip::StateEstimate", QosProfile::kMonitor}};
inline constexpr Topic<msg::WrenchCommand> kWrenchCommandMonitor{{"mvip/monitor/wrench_command", "mvip::WrenchCommand", QosProfile::kMonitor}};
inline constexpr Topic<msg::CoilCurrents> kCoilCurrentsMonitor{{"mvip/monitor/coil_currents", "mvip::CoilCurrents", QosProfile::kMonitor}};

// For tools that handle every topic (recorder, replay, interop tests).
inline constexpr std::array<TopicSpec, 11> kAll{
    kSensorFrame.spec,   kStateEstimate.spec, kWrenchCommand.spec,      kCoilCurrents.spec,
    kHealthStatus.spec,  kModeCommand.spec,   kCommandAck.spec,         kModeState.spec,
    kPlatformTelemetry.spec, kEvent.spec,     kCalibrationResult.spec};
}  // namespace topics

}  // namespace mvip::bus

// X(topic constant in mvip::bus::topics), for tools that need the typed
// topic of every entry (recorder, replay): decltype gives Topic<msg::T>.
#define MVIP_TOPIC_LIST(X)                                                              \
  X(kSensorFrame) X(kStateEstimate) X(kWrenchCommand) X(kCoilCurrents) X(kHealthStatus) \
  X(kModeCommand) X(kCommandAck) X(kModeState) X(kPlatformTelemetry) X(kEvent)          \
  X(kCalibrationResult)
