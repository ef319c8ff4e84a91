// Reading one YAML mapping of a descriptor with errors that name the file,
// the line and the key: every descriptor section is read through this.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace mvip::deployment::detail {

class Fields {
 public:
  // `node` must be a mapping; `what` names it in messages ("partition 'flight'").
  Fields(const YAML::Node& node, std::string source, std::string what);

  // Refuses keys not in `allowed`, naming the first unknown one.
  void only(std::initializer_list<const char*> allowed) const;
  bool has(const std::string& key) const;

  std::string text(const std::string& key) const;  // required
  std::string text(const std::string& key, const std::string& fallback) const;
  std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max, std::int64_t fallback) const;
  std::optional<std::int64_t> optional_integer(const std::string& key, std::int64_t min, std::int64_t max) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::vector<std::string> texts(const std::string& key) const;  // a sequence of scalars, empty if absent
  YAML::Node sequence(const std::string& key, bool required) const;
  YAML::Node mapping(const std::string& key) const;  // empty node if absent

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& source() const { return source_; }
  const std::string& what() const { return what_; }

 private:
  YAML::Node value(const std::string& key) const;  // required
  YAML::Node node_;
  std::string source_;
  std::string what_;
};

int line_of(const YAML::Node& node);
[[noreturn]] void fail_at(const std::string& source, const YAML::Node& node, const std::string& problem);

}  // namespace mvip::deployment::detail
