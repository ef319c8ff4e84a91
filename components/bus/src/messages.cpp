#include "mvip/bus/messages.hpp"

namespace mvip::msg {

const char* to_string(Mode m) {
  switch (m) {
    case Mode::kLocked: return "LOCKED";
    case Mode::kLevitate: return "LEVITATE";
    case Mode::kIsolate: return "ISOLATE";
    case Mode::kCalibrate: return "CALIBRATE";
    case Mode::kLocking: return "LOCKING";
    case Mode::kEmergencyLocked: return "EMERGENCY_LOCKED";
  }
  return "UNKNOWN";
}

const char* to_string(ComponentState s) {
  switch (s) {
    case ComponentState::kStarting: return "STARTING";
    case ComponentState::kNominal: return "NOMINAL";
    case ComponentState::kDegraded: return "DEGRADED";
    case ComponentState::kFault: return "FAULT";
    case ComponentState::kStopping: return "STOPPING";
  }
  return "UNKNOWN";
}

const char* to_string(AckStage s) {
  switch (s) {
    case AckStage::kAccepted: return "ACCEPTED";
    case AckStage::kRejected: return "REJECTED";
    case AckStage::kExecuting: return "EXECUTING";
    case AckStage::kCompleted: return "COMPLETED";
    case AckStage::kFailed: return "FAILED";
  }
  return "UNKNOWN";
}

const char* to_string(Severity s) {
  switch (s) {
    case Severity::kInfo: return "INFO";
    case Severity::kWarning: return "WARNING";
    case Severity::kError: return "ERROR";
    case Severity::kCritical: return "CRITICAL";
  }
  return "UNKNOWN";
}

const char* to_string(CommandKind k) {
  switch (k) {
    case CommandKind::kModeChange: return "MODE_CHANGE";
    case CommandKind::kAckFault: return "ACK_FAULT";
  }
  return "UNKNOWN";
}

}  // namespace mvip::msg
