// The named QoS profiles, in one place. Backends translate a QosSpec into
// their own policy objects; nothing else in the project sets QoS.
#pragma once

#include <chrono>
#include <cstdint>

namespace mvip::bus {

enum class QosProfile {
  kControlLoop,    // 2 kHz loop topics: best-effort, keep-last 1
  kCommand,        // ground commands: reliable, keep-all, volatile (never replayed to a restarted manager)
  kCommandStatus,  // acks, mode state, calibration: reliable, transient-local, keep-last 8 per instance
  kTelemetry,      // ground telemetry: reliable, keep-last 16
  kEvent,          // events: reliable, transient-local, keep-last 64 (a late console sees recent history)
  kHealth,         // component health: reliable, keep-last 1 per instance, liveliness lease
  kMonitor,        // 100 Hz decimation of a loop topic for FDIR and tools: best-effort, keep-last 1
};

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class History { kKeepLast, kKeepAll };

struct QosSpec {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  History history = History::kKeepLast;
  std::int32_t depth = 1;                       // keep-last depth per instance
  std::chrono::nanoseconds liveliness_lease{0}; // 0: infinite (automatic liveliness)
  std::int32_t max_instances = 0;               // 0: unlimited (Fast DDS defaults to 10)
  std::int32_t max_samples = 0;                 // 0: unlimited (bounds keep-all)
};

// The numbers behind each profile (docs/icd.md lists them).
QosSpec qos_for(QosProfile profile);
const char* to_string(QosProfile profile);

}  // namespace mvip::bus
