#include "mvip/verification/bounds.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mvip/verification/report.hpp"

namespace mvip::verification {
namespace {

std::string where(const std::string& source, const YAML::Node& node) {
  return source + " line " + std::to_string(node.Mark().line + 1);
}

double limit_value(const std::string& source, const std::string& name, const std::string& key, const YAML::Node& v) {
  double x = NAN;
  try {
    x = v.as<double>();
  } catch (const YAML::Exception&) {
  }
  if (!std::isfinite(x)) {
    throw std::invalid_argument(where(source, v) + ": bound '" + name + "' " + key + " must be a finite number");
  }
  return x;
}

std::vector<Bound> parse_entry(const std::string& source, const std::string& name, const YAML::Node& entry) {
  if (!entry.IsMap()) throw std::invalid_argument(where(source, entry) + ": bound '" + name + "' must be a map {min, max, note}");
  std::vector<Bound> out;
  std::string note;
  for (const auto& kv : entry) {
    const std::string key = kv.first.as<std::string>();
    if (key == "min" || key == "max") {
      out.push_back({name, limit_value(source, name, key, kv.second), key == "max", ""});
    } else if (key == "note") {
      note = kv.second.as<std::string>();
    } else {
      throw std::invalid_argument(where(source, kv.first) + ": bound '" + name + "' has unknown key '" + key +
                                  "' (allowed: min, max, note)");
    }
  }
  if (out.empty()) throw std::invalid_argument(where(source, entry) + ": bound '" + name + "' has neither min nor max");
  for (auto& b : out) b.note = note;
  return out;
}

}  // namespace

Bounds Bounds::parse(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(source + " line " + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["bounds"] || !root["bounds"].IsMap()) {
    throw std::invalid_argument(source + ": needs a top-level map 'bounds:' of name: {min, max, note}");
  }
  for (const auto& kv : root) {
    if (kv.first.as<std::string>() != "bounds") {
      throw std::invalid_argument(where(source, kv.first) + ": unknown top-level key '" + kv.first.as<std::string>() +
                                  "' (allowed: bounds)");
    }
  }
  Bounds b;
  std::set<std::string> seen;
  for (const auto& kv : root["bounds"]) {
    const std::string name = kv.first.as<std::string>();
    if (!seen.insert(name).second) throw std::invalid_argument(where(source, kv.first) + ": bound '" + name + "' given twice");
    for (auto& bound : parse_entry(source, name, kv.second)) b.bounds_.push_back(std::move(bound));
  }
  return b;
}

Bounds Bounds::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("bounds file " + file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

bool Bounds::has(const std::string& name) const {
  for (const auto& b : bounds_) {
    if (b.name == name) return true;
  }
  return false;
}

BoundCheck Bounds::check(const std::string& name, double value) const {
  if (!has(name)) throw std::invalid_argument("Bounds::check: no bound named '" + name + "'");
  BoundCheck c{std::isfinite(value), ""};
  std::string limits;
  for (const auto& b : bounds_) {
    if (b.name != name) continue;
    c.pass = c.pass && (b.upper ? value <= b.limit : value >= b.limit);
    limits += std::string(limits.empty() ? "" : ", ") + (b.upper ? "<= " : ">= ") + format_value(b.limit, 4);
  }
  c.text = std::string(c.pass ? "PASS " : "FAIL ") + name + " = " + format_value(value, 4) + " (" + limits + ")";
  return c;
}

}  // namespace mvip::verification
