// Archives written directly through ArchiveWriter (no DDS) from the interop
// edge-value scripts, in a temporary directory of the test's own.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fixtures.hpp"
#include "mvip/archive/archive_writer.hpp"
#include "mvip/archive/typed_topics.hpp"
#include "mvip/bus/cdr.hpp"

namespace mvip::archive::test {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("mvip_archive_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
Record record_of(std::int64_t topic_id, std::int64_t seq, const T& sample) {
  Record r;
  r.topic_id = topic_id;
  r.seq = seq;
  r.receive_ns = 1'000'000'000 + seq * 1'000'000;
  r.source_ns = r.receive_ns - 1000;
  r.cdr = bus::cdr::serialize(sample);
  r.columns = columns_of(sample);
  return r;
}

// Every topic with its values-case script (16 edge-value samples each).
// `tamper` may change one sample: (topic name, index) -> edit.
template <class Tamper>
std::int64_t write_edge_archive(const std::string& path, Tamper&& tamper, bool close = true) {
  ArchiveWriter writer(path, {"archive-test", "fast", 17});
  std::int64_t n = 0;
  for (const auto& spec : bus::topics::kAll) {
    const auto id = writer.topic_id(spec);
    with_topic(spec.name, [&](const auto& topic) {
      using T = message_of<decltype(topic)>;
      std::int64_t seq = 0;
      for (auto step : interop::script_for<T>(interop::Case::kValues)) {
        tamper(spec.name, seq, step.sample);
        writer.append(record_of(id, ++seq, step.sample));
        ++n;
      }
    });
  }
  if (close) writer.close(0);
  return n;
}

inline std::int64_t write_edge_archive(const std::string& path) {
  return write_edge_archive(path, [](std::string_view, std::int64_t, auto&) {});
}

}  // namespace mvip::archive::test
