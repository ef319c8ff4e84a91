#include "mvip/bus/qos.hpp"

namespace mvip::bus {

using std::chrono::milliseconds;

QosSpec qos_for(QosProfile profile) {
  switch (profile) {
    case QosProfile::kControlLoop:
      // Best effort: a late loop sample is worthless, a retransmission only
      // delays the next one. No deadline: nothing read its status (FDIR
      // judges silence from arrival times on the monitor topics), and at
      // 2 kHz it restarted a middleware timer on every write and every
      // arrival (Fast DDS: 3,000-8,500 event-thread wake-ups a second per
      // process; Cyclone 0.10 also keeps a topic with a deadline off iceoryx).
      return {Reliability::kBestEffort, Durability::kVolatile, History::kKeepLast, 1, {}, 0, 0};
    case QosProfile::kCommand:
      // Volatile on purpose: a restarted mode manager must not execute
      // commands that were sent before it started.
      return {Reliability::kReliable, Durability::kVolatile, History::kKeepAll, 1, {}, 0, 256};
    case QosProfile::kCommandStatus:
      // Keep-last 8 per instance: every stage of a command (at most four)
      // reaches a console even when ACCEPTED and EXECUTING leave together;
      // with depth 1 the second overwrote the first in the reader's cache.
      return {Reliability::kReliable, Durability::kTransientLocal, History::kKeepLast, 8, {}, 0, 0};
    case QosProfile::kTelemetry:
      return {Reliability::kReliable, Durability::kVolatile, History::kKeepLast, 16, {}, 0, 0};
    case QosProfile::kEvent:
      return {Reliability::kReliable, Durability::kTransientLocal, History::kKeepLast, 64, {}, 0, 0};
    case QosProfile::kHealth:
      // Lease of 500 ms: health notices a killed process within a second
      // even between its 1 Hz reports.
      return {Reliability::kReliable, Durability::kVolatile, History::kKeepLast, 1, milliseconds(500), 0, 0};
    case QosProfile::kMonitor:
      // Best effort like the loop it decimates.
      return {Reliability::kBestEffort, Durability::kVolatile, History::kKeepLast, 1, {}, 0, 0};
  }
  return {};
}

const char* to_string(QosProfile profile) {
  switch (profile) {
    case QosProfile::kControlLoop: return "control_loop";
    case QosProfile::kCommand: return "command";
    case QosProfile::kCommandStatus: return "command_status";
    case QosProfile::kTelemetry: return "telemetry";
    case QosProfile::kEvent: return "event";
    case QosProfile::kHealth: return "health";
    case QosProfile::kMonitor: return "monitor";
  }
  return "unknown";
}

}  // namespace mvip::bus
