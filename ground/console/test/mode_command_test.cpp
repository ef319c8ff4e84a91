// parse_mode_name, make_command_id and the console's ack wait.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>
#include <stdexcept>
#include <vector>

#include "mvip/ground/mode_command.hpp"

namespace mvip::ground {
namespace {

TEST(ParseModeName, TheFourOperatorNamesInAnyCase) {
  EXPECT_EQ(parse_mode_name("levitate"), msg::Mode::kLevitate);
  EXPECT_EQ(parse_mode_name("ISOLATE"), msg::Mode::kIsolate);
  EXPECT_EQ(parse_mode_name("Calibrate"), msg::Mode::kCalibrate);
  EXPECT_EQ(parse_mode_name("lock"), msg::Mode::kLocked);
}

TEST(ParseModeName, AnythingElseNamesTheValidOnes) {
  for (const char* bad : {"", "levitat", "locked", "locking", "emergency_locked", " lock", "lock "}) {
    try {
      parse_mode_name(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + std::string(bad) + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("levitate, isolate, calibrate, lock"), std::string::npos) << what;
    }
  }
}

TEST(CommandName, TheOperatorsNameNotTheModesName) {
  EXPECT_EQ(command_name(msg::Mode::kLocked), "LOCK");
  EXPECT_EQ(command_name(msg::Mode::kCalibrate), "CALIBRATE");
  EXPECT_EQ(command_name(msg::Mode::kEmergencyLocked), "EMERGENCY_LOCKED");
}

TEST(CommandId, ManyCallsGiveDistinctNonZeroIds) {
  std::set<std::uint64_t> ids;
  for (int i = 0; i < 100000; ++i) {
    const auto id = make_command_id();
    ASSERT_NE(id, 0u);
    ASSERT_TRUE(ids.insert(id).second) << "repeated id after " << i << " calls";
  }
}

TEST(CommandId, IncreasesWithTheWallClockAndKeepsTheProcessTag) {
  const auto first = next_command_id(0, 1000, 0x2a);
  EXPECT_EQ(first, (1000ull << 16) | 0x2a);
  EXPECT_EQ(next_command_id(first, 1005, 0x2a), (1005ull << 16) | 0x2a);  // the clock moved on
  // Two in one millisecond, or a clock that went back: still above the previous one.
  EXPECT_EQ(next_command_id(first, 1000, 0x2a), (1001ull << 16) | 0x2a);
  EXPECT_EQ(next_command_id(first, 10, 0x2a), (1001ull << 16) | 0x2a);
  // Another process in the same millisecond: another id, the same order of magnitude.
  EXPECT_NE(next_command_id(0, 1000, 0x2b), first);
  EXPECT_NE(next_command_id(0, 0, 0), 0u);
}

TEST(CommandId, SuccessiveIdsOfOneProcessIncrease) {
  std::uint64_t previous = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto id = make_command_id();
    ASSERT_GT(id, previous);
    previous = id;
  }
}

TEST(CommandId, AForkedChildDoesNotRepeatItsParentsIds) {
  constexpr int kEach = 2000;
  const auto before = make_command_id();  // the parent's state is what the child inherits
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(fds[0]);
    for (int i = 0; i < kEach; ++i) {
      const auto id = make_command_id();
      if (write(fds[1], &id, sizeof id) != static_cast<ssize_t>(sizeof id)) _exit(1);
    }
    _exit(0);
  }
  close(fds[1]);
  std::set<std::uint64_t> parent{before};
  for (int i = 0; i < kEach; ++i) parent.insert(make_command_id());
  std::vector<std::uint64_t> from_child;
  std::uint64_t id = 0;
  while (read(fds[0], &id, sizeof id) == static_cast<ssize_t>(sizeof id)) from_child.push_back(id);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_EQ(from_child.size(), static_cast<std::size_t>(kEach));
  for (const auto c : from_child) EXPECT_EQ(parent.count(c), 0u) << "child repeated parent id " << c;
}

TEST(AckWait, GoalTimeoutOrHealthsDefaultPlusAMargin) {
  using std::chrono::milliseconds;
  EXPECT_EQ(default_ack_wait(msg::Mode::kLevitate, 2.0), milliseconds(7000));
  EXPECT_EQ(default_ack_wait(msg::Mode::kLevitate, 0.0), milliseconds(15000));
  EXPECT_EQ(default_ack_wait(msg::Mode::kCalibrate, 0.0), milliseconds(305000));
  EXPECT_EQ(default_ack_wait(msg::Mode::kLocked, 0.0), milliseconds(15000));
}

}  // namespace
}  // namespace mvip::ground
