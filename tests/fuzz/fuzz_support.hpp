// What every libFuzzer target of tests/fuzz shares (docs/security.md,
// "Fuzzing"): the entry point, the oracle "bad input gets the documented
// error and nothing else", a scratch file for loaders that take a path, and
// quiet logs. A target is one MVIP_FUZZ_TARGET(bytes) { ... } body.
#pragma once

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>

namespace mvip::fuzz {

using Bytes = std::span<const std::uint8_t>;

inline std::string_view as_text(Bytes bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

// A finding: print it the way libFuzzer's own reports read and abort, so
// that libFuzzer saves the input as a crash artifact.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "==MVIP FUZZ FINDING== %s\n", what.c_str());
  std::abort();
}

inline void require(bool holds, const char* what) {
  if (!holds) fail(what);
}

// Runs `f`; an exception of one of the Expected types is the clear error
// the code documents for bad input, and error_of returns its message. Any
// other exception (std::out_of_range from a parser, YAML::Exception,
// bad_alloc, ...) is a finding.
template <class... Expected, class F>
std::optional<std::string> error_of(F&& f) {
  try {
    f();
    return std::nullopt;
  } catch (const std::exception& e) {
    if ((... || (dynamic_cast<const Expected*>(&e) != nullptr))) return std::string(e.what());
    fail(std::string("undocumented exception ") + typeid(e).name() + ": " + e.what());
  }
}

template <class... Expected, class F>
bool rejects_cleanly(F&& f) {
  return error_of<Expected...>(std::forward<F>(f)).has_value();
}

// Runs `f`, for code that must not throw at all (any exception is a finding).
template <class F>
void must_not_throw(F&& f) {
  rejects_cleanly<>(std::forward<F>(f));
}

// A file that holds the current input, for code that reads a path. One per
// process (libFuzzer runs inputs one after another).
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& suffix)
      : path_((std::filesystem::temp_directory_path() / ("mvip-fuzz-" + std::to_string(::getpid()) + suffix)).string()) {}
  ~ScratchFile() { std::filesystem::remove(path_); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& write(Bytes bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Loaders warn through spdlog; thousands of inputs a second must not.
inline void quiet_logs() {
  static const bool once = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)once;
}

}  // namespace mvip::fuzz

// The libFuzzer entry point around a body that sees `bytes` (a Bytes).
#define MVIP_FUZZ_TARGET(bytes)                                                     \
  static void mvip_fuzz_one_input(::mvip::fuzz::Bytes bytes);                        \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    ::mvip::fuzz::quiet_logs();                                                      \
    mvip_fuzz_one_input(::mvip::fuzz::Bytes(data, size));                            \
    return 0;                                                                        \
  }                                                                                  \
  static void mvip_fuzz_one_input(::mvip::fuzz::Bytes bytes)
