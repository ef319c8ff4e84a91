// Shared by the cyclone_*_test.cpp files: a confined Cyclone configuration on
// the Cyclone unit-test domain, isolated from other test processes by partition.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"

namespace mvip::bus::cyclonetest {

using namespace std::chrono_literals;

inline constexpr std::uint32_t kCycloneTestDomain = 11;

// ctest runs test cases as parallel processes on one domain: a partition
// per process keeps their endpoints from matching each other.
inline ParticipantConfig cyclone_config(const std::string& name) {
  ParticipantConfig c = default_participant_config(name, "cyclone");
  c.domain_id = kCycloneTestDomain;
  c.partitions = {"mvip_cyclone_test_" + std::to_string(::getpid())};
  return c;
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

}  // namespace mvip::bus::cyclonetest
