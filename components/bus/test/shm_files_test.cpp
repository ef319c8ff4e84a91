// The /dev/shm files of a Fast DDS participant are named after its GUID
// prefix and go with it on every exit path the process itself controls:
// deletion of the participant, an uncaught exception (std::terminate),
// SIGTERM without a handler of its own. Matching takes only the files of the
// given prefix; the manifest lists a process's prefixes for its launcher.
#include "mvip/bus/shm_files.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "bus_test_support.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::bus::shm {
namespace {

namespace fs = std::filesystem;

// A death test's child (threadsafe style: the test binary run again) finds
// its parent's folder in the environment, so both read the same manifest.
class ShmDir : public ::testing::Test {
 protected:
  static constexpr const char* kInherited = "MVIP_SHM_TEST_DIR";
  void SetUp() override {
    if (const char* inherited = std::getenv(kInherited)) {
      dir_ = inherited;
      return;
    }
    dir_ = fs::temp_directory_path() / ("mvip_shm_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv(kInherited, dir_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv(kInherited);
    fs::remove_all(dir_);
  }
  void touch(const std::string& name) const { std::ofstream(dir_ / name) << "x"; }
  std::string dir() const { return dir_.string(); }
  fs::path dir_;
};

constexpr const char* kMine = "01.0f.78.fd.15.7d.e6.4e.00.00.00.00";
constexpr const char* kOther = "01.0f.78.fd.15.7d.e6.4e.00.00.00.01";

TEST(GuidPrefixText, IsFastDdsSegmentSpelling) {
  EXPECT_EQ(guid_prefix_text({0x01, 0x0f, 0x78, 0xfd, 0x15, 0x7d, 0xe6, 0x4e, 0, 0, 0, 0}), kMine);
}

TEST_F(ShmDir, OnlyTheFilesOfThePrefixAreTakenAndRemoved) {
  touch(std::string("fast_datasharing_") + kMine + "_0.0.3.3");
  touch(std::string("fast_datasharing_") + kMine + "_0.0.4.4");
  touch(std::string("fast_datasharing_") + kOther + "_0.0.3.3");  // same pid bytes, another participant
  touch("fastrtps_fdcb5d03daa5bf3d");
  EXPECT_EQ(files_of(kMine, dir()).size(), 2u);
  EXPECT_EQ(remove_files_of(kMine, dir()), 2u);
  EXPECT_TRUE(files_of(kMine, dir()).empty());
  EXPECT_EQ(files_of(kOther, dir()).size(), 1u);
  EXPECT_TRUE(fs::exists(dir_ / "fastrtps_fdcb5d03daa5bf3d"));
}

TEST_F(ShmDir, AManifestsPrefixesAreRemovedThenTheManifest) {
  touch(std::string("fast_datasharing_") + kMine + "_0.0.3.3");
  touch(std::string("fast_datasharing_") + kOther + "_0.0.3.3");
  touch(std::string("fast_datasharing_") + kOther + "_0.0.2.3");
  const std::string manifest = dir() + "/child.prefixes";
  std::ofstream(manifest) << kMine << "\n" << kOther << "\n";
  EXPECT_EQ(remove_files_listed_in(manifest, dir()), 3u);
  EXPECT_FALSE(fs::exists(manifest));
  EXPECT_EQ(remove_files_listed_in(manifest, dir()), 0u) << "a missing manifest removes nothing";
}

// A participant with a writer and a reader of a plain type, a sample
// delivered: Fast DDS made its data-sharing segments. Returns the prefix
// the participant listed in the manifest.
std::string prefix_from(const std::string& manifest) {
  std::ifstream in(manifest);
  std::string line;
  std::getline(in, line);
  return line;
}

struct Busy {
  explicit Busy(const std::string& manifest) {
    ::setenv(kManifestVariable, manifest.c_str(), 1);
    participant = create_participant(bustest::fast_config("shm"));
    ::unsetenv(kManifestVariable);
    writer = participant->create_writer(topics::kSensorFrame);
    reader = participant->create_reader(topics::kSensorFrame);
    writer->wait_for_readers(1, std::chrono::milliseconds(5000));
    writer->write(msg::SensorFrame{});
    bustest::take_at_least(*reader, 1);
  }
  std::unique_ptr<Participant> participant;
  std::unique_ptr<Writer<msg::SensorFrame>> writer;
  std::unique_ptr<Reader<msg::SensorFrame>> reader;
};

TEST_F(ShmDir, AFastDdsParticipantsSegmentsCarryItsPrefixAndGoWithIt) {
  const std::string manifest = dir() + "/own.prefixes";
  auto busy = std::make_unique<Busy>(manifest);
  const std::string prefix = prefix_from(manifest);
  ASSERT_EQ(prefix.size(), 35u) << "manifest: '" << prefix << "'";
  const auto files = files_of(prefix);
  std::printf("  participant %s: %zu file(s) in /dev/shm\n", prefix.c_str(), files.size());
  ASSERT_GE(files.size(), 2u) << "no data-sharing segment named after the participant's GUID prefix";
  busy.reset();
  EXPECT_TRUE(files_of(prefix).empty()) << "segments left after the participant was deleted";
}

// The child makes its segments, checks they are there (exit 3 if not), and
// dies by `how`; the parent then finds none left.
void busy_then(const std::string& manifest, void (*how)()) {
  Busy busy(manifest);
  if (files_of(prefix_from(manifest)).empty()) std::_Exit(3);
  how();
}

void uncaught_exception() {
  std::thread([] { throw std::runtime_error("a bug on some thread"); }).join();
}
void sigterm() { ::raise(SIGTERM); }

TEST_F(ShmDir, AnUncaughtExceptionLeavesNoSegments) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string manifest = dir() + "/terminate.prefixes";
  EXPECT_EXIT(busy_then(manifest, uncaught_exception), ::testing::KilledBySignal(SIGABRT), "");
  const std::string prefix = prefix_from(manifest);
  ASSERT_FALSE(prefix.empty());
  EXPECT_TRUE(files_of(prefix).empty()) << "std::terminate left the segments of " << prefix;
}

TEST_F(ShmDir, SigtermWithoutAHandlerLeavesNoSegments) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string manifest = dir() + "/sigterm.prefixes";
  EXPECT_EXIT(busy_then(manifest, sigterm), ::testing::KilledBySignal(SIGTERM), "");
  const std::string prefix = prefix_from(manifest);
  ASSERT_FALSE(prefix.empty());
  EXPECT_TRUE(files_of(prefix).empty()) << "SIGTERM left the segments of " << prefix;
}

}  // namespace
}  // namespace mvip::bus::shm
