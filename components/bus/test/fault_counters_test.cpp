// Survived failures on the bus are loud: every exception thrown by a data
// callback and every sample rejected on arrival is counted for the process
// (what HealthStatus reports) and logged at most one line a second, with
// nothing left unlogged once a second has passed.
#include "mvip/bus/fault_counters.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

#include "bus_test_support.hpp"
#include "mvip/bus/detail/listener_callback.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::bus {
namespace {

using namespace std::chrono_literals;

TEST(RateLimitedLog, CountsEveryFailureAndWritesOneLineAnInterval) {
  detail::RateLimitedLog log("test failure", 3'600'000'000'000ull);  // an hour: only the first line is due
  for (int i = 0; i < 100; ++i) log.note("topic t", "boom");
  EXPECT_EQ(log.total(), 100u);
  EXPECT_EQ(log.lines(), 1u);
  EXPECT_EQ(log.unlogged(), 99u);
  log.flush();  // too soon for another line
  EXPECT_EQ(log.lines(), 1u);
}

TEST(RateLimitedLog, WhatWasHeldBackIsLoggedOnceTheIntervalHasPassed) {
  detail::RateLimitedLog log("test failure", 50'000'000ull);
  for (int i = 0; i < 5; ++i) log.note("topic t", "boom");
  std::this_thread::sleep_for(60ms);  // longer than the interval since the last line, however they were spread
  log.flush();
  EXPECT_EQ(log.unlogged(), 0u) << "held-back failures never logged";
  const auto after = log.lines();
  std::this_thread::sleep_for(60ms);
  log.flush();  // nothing new: no line
  EXPECT_EQ(log.lines(), after);
}

TEST(ProcessFaultCounts, AThrowingCallbackIsCountedForTheProcess) {
  const auto before = process_fault_counts().callback_exceptions;
  detail::ListenerCallback cb("topic test");
  cb.set([] { throw std::runtime_error("handler bug"); });
  cb.invoke();
  cb.invoke();
  EXPECT_EQ(cb.failures(), 2u);
  EXPECT_EQ(process_fault_counts().callback_exceptions, before + 2);
}

// A mode value no IDL enumerator has (7: above MODE_EMERGENCY_LOCKED, yet
// within the generated C++ enum's value range, so a defined value there):
// the writer sends the number as it is, the reader must drop and count it.
class RejectedSample : public ::testing::TestWithParam<const char*> {};

TEST_P(RejectedSample, IsDroppedAndCountedOnTheReaderAndForTheProcess) {
  const std::string stack = GetParam();
  const auto config = stack == "fast" ? bustest::fast_config("rejected") : bustest::cyclone_config("rejected");
  auto participant = create_participant(config);
  auto writer = participant->create_writer(topics::kModeState);
  auto reader = participant->create_reader(topics::kModeState);
  ASSERT_TRUE(writer->wait_for_readers(1, std::chrono::milliseconds(5000)));
  const auto before = process_fault_counts().samples_rejected;
  msg::ModeState bad;
  bad.seq = 1;
  bad.mode = static_cast<msg::Mode>(7);
  writer->write(bad);
  msg::ModeState good;
  good.seq = 2;
  writer->write(good);
  std::vector<Sample<msg::ModeState>> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    if (reader->wait(100ms)) reader->take(got);
  }
  ASSERT_EQ(got.size(), 1u) << "the valid sample did not arrive alone";
  EXPECT_EQ(got[0].data.seq, 2u);
  EXPECT_EQ(reader->status().samples_rejected, 1u);
  EXPECT_EQ(process_fault_counts().samples_rejected, before + 1);
}

INSTANTIATE_TEST_SUITE_P(Stacks, RejectedSample, ::testing::Values("fast", "cyclone"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace mvip::bus
