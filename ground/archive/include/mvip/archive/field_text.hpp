// A message as a flat list of (field path, exact text) pairs, generated from
// the field walk: "pose[2]", "loop.cycles", "fault_codes" (a sequence is one
// entry, elements separated by spaces). Doubles print round-trip exact
// (%.17g) and a NaN shows its bits ("nan(0x7ff8000000000123)"), so equal
// text means equal bits; the CSV export and the field-by-field diff both
// use it. to_json gives the same fields as a JSON object.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mvip/bus/cdr.hpp"

namespace mvip::archive {

using bus::cdr::for_each_field;
using FieldList = std::vector<std::pair<std::string, std::string>>;

std::string exact_text(double value);

namespace detail {
template <class T>
struct IsVector : std::false_type {};
template <class E>
struct IsVector<std::vector<E>> : std::true_type {};

template <class F>
std::string scalar_text(const F& f) {
  if constexpr (std::is_same_v<F, bool>) return f ? "true" : "false";
  else if constexpr (std::is_floating_point_v<F>) return exact_text(f);
  else if constexpr (std::is_enum_v<F>) return msg::to_string(f);
  else if constexpr (std::is_same_v<F, std::string>) return f;
  else return std::to_string(+f);
}

struct Flattener {
  FieldList& out;
  std::string prefix;
  template <class F>
  void operator()(const char* name, const F& f) {
    const std::string path = prefix + name;
    if constexpr (bus::cdr::Struct<F>) {
      for_each_field(f, Flattener{out, path + "."});
    } else if constexpr (IsVector<F>::value) {
      std::string text;
      for (const auto& e : f) text += (text.empty() ? "" : " ") + scalar_text(e);
      out.emplace_back(path, text);
    } else if constexpr (requires { f.size(); f(0); }) {
      for (Eigen::Index i = 0; i < f.size(); ++i) {
        out.emplace_back(path + "[" + std::to_string(i) + "]", exact_text(f(i / f.cols(), i % f.cols())));
      }
    } else {
      out.emplace_back(path, scalar_text(f));
    }
  }
};

struct Jsoner {
  nlohmann::json& out;
  template <class F>
  nlohmann::json value(const F& f) {
    if constexpr (bus::cdr::Struct<F>) {
      nlohmann::json j = nlohmann::json::object();
      for_each_field(f, Jsoner{j});
      return j;
    } else if constexpr (IsVector<F>::value) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& e : f) j.push_back(value(e));
      return j;
    } else if constexpr (requires { f.size(); f(0); }) {
      nlohmann::json j = nlohmann::json::array();
      for (Eigen::Index i = 0; i < f.size(); ++i) j.push_back(value(f(i / f.cols(), i % f.cols())));
      return j;
    } else if constexpr (std::is_enum_v<F>) {
      return msg::to_string(f);
    } else if constexpr (std::is_floating_point_v<F>) {
      // JSON has no NaN or infinity: those travel as their exact text.
      if (std::isfinite(f)) return f;
      return exact_text(f);
    } else {
      return f;
    }
  }
  template <class F>
  void operator()(const char* name, const F& f) {
    out[name] = value(f);
  }
};
}  // namespace detail

template <class T>
FieldList flatten(const T& message) {
  FieldList out;
  for_each_field(message, detail::Flattener{out, ""});
  return out;
}

template <class T>
nlohmann::json to_json(const T& message) {
  nlohmann::json j = nlohmann::json::object();
  for_each_field(message, detail::Jsoner{j});
  return j;
}

}  // namespace mvip::archive
