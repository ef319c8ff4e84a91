// Shared by the fastdds_*_test.cpp files: a confined Fast DDS configuration
// on the unit-test domain, isolated from other test processes by partition.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"

namespace mvip::bus::fasttest {

using namespace std::chrono_literals;

inline constexpr std::uint32_t kFastTestDomain = 10;

// ctest runs test cases as parallel processes on the same domain: a
// partition per process keeps their endpoints from matching each other.
inline ParticipantConfig fast_config(const std::string& name) {
  ParticipantConfig c = default_participant_config(name, "fast");
  c.domain_id = kFastTestDomain;
  c.partitions = {"mvip_fast_test_" + std::to_string(::getpid())};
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

}  // namespace mvip::bus::fasttest
