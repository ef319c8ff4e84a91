// Failures a component survives are reported in its HealthStatus: a data
// callback that threw and a sample the bus rejected (counted for the whole
// process by the bus), and a loop cycle that threw (counted by the loop
// report), on the real bus of each stack, as health and the ground hear it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "mvip/bus/fault_counters.hpp"
#include "mvip/bus/topics.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/health_reporter.hpp"
#include "mvip/runtime/loop_report.hpp"

namespace mvip::runtime {
namespace {

using namespace std::chrono_literals;

// The bus unit tests' domains, a partition of this process's own.
bus::ParticipantConfig test_config(const std::string& stack) {
  bus::ParticipantConfig c = bus::default_participant_config("failures", stack);
  c.security = false;  // unit test: the documented opt-out (docs/security.md)
  c.domain_id = stack == "fast" ? 10 : 11;
  c.partitions = {"mvip_runtime_failures_" + std::to_string(::getpid())};
  return c;
}

bool eventually(const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

// The newest HealthStatus of `reader` after the reporter published once more.
msg::HealthStatus heard(bus::Reader<msg::HealthStatus>& reader) {
  std::vector<msg::HealthStatus> got;
  eventually([&] {
    reader.take_data(got);
    return !got.empty();
  });
  return got.empty() ? msg::HealthStatus{} : got.back();
}

class FailureReporting : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    participant_ = bus::create_participant(test_config(GetParam()));
    status_ = participant_->create_reader(bus::topics::kHealthStatus);
  }
  std::unique_ptr<bus::Participant> participant_;
  std::unique_ptr<bus::Reader<msg::HealthStatus>> status_;
};

TEST_P(FailureReporting, ACallbackThatThrowsIsCountedInHealthStatus) {
  HealthReporter reporter(*participant_, "victim");
  ASSERT_TRUE(status_->wait_for_writers(1, 5000ms));  // volatile: a report before the match is lost
  auto writer = participant_->create_writer(bus::topics::kEvent);
  auto reader = participant_->create_reader(bus::topics::kEvent);
  std::atomic<int> calls{0};
  reader->on_data_available([&] {
    ++calls;
    throw std::runtime_error("a handler bug");
  });
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
  const auto before = bus::process_fault_counts().callback_exceptions;
  writer->write(msg::Event{});
  ASSERT_TRUE(eventually([&] { return calls > 0; })) << "the callback never ran";
  reader->on_data_available({});
  ASSERT_TRUE(reporter.tick(monotonic_ns()));
  const auto status = heard(*status_);
  EXPECT_EQ(status.component_name, "victim");
  EXPECT_GE(status.callback_exceptions, before + 1);
  EXPECT_EQ(status.callback_exceptions, bus::process_fault_counts().callback_exceptions);
}

TEST_P(FailureReporting, ARejectedSampleIsCountedInHealthStatus) {
  HealthReporter reporter(*participant_, "victim");
  ASSERT_TRUE(status_->wait_for_writers(1, 5000ms));  // volatile: a report before the match is lost
  auto writer = participant_->create_writer(bus::topics::kModeState);
  auto reader = participant_->create_reader(bus::topics::kModeState);
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
  const auto before = bus::process_fault_counts().samples_rejected;
  msg::ModeState bad;
  bad.mode = static_cast<msg::Mode>(7);  // no such enumerator (within the value range of the C++ enum)
  writer->write(bad);
  std::vector<bus::Sample<msg::ModeState>> got;
  ASSERT_TRUE(eventually([&] {
    reader->take(got);
    return reader->status().samples_rejected > 0;
  })) << "the malformed sample was never rejected";
  EXPECT_TRUE(got.empty());
  ASSERT_TRUE(reporter.tick(monotonic_ns()));
  EXPECT_EQ(heard(*status_).samples_rejected, before + 1);
}

TEST_P(FailureReporting, LoopExceptionsAreCountedInHealthStatus) {
  LoopReport report(*participant_, "looper", 500'000);
  ASSERT_TRUE(status_->wait_for_writers(1, 5000ms));
  report.count_error("cycle 1 failed");
  report.count_error("cycle 2 failed");
  report.count_error("cycle 3 failed");
  report.publish(monotonic_ns());
  const auto status = heard(*status_);
  EXPECT_EQ(status.component_name, "looper");
  EXPECT_EQ(status.loop_exceptions, 3u);
}

INSTANTIATE_TEST_SUITE_P(Stacks, FailureReporting, ::testing::Values("fast", "cyclone"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace mvip::runtime
