#include "mvip/runtime/middleware_threads.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace mvip::runtime {

RealtimeSettings middleware_settings(const RealtimeSettings& loop) {
  RealtimeSettings m;
  if (loop.priority) m.priority = std::max(1, *loop.priority - kMiddlewareBelowLoop);
  m.cpus = loop.cpus;
  m.required = loop.required;
  return m;
}

MiddlewareThreadScope::MiddlewareThreadScope(const RealtimeSettings& loop, const std::string& process_name) {
  const RealtimeSettings m = middleware_settings(loop);
  if (!m.any()) return;
  saved_ = ::pthread_getschedparam(::pthread_self(), &policy_, &param_) == 0 &&
           ::pthread_getaffinity_np(::pthread_self(), sizeof(cpus_), &cpus_) == 0;
  const std::string problems = apply_thread_realtime(m);
  if (problems.empty()) {
    spdlog::info("{}: middleware threads: {}", process_name, describe(m));
    return;
  }
  if (m.required) {
    restore();  // no destructor runs for a constructor that throws
    throw RealtimeError("middleware threads: " + problems);
  }
  spdlog::warn("{}: real-time settings optional, running without: middleware threads: {}", process_name, problems);
}

MiddlewareThreadScope::~MiddlewareThreadScope() { restore(); }

void MiddlewareThreadScope::restore() {
  if (!saved_) return;
  saved_ = false;
  ::pthread_setschedparam(::pthread_self(), policy_, &param_);  // lowering never needs a privilege
  ::pthread_setaffinity_np(::pthread_self(), sizeof(cpus_), &cpus_);
}

}  // namespace mvip::runtime
