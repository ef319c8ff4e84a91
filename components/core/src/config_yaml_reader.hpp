// Private to the platform-config loader: reads one YAML mapping, remembers the
// key path and line for error messages, and rejects keys nobody asked for.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "mvip/core/platform_config_loader.hpp"

namespace mvip::core::detail {

// Accepted interval for a number; open ends exclude the bound.
struct Range {
  double lo;
  double hi;
  bool lo_open = false;
  bool hi_open = false;
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300}; }
  static Range any() { return {-1e300, 1e300}; }
  bool contains(double v) const;
  std::string describe() const;
};

class MapReader {
 public:
  // Throws unless node is a mapping without duplicate keys.
  MapReader(const YAML::Node& node, std::string path, const std::string& origin);

  double number(const std::string& key, const Range& range);
  int integer(const std::string& key, int lo, int hi);
  bool boolean(const std::string& key);
  std::string text(const std::string& key);
  MapReader map(const std::string& key);
  // A sequence of exactly n numbers (path "key[i]" in errors).
  std::vector<double> numbers(const std::string& key, std::size_t n, const Range& range);
  YAML::Node sequence(const std::string& key, std::size_t n);
  // A 3x3 matrix written as three rows of three numbers.
  Mat3 matrix3(const std::string& key, const Range& range);

  // Throws for the first key in the mapping that was never read.
  void reject_unknown_keys() const;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key_path,
                            const std::string& problem) const;
  std::string path_of(const std::string& key) const;
  const std::string& origin() const { return *origin_; }

 private:
  YAML::Node required(const std::string& key);
  double scalar_number(const YAML::Node& n, const std::string& key_path, const Range& range) const;

  YAML::Node node_;
  std::string path_;
  const std::string* origin_;
  std::set<std::string> consumed_;
};

}  // namespace mvip::core::detail
