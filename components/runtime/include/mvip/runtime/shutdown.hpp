// SIGINT / SIGTERM turn into a flag that loops poll, so that every process
// stops cleanly (endpoints deleted, last health report STOPPING) instead of
// dying in the middle of a DDS call.
#pragma once

#include <chrono>

namespace mvip::runtime {

// Installs the handlers (idempotent).
void install_shutdown_handlers();
bool shutdown_requested();
// For tests and for a component that decides to stop by itself.
void request_shutdown();
// Sleeps up to `d`, returning early (true) when shutdown is requested.
bool wait_for_shutdown(std::chrono::nanoseconds d);

}  // namespace mvip::runtime
