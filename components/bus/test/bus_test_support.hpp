// Shared by the bus unit tests of both stacks: a confined configuration on
// each stack's unit-test domain, isolated from other test processes by
// partition, and a bounded take.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"

namespace mvip::bus::bustest {

using namespace std::chrono_literals;

inline constexpr std::uint32_t kFastTestDomain = 10;
inline constexpr std::uint32_t kCycloneTestDomain = 11;

// ctest runs test cases as parallel processes on the same domain: a
// partition per process keeps their endpoints from matching each other.
inline ParticipantConfig test_config(const char* stack, std::uint32_t domain, const std::string& name) {
  ParticipantConfig c = default_participant_config(name, stack);
  c.security = false;  // the seam's own unit tests: the documented opt-out (docs/security.md)
  c.domain_id = domain;
  c.partitions = {std::string("mvip_") + stack + "_test_" + std::to_string(::getpid())};
  return c;
}
inline ParticipantConfig fast_config(const std::string& name) { return test_config("fast", kFastTestDomain, name); }
inline ParticipantConfig cyclone_config(const std::string& name) {
  return test_config("cyclone", kCycloneTestDomain, name);
}

// Takes from `reader` until `count` samples arrived or a few seconds passed.
template <class T>
std::vector<Sample<T>> take_at_least(Reader<T>& reader, std::size_t count) {
  std::vector<Sample<T>> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    if (reader.wait(100ms)) reader.take(got);
  }
  return got;
}

}  // namespace mvip::bus::bustest
