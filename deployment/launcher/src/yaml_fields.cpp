#include "yaml_fields.hpp"

#include "mvip/deployment/descriptor.hpp"

namespace mvip::deployment::detail {

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

void fail_at(const std::string& source, const YAML::Node& node, const std::string& problem) {
  throw DescriptorError(source + ":" + std::to_string(line_of(node)) + ": " + problem);
}

Fields::Fields(const YAML::Node& node, std::string source, std::string what)
    : node_(node), source_(std::move(source)), what_(std::move(what)) {
  if (!node_.IsMap()) fail_at(source_, node_, what_ + " must be a mapping of key: value");
}

void Fields::only(std::initializer_list<const char*> allowed) const {
  for (const auto& kv : node_) {
    // as<std::string>() would throw yaml-cpp's bad conversion (found by fuzz_descriptor)
    if (!kv.first.IsScalar()) fail_at(source_, kv.first, "a key of " + what_ + " is not a plain text");
    const auto key = kv.first.Scalar();
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known |= key == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) fail_at(source_, kv.first, "unknown key '" + key + "' in " + what_ + " (expected: " + list + ")");
  }
}

bool Fields::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

void Fields::fail(const std::string& key, const std::string& problem) const {
  const YAML::Node at = has(key) ? node_[key] : node_;
  fail_at(source_, at, "'" + key + "' of " + what_ + ": " + problem);
}

YAML::Node Fields::value(const std::string& key) const {
  if (!has(key)) fail_at(source_, node_, what_ + " has no '" + key + "' (required)");
  return node_[key];
}

std::string Fields::text(const std::string& key) const {
  const auto v = value(key);
  if (!v.IsScalar() || v.Scalar().empty()) fail(key, "must be a non-empty text");
  return v.Scalar();
}

std::string Fields::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::optional<std::int64_t> Fields::optional_integer(const std::string& key, std::int64_t min, std::int64_t max) const {
  if (!has(key)) return std::nullopt;
  std::int64_t v = 0;
  const auto n = node_[key];
  if (!n.IsScalar() || !YAML::convert<std::int64_t>::decode(n, v)) fail(key, "'" + n.Scalar() + "' is not an integer");
  if (v < min || v > max) fail(key, std::to_string(v) + " is outside " + std::to_string(min) + ".." + std::to_string(max));
  return v;
}

std::int64_t Fields::integer(const std::string& key, std::int64_t min, std::int64_t max, std::int64_t fallback) const {
  return optional_integer(key, min, max).value_or(fallback);
}

bool Fields::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  bool v = false;
  if (!node_[key].IsScalar() || !YAML::convert<bool>::decode(node_[key], v)) fail(key, "must be true or false");
  return v;
}

std::vector<std::string> Fields::texts(const std::string& key) const {
  std::vector<std::string> out;
  const auto seq = sequence(key, false);
  for (const auto& item : seq) {
    if (!item.IsScalar() || item.Scalar().empty()) fail_at(source_, item, "'" + key + "' of " + what_ + ": items must be texts");
    out.push_back(item.Scalar());
  }
  return out;
}

YAML::Node Fields::sequence(const std::string& key, bool required) const {
  if (!has(key)) {
    if (required) value(key);
    return YAML::Node(YAML::NodeType::Sequence);
  }
  if (!node_[key].IsSequence()) fail(key, "must be a list");
  return node_[key];
}

YAML::Node Fields::mapping(const std::string& key) const {
  if (!has(key)) return YAML::Node(YAML::NodeType::Map);
  if (!node_[key].IsMap()) fail(key, "must be a mapping of key: value");
  return node_[key];
}

}  // namespace mvip::deployment::detail
