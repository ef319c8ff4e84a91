// Telemetry as Open MCT sees it: named numeric points (key, time, value).
// Every numeric field of a message becomes a point under "<source>.<path>"
// ("telemetry.pose[0]", "telemetry.loop.last_second_p99_us"); enumerators
// count as their ordinal, booleans as 0/1, strings and sequences are not
// points. PointHistory keeps a bounded window per key for historical
// queries. DDS-free.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mvip/bus/cdr.hpp"

namespace mvip::ground::web {

using NumericFields = std::vector<std::pair<std::string, double>>;

namespace detail {
struct NumericWalker {
  NumericFields& out;
  std::string prefix;
  template <class F>
  void operator()(const char* name, const F& f) {
    const std::string path = prefix + name;
    if constexpr (bus::cdr::Struct<F>) {
      bus::cdr::for_each_field(f, NumericWalker{out, path + "."});
    } else if constexpr (requires { f.size(); f(0); }) {
      for (Eigen::Index i = 0; i < f.size(); ++i) out.emplace_back(path + "[" + std::to_string(i) + "]", f(i / f.cols(), i % f.cols()));
    } else if constexpr (std::is_enum_v<F> || std::is_arithmetic_v<F>) {
      out.emplace_back(path, static_cast<double>(f));
    }
  }
};
}  // namespace detail

// The numeric fields of `message`, each key prefixed with `source` + ".".
template <class T>
NumericFields numeric_fields(const T& message, const std::string& source) {
  NumericFields out;
  bus::cdr::for_each_field(message, detail::NumericWalker{out, source + "."});
  return out;
}

struct Point {
  double t_ms;  // Unix time, ms (Open MCT's "utc" time system)
  double value;
};

class PointHistory {
 public:
  // Keeps, per key, points no older than `window_ms` before the newest one.
  explicit PointHistory(double window_ms) : window_ms_(window_ms) {}

  void add(const std::string& key, Point p);
  // Points of `key` with start_ms <= t <= end_ms, at most `max_points`,
  // evenly thinned (every n-th) when there are more: a plot needs no more
  // points than its width in pixels.
  std::vector<Point> query(const std::string& key, double start_ms, double end_ms, std::size_t max_points) const;
  std::size_t size(const std::string& key) const;

 private:
  double window_ms_;
  std::map<std::string, std::deque<Point>> points_;
};

}  // namespace mvip::ground::web
