// For component tests that run a Node on a real bus inside the test process:
// a participant on the project's confined loopback configuration, on
// `domain`, in a DDS partition of its own so that test processes running in
// parallel never match each other. Throws (failing the test) if the bus
// cannot be created: a component test must not pass without its bus.
#pragma once

#include <unistd.h>

#include <memory>
#include <string>

#include "mvip/bus/participant.hpp"

namespace mvip::runtime {

inline std::unique_ptr<bus::Participant> make_test_participant(const std::string& name, std::uint32_t domain,
                                                               const char* stack = "fast") {
  auto config = bus::default_participant_config(name, stack);
  config.domain_id = domain;
  config.partitions = {name + "_" + std::to_string(::getpid())};
  return bus::create_participant(config);
}

}  // namespace mvip::runtime
