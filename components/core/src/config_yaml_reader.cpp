#include "config_yaml_reader.hpp"

#include <cmath>
#include <sstream>

namespace mvip::core::detail {
namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "null";
    default: return "undefined";
  }
}

}  // namespace

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return std::isfinite(v) && above && below;
}

std::string Range::describe() const {
  std::ostringstream s;
  if (hi >= 1e300) {
    s << (lo_open ? "> " : ">= ") << lo;
  } else if (lo <= -1e300) {
    s << (hi_open ? "< " : "<= ") << hi;
  } else {
    s << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  }
  return s.str();
}

MapReader::MapReader(const YAML::Node& node, std::string path, const std::string& origin)
    : node_(node), path_(std::move(path)), origin_(&origin) {
  const std::string where = path_.empty() ? "<root>" : path_;
  if (!node_.IsMap()) fail_at(node_, where, std::string("expected a mapping, got ") + type_name(node_));
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (!seen.insert(key).second) fail_at(kv.first, path_of(key), "duplicate key");
  }
}

std::string MapReader::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::fail_at(const YAML::Node& at, const std::string& key_path, const std::string& problem) const {
  throw ConfigError(*origin_, line_of(at), key_path, problem);
}

void MapReader::fail(const std::string& key, const std::string& problem) const {
  const YAML::Node n = node_[key];
  fail_at(n.IsDefined() ? n : node_, path_of(key), problem);
}

YAML::Node MapReader::required(const std::string& key) {
  const YAML::Node& map = node_;  // const lookup: never inserts the key
  const YAML::Node n = map[key];
  if (!n.IsDefined()) fail_at(node_, path_of(key), "missing required key");
  consumed_.insert(key);
  return n;
}

double MapReader::scalar_number(const YAML::Node& n, const std::string& key_path, const Range& range) const {
  if (!n.IsScalar()) fail_at(n, key_path, std::string("expected a number, got ") + type_name(n));
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v)) fail_at(n, key_path, "expected a number, got '" + n.Scalar() + "'");
  if (!range.contains(v)) fail_at(n, key_path, "value " + n.Scalar() + " out of range: must be " + range.describe());
  return v;
}

double MapReader::number(const std::string& key, const Range& range) {
  return scalar_number(required(key), path_of(key), range);
}

int MapReader::integer(const std::string& key, int lo, int hi) {
  const YAML::Node n = required(key);
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) fail(key, "expected an integer");
  if (v < lo || v > hi) {
    fail(key, "value " + std::to_string(v) + " out of range: must be in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  }
  return v;
}

bool MapReader::boolean(const std::string& key) {
  const YAML::Node n = required(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false");
  return v;
}

std::string MapReader::text(const std::string& key) {
  const YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, std::string("expected a string, got ") + type_name(n));
  return n.Scalar();
}

MapReader MapReader::map(const std::string& key) { return MapReader(required(key), path_of(key), *origin_); }

YAML::Node MapReader::sequence(const std::string& key, std::size_t n) {
  const YAML::Node s = required(key);
  if (!s.IsSequence()) fail(key, std::string("expected a sequence, got ") + type_name(s));
  if (s.size() != n) fail(key, "expected " + std::to_string(n) + " entries, got " + std::to_string(s.size()));
  return s;
}

std::vector<double> MapReader::numbers(const std::string& key, std::size_t n, const Range& range) {
  const YAML::Node s = sequence(key, n);
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(scalar_number(s[i], path_of(key) + "[" + std::to_string(i) + "]", range));
  }
  return out;
}

Mat3 MapReader::matrix3(const std::string& key, const Range& range) {
  const YAML::Node rows = sequence(key, 3);
  Mat3 m;
  for (std::size_t r = 0; r < 3; ++r) {
    const std::string row_path = path_of(key) + "[" + std::to_string(r) + "]";
    if (!rows[r].IsSequence() || rows[r].size() != 3) fail_at(rows[r], row_path, "expected a row of 3 numbers");
    for (std::size_t c = 0; c < 3; ++c) {
      m(static_cast<int>(r), static_cast<int>(c)) =
          scalar_number(rows[r][c], row_path + "[" + std::to_string(c) + "]", range);
    }
  }
  return m;
}

void MapReader::reject_unknown_keys() const {
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (!consumed_.count(key)) fail_at(kv.first, path_of(key), "unknown key");
  }
}

}  // namespace mvip::core::detail
