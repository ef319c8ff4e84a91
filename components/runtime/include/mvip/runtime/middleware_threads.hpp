// The middleware's threads carry every sample to a loop thread (Fast DDS:
// the receive, data-sharing listener and event threads; Cyclone: recv, tev,
// dq). At normal scheduling any other process on the machine delays them,
// and the loop thread with them, whatever its own priority. So they run
// real-time too, below the loop threads (which must be able to preempt the
// thread that wakes them), on the loop threads' CPUs (docs/deployment.md,
// "Real-time settings").
#pragma once

#include <pthread.h>
#include <sched.h>

#include <string>

#include "mvip/runtime/realtime.hpp"

namespace mvip::runtime {

inline constexpr int kMiddlewareBelowLoop = 10;

// The loop settings' priority minus kMiddlewareBelowLoop (at least 1), the
// same CPUs and `required`; no mlockall (that is the process's).
RealtimeSettings middleware_settings(const RealtimeSettings& loop);

// While it lives, the constructing thread runs with middleware_settings(loop),
// so that every thread the middleware creates meanwhile (with the bus and the
// nodes' endpoints) inherits them: neither stack needs to be told (Fast DDS
// 2.9 has no per-thread settings; both create their threads with the
// creator's scheduling and affinity, the POSIX default). Then the thread
// returns to its own scheduling and CPUs (housekeeping stays normal).
// Throws RealtimeError when a required setting is refused; an optional one
// is logged as a warning. Threads the middleware starts later (a reader
// created after start-up) get normal scheduling.
class MiddlewareThreadScope {
 public:
  MiddlewareThreadScope(const RealtimeSettings& loop, const std::string& process_name);
  ~MiddlewareThreadScope();
  MiddlewareThreadScope(const MiddlewareThreadScope&) = delete;
  MiddlewareThreadScope& operator=(const MiddlewareThreadScope&) = delete;

 private:
  void restore();
  bool saved_ = false;
  int policy_ = SCHED_OTHER;
  sched_param param_{};
  cpu_set_t cpus_{};
};

}  // namespace mvip::runtime
